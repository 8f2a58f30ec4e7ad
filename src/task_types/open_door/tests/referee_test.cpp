// open_door's set-up (set_up.cpp) and its check, compiled into the referee's tests: the door
// meant is shut in the truth while the robot's map says open, an unclear door is not checked as
// if it were clear, the check holds only for a door really open that this robot's open_door
// opened, and the command said, planned, done and judged end to end.
#include <gtest/gtest.h>

#include "referee_testing.hpp"

namespace errand::referee {
namespace {

using namespace testing;
using sim::testing::home_world;

struct OpenDoorJudging : Fixture {};
struct OpenDoorRefereed : IncheonBench {};

TEST(OpenDoorSetUp, TheDoorToBeOpenedIsShutAndTheOneOnTheRobotsWay) {
  auto map = home_world();
  auto scenario = set_up_scenario(map, frames_of(R"([{"task": "open_door", "at": "kitchen"}])"), quiet());
  ASSERT_TRUE(scenario.problem.empty()) << scenario.problem;
  ASSERT_TRUE(scenario.unchecked.empty()) << scenario.unchecked.front();
  ASSERT_EQ(scenario.checks.size(), 1u);
  const auto& check = scenario.checks[0];
  EXPECT_EQ(check.kind, CheckKind::door_opened);
  const auto* start = scenario.truth.room_at(scenario.start_pose.position());
  ASSERT_NE(start, nullptr);
  const auto* door = scenario.truth.door(check.place_id);
  ASSERT_NE(door, nullptr);
  EXPECT_TRUE((door->room_a == "kitchen" && door->room_b == start->id) ||
              (door->room_b == "kitchen" && door->room_a == start->id))
      << check.place_id << " from " << start->id;
  EXPECT_FALSE(door->open) << "shut in the truth";
  EXPECT_TRUE(map.door(check.place_id)->open) << "the robot's map still says open";
  EXPECT_FALSE(scenario.trivial);
}

TEST(OpenDoorSetUp, AnUnclearDoorIsNotCheckedAsIfItWereClear) {
  auto map = home_world();  // every room of the test home has two doors
  auto scenario = set_up_scenario(map, frames_of(R"([{"task": "open_door"}])"), quiet());
  ASSERT_EQ(scenario.unchecked.size(), 1u);
  EXPECT_NE(scenario.unchecked[0].find("which door"), std::string::npos) << scenario.unchecked[0];
}

TEST_F(OpenDoorJudging, ADoorIsOpenedOnlyWhenItIsReallyOpenAndTheRobotOpenedIt) {
  auto shut = [](world::World& world, bool open) {
    world::UpdateRequest update;
    update.set_door_open("door_kl", open);
    ASSERT_TRUE(world.apply(update).applied);
  };
  shut(before, false);
  auto kitchen_door = check(CheckKind::door_opened);
  kitchen_door.place_id = "door_kl";
  EXPECT_FALSE(holds_before_the_run(kitchen_door, before, {3.5, 2.5, 0.0}, 1.2));

  shut(after, false);
  run("open_door", {5.0, 1.5, 0.0}).results = {{"door", "door_kl"}};
  EXPECT_FALSE(judge_check(kitchen_door, record, 0.0).done) << "the robot said so, but the door is shut";

  shut(after, true);
  EXPECT_TRUE(judge_check(kitchen_door, record, 0.0).done);
  EXPECT_FALSE(judge_check(kitchen_door, record, 100.0).done) << "opened before the frame's turn";

  auto bedroom_door = kitchen_door;
  bedroom_door.place_id = "door_kb";
  EXPECT_FALSE(judge_check(bedroom_door, record, 0.0).done) << "another door was opened";

  record.skills.back().succeeded = false;
  EXPECT_FALSE(judge_check(kitchen_door, record, 0.0).done) << "open now, but not by this robot's open_door";
}

// open_door end to end: said, planned by its rules, done by the simulated robot at a door the
// referee shut (the robot's map still says open), and judged from the ground truth.
TEST_F(OpenDoorRefereed, TheDoorToARoomIsOpenedWhenAsked) {
  auto parsed = parser_->parse("open the door to the kitchen");
  ASSERT_TRUE(parsed.ok) << parsed.error;
  auto refereed = referee_command(bench(false), parsed.steps, parsed.steps, 1);
  ASSERT_TRUE(refereed.scenario.unchecked.empty()) << refereed.scenario.unchecked.front();
  ASSERT_TRUE(refereed.verdict.has_value()) << refereed.scenario.problem;
  EXPECT_TRUE(refereed.verdict->solved) << refereed.verdict->reason;
  // Meant another door: opening the kitchen's is no success.
  auto other = parsed.steps;
  other[0].at = "laundry";
  auto wrong = referee_command(bench(false), other, parsed.steps, 1);
  ASSERT_TRUE(wrong.verdict.has_value()) << wrong.scenario.problem;
  EXPECT_FALSE(wrong.verdict->solved);
}

}  // namespace
}  // namespace errand::referee
