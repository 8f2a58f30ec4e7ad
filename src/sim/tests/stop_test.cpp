// StopTask at any moment leaves the robot clean: base stopped, arm home, nothing half-held,
// nobody left walking. Parameterised over tasks and over many stop times.

#include <gtest/gtest.h>

#include <functional>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

struct Scenario {
  std::string name;
  std::function<void(Harness&)> prepare;  // brings the robot to where the task starts
  std::function<tasks::TaskInfo()> request;
};

void hold_coke_at_table(Harness& h) {
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, tasks::Status::SUCCESS);
}

std::vector<Scenario> scenarios() {
  return {
      {"grab", [](Harness& h) { h.go("table"); },
       [] { auto t = task("grab"); t.object = "coke"; t.location = "table"; return t; }},
      {"navigate", [](Harness&) {}, [] { auto t = task("navigate"); t.location = "bedroom"; return t; }},
      {"place", hold_coke_at_table, [] { auto t = task("place"); t.location = "table"; return t; }},
      {"deliver", hold_coke_at_table, [] { auto t = task("deliver"); t.person.name = "Jane"; return t; }},
      {"follow", [](Harness& h) { h.go("living room"); },
       [] { auto t = with(task("follow"), "to", "bedroom"); t.person.name = "Jane"; return t; }},
      {"guide", [](Harness& h) { h.go("living room"); },
       [] { auto t = task("guide"); t.person.name = "Jane"; t.location = "kitchen"; return t; }},
      {"wave", [](Harness&) {}, [] { return task("wave"); }},
      {"count", [](Harness& h) { h.go("table"); },
       [] { auto t = with(task("count"), "what", "objects"); t.location = "table"; return t; }},
  };
}

// Every object is on or in a location, on the floor, in the robot's hand or a person's.
void expect_every_object_accounted_for(const Harness& h) {
  for (const auto& object : h.robot.ground_truth().semantic().objects) {
    const std::string holder = h.robot.holder_of(object.id);
    if (holder.empty()) {
      EXPECT_TRUE(!object.placement.location.empty() || object.placement.position) << object.id;
    } else if (holder == "robot") {
      EXPECT_EQ(h.robot.held_object(), object.id);
    }
  }
}

class StopAtAnyMoment : public ::testing::TestWithParam<std::tuple<std::size_t, double>> {};

TEST_P(StopAtAnyMoment, LeavesTheRobotClean) {
  const Scenario scenario = scenarios()[std::get<0>(GetParam())];
  const double stop_after = std::get<1>(GetParam());
  Harness h;
  scenario.prepare(h);
  const std::string held_before = h.robot.held_object();
  const tasks::TaskInfo info = scenario.request();
  h.start(info);
  h.run_for(stop_after);
  const bool was_running = h.robot.server().status_of(info.type).state == tasks::State::PERFORMING_TASK;
  h.robot.server().handle(tasks::StopTask{0, info.type}, h.now);
  for (int i = 0; i < 100 && h.robot.server().status_of(info.type).state != tasks::State::READY; ++i) h.step();

  auto status = h.robot.server().status_of(info.type);
  EXPECT_EQ(status.state, tasks::State::READY);
  if (was_running) {
    EXPECT_EQ(status.reason, tasks::Reason::stopped);
  }
  EXPECT_FALSE(h.robot.base_moving());
  EXPECT_EQ(h.robot.arm(), ArmState::home);
  EXPECT_TRUE(h.robot.body().escorted().empty());
  EXPECT_FALSE(h.robot.body().person_walking("jane"));
  // The hand holds what it held before, or what a finished grab took, never half an object.
  if (scenario.name == "grab") {
    if (was_running) {
      EXPECT_TRUE(h.robot.held_object().empty());
    }
    if (h.robot.held_object().empty()) {
      EXPECT_EQ(h.robot.ground_truth().object("coke")->placement.location, "table");
    }
  } else if (was_running) {
    EXPECT_EQ(h.robot.held_object(), held_before);
  }
  expect_every_object_accounted_for(h);
  // Still of use afterwards: the robot can drive.
  auto go = task("navigate");
  go.location = "kitchen";
  EXPECT_EQ(h.run(go).status, tasks::Status::SUCCESS);
}

std::string scenario_name(const ::testing::TestParamInfo<std::tuple<std::size_t, double>>& info) {
  return scenarios()[std::get<0>(info.param)].name + "_after_" +
         std::to_string(static_cast<int>(std::get<1>(info.param) * 10)) + "ds";
}

INSTANTIATE_TEST_SUITE_P(TasksAndTimes, StopAtAnyMoment,
                         ::testing::Combine(::testing::Range<std::size_t>(0, 8),
                                            ::testing::Values(0.0, 0.1, 0.3, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0,
                                                              6.5, 8.0, 12.0, 20.0)),
                         scenario_name);

}  // namespace
}  // namespace errand::sim::testing
