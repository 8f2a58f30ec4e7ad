// The worked example of docs/adding-a-task.md: the wave task, through the transport as the
// planner would use it.

#include <gtest/gtest.h>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

TEST(WaveTask, WavesThenBringsTheArmHome) {
  Harness h;
  transport::InProcessTransport bus;
  auto planner = bus.planner_endpoint();
  h.robot.connect(bus);
  auto served = planner->served_types();
  EXPECT_NE(std::find(served.begin(), served.end(), "wave"), served.end());

  planner->send(tasks::StartTask{1, with(task("wave"), "times", "2")});
  h.step();
  EXPECT_EQ(h.robot.arm(), ArmState::extended);
  h.run_for(2.0);
  std::vector<tasks::TaskStatus> statuses = planner->receive();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back().status, tasks::Status::SUCCESS);
  EXPECT_EQ(statuses.back().state, tasks::State::CLEANING_UP);  // the arm is on its way home
  h.run_for(2.0);
  statuses = planner->receive();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back().state, tasks::State::READY);
  EXPECT_EQ(h.robot.arm(), ArmState::home);
}

TEST(WaveTask, RefusedWithAFullHandOrABadCount) {
  Harness h;
  EXPECT_EQ(h.run(with(task("wave"), "times", "0")).reason, tasks::Reason::bad_request);
  for (const char* wrong : {"three", "3 times", "2.5", ""}) {
    auto refused = h.run(with(task("wave"), "times", wrong));
    EXPECT_EQ(refused.reason, tasks::Reason::bad_request) << wrong;
    EXPECT_NE(refused.info.find("'times' must be a whole number"), std::string::npos) << refused.info;
    EXPECT_EQ(h.robot.arm(), ArmState::home) << "a refused request never moves the arm";
  }
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, tasks::Status::SUCCESS);
  EXPECT_EQ(h.run(task("wave")).reason, tasks::Reason::hand_full);
}

TEST(WaveTask, DeclaresItsParameterAndTheServerAnnouncesIt) {
  Harness h;
  const auto served = h.robot.served_tasks();
  const auto* wave = tasks::find_declaration(served, "wave");
  ASSERT_NE(wave, nullptr);
  ASSERT_EQ(wave->parameters.size(), 1u);
  EXPECT_EQ(wave->parameters[0].name, "times");
  EXPECT_EQ(wave->parameters[0].type, tasks::ParameterType::integer);
  EXPECT_EQ(wave->parameters[0].default_value, "3");
}

}  // namespace
}  // namespace errand::sim::testing
