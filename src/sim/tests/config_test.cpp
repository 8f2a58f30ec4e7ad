#include "errand/sim/config.hpp"

#include <gtest/gtest.h>

#include "errand/common/error.hpp"

namespace errand::sim {
namespace {

TEST(SimConfig, ReadsNestedKeys) {
  auto config = parse_sim_config(R"(
robot: {radius: 0.25, speed: 1.5}
arm: {grasp_time: 2}
answers:
  - {question: "What is two plus two?", answer: "Four."}
clock: {start_time: "09:30", date: "2026-02-28"}
speech: {hear_script: [yes, no]}
)", "sim.yaml");
  EXPECT_EQ(config.robot_radius, 0.25);
  EXPECT_EQ(config.robot_speed, 1.5);
  EXPECT_EQ(config.grasp_time, 2.0);
  EXPECT_EQ(config.place_time, SimConfig{}.place_time);
  EXPECT_EQ(config.answers.at("what is two plus two"), "Four.");
  EXPECT_EQ(config.start_time, "09:30");
  EXPECT_EQ(config.hear_script, (std::vector<std::string>{"yes", "no"}));
}

TEST(SimConfig, BadValuesSayFileLineAndKey) {
  try {
    (void)parse_sim_config("robot:\n  radius: 0.3\n  sped: 1\n", "sim.yaml");
    FAIL();
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 3u);
    EXPECT_NE(error.reason().find("sped"), std::string::npos);
  }
  EXPECT_THROW((void)parse_sim_config("robot: {speed: -1}\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("robot: {speed: 0}\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("clock: {start_time: '25:00'}\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("clock: {date: '2026-13-01'}\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("answers: [{question: a}]\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("robot: [1, 2\n", "sim.yaml"), LoadError);
  EXPECT_THROW((void)parse_sim_config("- 1\n", "sim.yaml"), LoadError);
}

TEST(FaultConfig, ReadsRatesAndLists) {
  auto faults = parse_fault_config("grasp_failure_rate: 0.5\nfrozen_tasks: [navigate]\nunreachable_targets: [kitchen]\n", "f.yaml");
  EXPECT_EQ(faults.grasp_failure_rate, 0.5);
  EXPECT_EQ(faults.frozen_tasks, (std::vector<std::string>{"navigate"}));
  EXPECT_EQ(faults.unreachable_targets, (std::vector<std::string>{"kitchen"}));
  EXPECT_THROW((void)parse_fault_config("grasp_failure_rate: 1.5\n", "f.yaml"), LoadError);
  EXPECT_THROW((void)parse_fault_config("grasp_fail_rate: 0.5\n", "f.yaml"), LoadError);
  EXPECT_THROW((void)parse_fault_config("frozen_tasks: navigate\n", "f.yaml"), LoadError);
}

TEST(ShippedConfig, LoadsAndDefaultFaultsAreTransient) {
  auto config = load_default_sim_config();
  EXPECT_FALSE(config.answers.empty());
  auto none = load_faults("none");
  EXPECT_EQ(none.grasp_failure_rate, 0.0);
  EXPECT_EQ(none.unreachable_rate, 0.0);
  auto fallible = load_faults("default");
  EXPECT_GT(fallible.grasp_failure_rate, 0.0);
  EXPECT_LT(fallible.grasp_failure_rate, 1.0);  // a retry can win
  EXPECT_TRUE(fallible.frozen_tasks.empty());
  EXPECT_TRUE(fallible.unreachable_targets.empty());
  EXPECT_THROW((void)load_faults("no_such_fault_file"), LoadError);
}

}  // namespace
}  // namespace errand::sim
