// Faults by config, their reason codes, transient retries, timeouts through a freezing skill,
// and determinism per seed.

#include <gtest/gtest.h>

#include <algorithm>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

using tasks::Status;

SimOptions with_faults(FaultConfig faults, std::uint64_t seed = 7) {
  SimOptions options = quiet_options(seed);
  options.faults = std::move(faults);
  return options;
}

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

// Every door closed: the robot starts in the kitchen, shut in. The base never opens a door
// itself; it names the one in its way, and open_door at that door opens it.
TEST(Faults, AClosedDoorInTheWayIsNamedAndOpenDoorOpensIt) {
  auto go = task("navigate");
  go.location = "bedroom";
  Harness h(with_faults({.closed_door_rate = 1.0, .openable_door_share = 1.0}));
  h.robot.body().set_pose({0.6, 0.6, 0.0});  // the kitchen's far corner, away from both doors
  auto status = h.run(go);
  ASSERT_EQ(status.status, Status::ERROR);
  EXPECT_EQ(status.reason, tasks::Reason::unreachable);
  EXPECT_NE(status.info.find("closed door"), std::string::npos) << "it says why: " << status.info;
  EXPECT_EQ(result(status, "door"), "door_kb") << "the door on the shortest way to the bedroom";
  EXPECT_EQ(h.room(), "kitchen");

  auto open = task("open_door");
  open.location = "bedroom door";
  EXPECT_EQ(h.run(open).reason, tasks::Reason::out_of_reach) << "the robot is not at the door yet";
  auto to_door = task("navigate");
  to_door.location = "door_kb";
  ASSERT_EQ(h.run(to_door).status, Status::SUCCESS);
  EXPECT_EQ(h.room(), "kitchen") << "it waits on its side of the closed door";
  const double before = h.now;
  status = h.run(open);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "opened_by"), "robot");
  EXPECT_GE(h.now - before, h.robot.body().config().door_open_time) << "opening takes its time";
  EXPECT_TRUE(h.robot.ground_truth().door("door_kb")->open);
  EXPECT_FALSE(h.robot.ground_truth().door("door_kl")->open) << "only that door";
  status = h.run(go);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.room(), "bedroom");
  // Opening an open door changes nothing.
  status = h.run(open);
  EXPECT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(result(status, "opened_by"), "");
}

TEST(Faults, ALockedDoorOpensOnlyWhenSomeoneComesWhenAsked) {
  auto at_door = [](Harness& h) {
    auto to_door = task("navigate");
    to_door.location = "door_kb";
    return h.run(to_door).status == Status::SUCCESS;
  };
  auto open = task("open_door");
  open.location = "door_kb";
  Harness nobody(with_faults({.closed_door_rate = 1.0, .openable_door_share = 0.0, .door_help_rate = 0.0}));
  ASSERT_TRUE(at_door(nobody));
  auto status = nobody.run(open);
  EXPECT_EQ(status.status, Status::ERROR);
  EXPECT_EQ(status.reason, tasks::Reason::unreachable);
  EXPECT_NE(status.info.find("locked"), std::string::npos) << status.info;
  EXPECT_FALSE(nobody.robot.ground_truth().door("door_kb")->open);
  const auto& lines = nobody.robot.body().speech_log();
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().text.find("Could someone open it"), std::string::npos) << "it asks aloud";
  const auto& log = nobody.robot.fault_log();
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const FaultEvent& e) { return e.kind == "door_closed"; }))
      << "the referee names the locked door as the cause";

  Harness helped(with_faults({.closed_door_rate = 1.0, .openable_door_share = 0.0, .door_help_rate = 1.0}));
  ASSERT_TRUE(at_door(helped));
  status = helped.run(open);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "opened_by"), "someone");
  EXPECT_TRUE(helped.robot.ground_truth().door("door_kb")->open);
  const auto& helped_log = helped.robot.fault_log();
  EXPECT_TRUE(std::any_of(helped_log.begin(), helped_log.end(),
                          [](const FaultEvent& e) { return e.kind == "door_opened_by_someone"; }));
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

TEST(Faults, OpenDoorNeedsADoor) {
  Harness h(quiet_options(7));
  auto open = task("open_door");
  open.location = "fridge door";
  EXPECT_EQ(h.run(open).reason, tasks::Reason::not_found);
  open.location.clear();  // the nearest door within reach: none from the kitchen's far corner
  h.robot.body().set_pose({0.6, 0.6, 0.0});
  EXPECT_EQ(h.run(open).reason, tasks::Reason::not_found);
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
