// open_door's skill on the simulated robot (skill.cpp), compiled into the simulator's tests: the
// base never opens a door itself, it names the one in its way; open_door at that door opens it,
// takes its time, and a locked one opens only when someone comes when asked.
#include <gtest/gtest.h>

#include <algorithm>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

using tasks::Status;

// Every door closed: the robot starts in the kitchen, shut in. The base never opens a door
// itself; it names the one in its way, and open_door at that door opens it.
TEST(OpenDoorSkill, AClosedDoorInTheWayIsNamedAndOpenDoorOpensIt) {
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

TEST(OpenDoorSkill, ALockedDoorOpensOnlyWhenSomeoneComesWhenAsked) {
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
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const FaultEvent& e) {
    return e.kind == "door_closed";
  })) << "the referee names the locked door as the cause";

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

TEST(OpenDoorSkill, OpenDoorNeedsADoor) {
  Harness h(quiet_options(7));
  auto open = task("open_door");
  open.location = "fridge door";
  EXPECT_EQ(h.run(open).reason, tasks::Reason::not_found);
  open.location.clear();  // the nearest door within reach: none from the kitchen's far corner
  h.robot.body().set_pose({0.6, 0.6, 0.0});
  EXPECT_EQ(h.run(open).reason, tasks::Reason::not_found);
}

}  // namespace
}  // namespace errand::sim::testing
