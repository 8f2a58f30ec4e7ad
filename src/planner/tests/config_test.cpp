#include <gtest/gtest.h>

#include "errand/common/error.hpp"
#include "errand/planner/config.hpp"

namespace errand::planner {
namespace {

TEST(PlannerConfig, ReadsEveryKey) {
  auto config = parse_planner_config(
      "max_retries: 4\nstatus_check_period: 0.5\nwatchdog_timeout: 3\nstep_timeout: 100\n"
      "step_timeouts:\n  follow: 50\nstop_timeout: 1\ndefault_learn_name: guest\nmax_search_rooms: 2\nmax_candidates: 3\n"
      "stall_timeout: 25\nstall_timeouts:\n  follow: 0\n",
      "test.yaml");
  EXPECT_EQ(config.max_retries, 4);
  EXPECT_DOUBLE_EQ(config.status_check_period, 0.5);
  EXPECT_DOUBLE_EQ(config.watchdog_timeout, 3.0);
  EXPECT_DOUBLE_EQ(config.timeout_for("follow"), 50.0);
  EXPECT_DOUBLE_EQ(config.timeout_for("grab"), 100.0);
  EXPECT_EQ(config.default_learn_name, "guest");
  EXPECT_EQ(config.max_search_rooms, 2);
  EXPECT_EQ(config.max_candidates, 3);
  EXPECT_DOUBLE_EQ(config.stall_timeout_for("grab"), 25.0);
  EXPECT_DOUBLE_EQ(config.stall_timeout_for("follow"), 0.0) << "0 turns stall detection off for a type";
}

TEST(PlannerConfig, EmptyMeansDefaults) {
  auto config = parse_planner_config("", "empty.yaml");
  EXPECT_EQ(config.max_retries, PlannerConfig{}.max_retries);
}

TEST(PlannerConfig, BadInputSaysWhatAndWhere) {
  try {
    (void)parse_planner_config("max_retries: 2\nwatchdog_timeout: -1\n", "bad.yaml");
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, "bad.yaml");
    EXPECT_EQ(error.where().line, 2u);
    EXPECT_NE(error.reason().find("watchdog_timeout"), std::string::npos);
  }
  EXPECT_THROW((void)parse_planner_config("max_retry: 2\n", "typo.yaml"), LoadError);
  EXPECT_THROW((void)parse_planner_config("stall_timeout: -5\n", "stall.yaml"), LoadError);
  EXPECT_THROW((void)parse_planner_config("stall_timeouts: 5\n", "stall.yaml"), LoadError);
  EXPECT_THROW((void)parse_planner_config("max_retries: many\n", "type.yaml"), LoadError);
  EXPECT_THROW((void)parse_planner_config("[1, 2", "broken.yaml"), LoadError);
  EXPECT_THROW((void)parse_planner_config("- a\n- b\n", "list.yaml"), LoadError);
}

TEST(PlannerConfig, TheShippedFileLoads) {
  auto config = load_planner_config(std::string(ERRAND_SOURCE_DIR) + "/data/config/planner.yaml");
  EXPECT_GE(config.max_retries, 0);
}

}  // namespace
}  // namespace errand::planner
