// One place per task type (issue 13): the planner's whole-plan rules ask a type's declared
// properties rather than its name. (That the planner's shared files name no type is checked with
// the referee's, in src/referee/tests/set_up_rules_test.cpp.)

#include "errand/planner/task_rules.hpp"

#include <gtest/gtest.h>

#include <set>

#include "errand/planner/plan.hpp"
#include "fake_robot.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using language::PersonRef;
using testing::FakeMap;

TEST(TaskRules, EveryTypeHasOneSetOfRulesThatPlansAndWordsIt) {
  std::set<std::string_view> seen;
  for (const auto& rules : all_rules()) {
    EXPECT_TRUE(seen.insert(rules.type).second) << rules.type << " has two sets of rules";
    EXPECT_NE(rules.plan, nullptr) << rules.type;
    EXPECT_EQ(rules_for(rules.type), &rules);
    if (rules.hand == Hand::puts_down) {
      EXPECT_NE(rules.puts_at, nullptr) << rules.type << " puts the thing down nowhere";
      EXPECT_NE(rules.doing, nullptr) << rules.type << " has no word for what it failed to do";
    }
    if (rules.observes) {
      EXPECT_NE(rules.tell, nullptr) << rules.type << " observes but cannot tell what it saw";
    }
  }
  EXPECT_EQ(rules_for("wave"), nullptr);  // passed on as said: the skill side alone knows it
}

// What the task planner reads of a type instead of its name: one type per interruption (its
// name is the reason code), and a count's number and second look from the count's own rules.
TEST(TaskRules, TheTaskPlannerFindsInterruptionsCountsAndDoorOpenersByDeclaration) {
  for (const auto kind : {Interrupt::stop, Interrupt::continue_task}) {
    int declaring = 0;
    for (const auto& rules : all_rules()) declaring += rules.interrupts == kind ? 1 : 0;
    EXPECT_EQ(declaring, 1);
  }
  const auto* count = rules_for("count");
  ASSERT_NE(count, nullptr);
  ASSERT_NE(count->how_many, nullptr);
  EXPECT_EQ(count->how_many({{"count", "3"}}), 3);
  EXPECT_EQ(count->how_many({{"count", "three"}}), std::nullopt);  // no whole number: none seen
  EXPECT_EQ(count->how_many({{"id", "apple_1"}}), std::nullopt);
  ASSERT_NE(count->with_second_look, nullptr);
  auto both = count->with_second_look(
      {{"count", "1"}, {"id", "apple_1"}, {"name", "apple"}},
      {{"count", "2"}, {"id", "apple_1"}, {"id", "apple_2"}, {"name", "apple"}, {"name", "apple"}});
  ASSERT_FALSE(both.empty());
  EXPECT_EQ(both.front().key, "count");
  EXPECT_EQ(both.front().value, "2") << "the apple both looks saw is one apple";
  int openers = 0;
  for (const auto& rules : all_rules()) openers += rules.opens_door != nullptr ? 1 : 0;
  EXPECT_EQ(openers, 1);
}

PlanContext in_kitchen() {
  PlanContext context;
  context.robot.room = "kitchen";
  context.operator_place = "living room";
  return context;
}

// A type declares which of version 2's additions it carries out; the others are refused up
// front, whatever the type is called.
TEST(TaskRules, QuantitiesAndChoicesAreRefusedForTypesThatDoNotDeclareThem) {
  FakeMap map;
  auto refused = [&](Frame frame) { return !build_plan({frame}, map, in_kitchen()).refusals.empty(); };
  EXPECT_TRUE(refused(Frame{.task = "count", .category = "drink", .at = "kitchen", .quantity = 2}));
  EXPECT_TRUE(refused(Frame{.task = "polish", .object = "plate", .quantity = Frame::all}));
  EXPECT_TRUE(refused(Frame{.task = "place", .object = "plate", .on = "counter", .pick = "heaviest"}));
  EXPECT_TRUE(refused(Frame{.task = "deliver", .object = "plate", .except = "cup"}));
  EXPECT_FALSE(refused(Frame{.task = "find_object", .category = "drink", .at = "kitchen", .quantity = 2}));
  EXPECT_FALSE(refused(Frame{.task = "grab", .category = "drink", .from = "counter", .pick = "heaviest"}));
  EXPECT_FALSE(refused(Frame{.task = "find_object", .category = "drink", .except = "cola"}));
}

// A grab followed by what puts the thing down keeps off where it goes (Hand::puts_down,
// puts_at): "put a cup in the dishwasher" is not the cup already in it.
TEST(TaskRules, AGrabLeavesAloneWhatStandsWhereThePutDownTakesIt) {
  FakeMap map;
  Frame grab{.task = "grab", .object = "plate"};
  Frame place{.task = "place", .object = "plate", .on = "counter"};
  auto plan = build_plan({grab, place}, map, in_kitchen());
  bool kept_off = false;
  for (const auto& step : plan.steps)
    if (step.info.type == "grab") kept_off = kept_off || step.not_from == "counter";
  EXPECT_TRUE(kept_off);
  // A delivery to a person puts it nowhere: nothing is kept off.
  Frame deliver{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}};
  auto handed = build_plan({grab, deliver}, map, in_kitchen());
  for (const auto& step : handed.steps) EXPECT_TRUE(step.not_from.empty()) << step.info.type;
}

}  // namespace
}  // namespace errand::planner
