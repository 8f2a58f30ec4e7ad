// open_door's planning (planning.cpp), compiled into the planner's tests: which door a frame
// means, the drive there and the opening; and, while running, the door in the way that is
// opened and the drive tried again, the belief, and the recoveries when it stays shut.
#include <gtest/gtest.h>

#include <algorithm>

#include "planner_testing.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using namespace testing;

// Which door a frame means, then drive there and open it.
TEST(OpenDoorPlans, TheDoorToARoomIsTheOneOnTheWayThere) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "open_door", .at = "kitchen"}}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(plan.steps[0].info.location, "kitchen door");
  EXPECT_EQ(plan.steps[1].info.location, "kitchen door");
  EXPECT_EQ(plan.steps[1].origin, StepOrigin::command);
  EXPECT_EQ(describe_step(plan.steps[1].info), "open the kitchen door");
  // From the bedroom, the kitchen's other door.
  auto from_bedroom = build_plan({Frame{.task = "open_door", .at = "kitchen"}}, map, context_in("bedroom"));
  ASSERT_EQ(types_of(from_bedroom), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(from_bedroom.steps[1].info.location, "bedroom door");
  // A room with one door: that door, from anywhere.
  auto bedroom = build_plan({Frame{.task = "open_door", .at = "bedroom"}}, map, context_in("living room"));
  ASSERT_EQ(types_of(bedroom), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(bedroom.steps[1].info.location, "bedroom door");
  // A door by its name.
  auto named = build_plan({Frame{.task = "open_door", .at = "bedroom door"}}, map, context_in("kitchen"));
  ASSERT_EQ(types_of(named), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(named.steps[1].info.location, "bedroom door");
}

TEST(OpenDoorPlans, TheDoorHereIsTheRoomsOnlyDoor) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "open_door"}}, map, context_in("bedroom"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(plan.steps[1].info.location, "bedroom door");
  EXPECT_TRUE(plan.steps[1].skip_reason.empty());
}

TEST(OpenDoorPlans, AnUnclearOrWrongDoorIsRefusedNotGuessed) {
  FakeMap map;
  auto expect_refused = [&](const Frame& frame, const std::string& room, const std::string& reason) {
    auto plan = build_plan({frame}, map, context_in(room));
    ASSERT_EQ(plan.steps.size(), 1u) << room << ": " << ::testing::PrintToString(types_of(plan));
    EXPECT_EQ(plan.steps[0].info.type, "open_door");
    EXPECT_EQ(plan.steps[0].skip_reason, reason) << plan.steps[0].skip_message;
    EXPECT_FALSE(plan.steps[0].skip_message.empty());
  };
  expect_refused(Frame{.task = "open_door"}, "kitchen", "which_door");                  // two doors here
  expect_refused(Frame{.task = "open_door"}, "", "which_door");                         // where is "here"?
  expect_refused(Frame{.task = "open_door"}, "office", "no_door");                      // none here
  expect_refused(Frame{.task = "open_door", .at = "kitchen"}, "office", "which_door");  // not next door
  expect_refused(Frame{.task = "open_door", .at = "sofa"}, "living room", "not_a_door");
  expect_refused(Frame{.task = "open_door", .at = "attic"}, "living room", "unknown_place");
  expect_refused(Frame{.task = "open_door", .at = "office"}, "living room", "no_door");
}

TEST(OpenDoorRuns, AClosedDoorInTheWayIsOpenedAndTheDriveTriedAgain) {
  Fixture f;
  f.skills.add_type("open_door");
  f.skills.script("navigate", {fail("unreachable", 1.0, {{"door", "bedroom door"}})});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("open_door"));
  auto starts = f.skills.starts();
  ASSERT_EQ(starts.size(), 4u) << ::testing::PrintToString(f.skills.started_types()) << report.to_text();
  EXPECT_EQ(starts[1].info.type, "navigate");
  EXPECT_EQ(starts[1].info.location, "bedroom door") << "to the door first";
  EXPECT_EQ(starts[2].info.type, "open_door");
  EXPECT_EQ(starts[2].info.location, "bedroom door");
  EXPECT_EQ(starts[3].info.type, "navigate");
  EXPECT_EQ(starts[3].info.location, "bedroom");
}

TEST(OpenDoorRuns, ADoorOpenedOnRequestIsOpenInTheRobotsBelief) {
  Fixture f;
  f.skills.add_type("open_door");
  const auto& report = f.run_frames({Frame{.task = "open_door", .at = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(f.skills.started_types(), (std::vector<std::string>{"navigate", "open_door"}));
  EXPECT_EQ(f.planner->belief().opened_doors, (std::vector<std::string>{"bedroom door"}));
  EXPECT_NE(report.to_text().find("open the door to the bedroom"), std::string::npos) << report.to_text();
}

TEST(OpenDoorRuns, ADoorThatStaysShutIsNotInTheBelief) {
  Fixture f;
  f.skills.add_type("open_door");
  f.skills.script("open_door", {fail("unreachable"), fail("unreachable"), fail("unreachable")});
  const auto& report = f.run_frames({Frame{.task = "open_door", .at = "bedroom"}});
  EXPECT_FALSE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.planner->belief().opened_doors.empty());
}

// Locked, and nobody came: asking again brings nobody, but the drive may find another way round.
TEST(OpenDoorRuns, ADoorThatStaysShutIsNotAskedAgainAndTheWayRoundIsTried) {
  Fixture f;
  f.skills.add_type("open_door");
  f.skills.script("navigate", {fail("unreachable", 1.0, {{"door", "bedroom door"}}), succeed(), succeed()});
  f.skills.script("open_door", {fail("unreachable")});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  auto types = f.skills.started_types();
  EXPECT_EQ(std::count(types.begin(), types.end(), "open_door"), 1);
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 0);
  EXPECT_EQ(f.skills.starts().back().info.location, "bedroom");
}

TEST(OpenDoorRuns, ADoorThatStaysShutWithNoWayRoundFailsTheStep) {
  Fixture f;
  f.skills.add_type("open_door");
  const Behaviour shut = fail("unreachable", 1.0, {{"door", "bedroom door"}});
  f.skills.script("navigate", {shut, succeed(), shut, shut, shut, shut});
  f.skills.script("open_door", {fail("unreachable"), fail("unreachable")});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_FALSE(report.carried_out);
  auto types = f.skills.started_types();
  EXPECT_EQ(std::count(types.begin(), types.end(), "open_door"), 1) << "the same door is not tried twice";
}

TEST(OpenDoorRuns, AnOpenDoorThatTimedOutIsTriedAgain) {
  Fixture f;
  f.skills.add_type("open_door");
  f.skills.script("navigate", {fail("unreachable", 1.0, {{"door", "bedroom door"}})});
  f.skills.script("open_door", {fail("timeout")});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 1);
}

TEST(OpenDoorRuns, ARobotWithoutOpenDoorDoesNotGetOne) {
  Fixture f;
  f.skills.script("navigate", {fail("unreachable", 1.0, {{"door", "bedroom door"}})});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << "a plain retry: " << report.to_text();
  EXPECT_FALSE(f.has_decision("open_door"));
  auto types = f.skills.started_types();
  EXPECT_EQ(std::count(types.begin(), types.end(), "open_door"), 0);
}

}  // namespace
}  // namespace errand::planner
