// Faults by config, their reason codes, transient retries, timeouts through a freezing skill,
// and determinism per seed.

#include <gtest/gtest.h>

#include <algorithm>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

using tasks::Status;

tasks::TaskInfo grab_coke() {
  auto grab = task("grab");
  grab.object = "coke";
  grab.location = "table";
  return grab;
}

TEST(Faults, EveryGraspFailsAtRateOne) {
  Harness h(with_faults({.grasp_failure_rate = 1.0}));
  h.go("table");
  auto status = h.run(grab_coke());
  EXPECT_EQ(status.status, Status::ERROR);
  EXPECT_EQ(status.reason, tasks::Reason::grasp_failed);
  EXPECT_TRUE(h.robot.held_object().empty());
  EXPECT_EQ(h.robot.ground_truth().object("coke")->placement.location, "table");
  // Stopping the failed task cleans up: the arm comes home.
  h.robot.server().handle(tasks::StopTask{0, "grab"}, h.now);
  h.run_for(3.0);
  EXPECT_EQ(h.robot.arm(), ArmState::home);
}

TEST(Faults, TransientGraspFailuresGiveWayToARetry) {
  Harness h(with_faults({.grasp_failure_rate = 0.5}));
  h.go("table");
  int tries = 0;
  tasks::TaskStatus status;
  do {
    status = h.run(grab_coke());
    ++tries;
  } while (status.reason == tasks::Reason::grasp_failed && tries < 30);
  EXPECT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(h.robot.held_object(), "coke");
}

TEST(Faults, AClosedDoorBlocksTheView) {
  Harness h(quiet_options(7));
  h.robot.body().set_pose({4.4, 1.5, 0.0});  // in the kitchen, before the kitchen door
  const world::Point2 beyond{5.6, 1.5};       // just past it, in the living room
  EXPECT_TRUE(h.robot.body().in_sight(beyond, 7.0, 0.0));
  world::UpdateRequest close;
  close.set_door_open("door_kl", false);
  ASSERT_TRUE(h.robot.ground_truth().apply(close).applied);
  EXPECT_FALSE(h.robot.body().in_sight(beyond, 7.0, 0.0)) << "a closed door is a wall to the eye";
  close.set_door_open("door_lb", false);  // a door given as one point shuts a door-wide gap
  ASSERT_TRUE(h.robot.ground_truth().apply(close).applied);
  h.robot.body().set_pose({7.5, 3.4, 1.57});
  EXPECT_FALSE(h.robot.body().in_sight({7.5, 4.6}, 7.0, 0.0));
}

TEST(Faults, UnreachableTargetsAndRates) {
  Harness h(with_faults({.unreachable_targets = {"living room"}}));
  auto go = task("navigate");
  go.location = "living_room";
  EXPECT_EQ(h.run(go).reason, tasks::Reason::unreachable);
  go.location = "bedroom";
  EXPECT_EQ(h.run(go).status, Status::SUCCESS);
  Harness always(with_faults({.unreachable_rate = 1.0}));
  EXPECT_EQ(always.run(go).reason, tasks::Reason::unreachable);
}

TEST(Faults, PerceptionMissesEverythingAtRateOne) {
  Harness h(with_faults({.perception_miss_rate = 1.0}));
  h.go("table");
  auto find = task("find_object");
  find.object = "coke";
  EXPECT_EQ(h.run(find).reason, tasks::Reason::not_found);
  auto count = with(task("count"), "what", "objects");
  count.location = "table";
  EXPECT_EQ(result(h.run(count), "count"), "0");
}

TEST(Faults, WrongObjectRecognised) {
  Harness h(with_faults({.misclassification_rate = 1.0}));
  h.go("table");
  auto status = h.run(grab_coke());
  ASSERT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(h.robot.held_object(), "milk");  // what a referee catches
}

TEST(Faults, FrozenSkillNeverReportsAndTheTimeoutEndsIt) {
  SimOptions options = with_faults({.frozen_tasks = {"navigate"}});
  options.tasks.timeouts["navigate"] = 20.0;
  Harness h(options);
  auto go = task("navigate");
  go.location = "bedroom";
  h.start(go);
  h.run_for(19.5);
  EXPECT_EQ(h.robot.server().status_of("navigate").status, Status::RUNNING);
  EXPECT_FALSE(h.robot.base_moving());
  h.run_for(1.0);
  auto status = h.robot.server().status_of("navigate");
  EXPECT_EQ(status.state, tasks::State::ERROR);
  EXPECT_EQ(status.reason, tasks::Reason::timeout);
  EXPECT_EQ(h.room(), "kitchen");
  // Other tasks are not frozen.
  EXPECT_EQ(h.run(with(task("talk"), "topic", "time")).status, Status::SUCCESS);
}

// The outcomes of a fixed series of tasks under the default faults.
std::vector<std::string> series(std::uint64_t seed) {
  SimOptions options = quiet_options(seed);
  options.faults = load_faults("default");
  options.faults.perception_miss_rate = 0.3;
  options.faults.grasp_failure_rate = 0.4;
  Harness h(options);
  std::vector<std::string> outcomes;
  auto go = task("navigate");
  go.location = "table";
  for (int i = 0; i < 12; ++i) {
    auto status = h.run(go);
    auto grab = h.run(grab_coke());
    outcomes.push_back(std::string(tasks::to_string(status.reason)) + "/" + std::string(tasks::to_string(grab.reason)) + "/" + h.robot.held_object() + "/" +
                       std::to_string(h.robot.robot_pose().x));
    if (!h.robot.held_object().empty()) {
      auto place = task("place");
      place.location = "table";
      outcomes.push_back(std::string(tasks::to_string(h.run(place).reason)));
    }
  }
  return outcomes;
}

TEST(Determinism, SameSeedSameRun) {
  EXPECT_EQ(series(42), series(42));
}

TEST(Determinism, SeedsChangeTheRun) {
  const auto first = series(1);
  bool differs = false;
  for (std::uint64_t seed = 2; seed < 8 && !differs; ++seed) differs = series(seed) != first;
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace errand::sim::testing
