// One place per task type (issue 13): the planner's whole-plan rules ask a type's declared
// properties rather than its name, and the files that plan, word and interleave name no type.

#include "errand/planner/task_rules.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "errand/planner/plan.hpp"
#include "fake_robot.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using language::PersonRef;
using testing::FakeMap;

std::string source(const std::string& path) {
  std::ifstream in(std::string(ERRAND_SOURCE_DIR) + "/" + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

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

// The files that plan, word, interleave and run frames name no type that has rules: what they
// know of a type they ask its TaskRules. (A literal here would be knowledge outside the type's
// file.) The task planner still says "count" for the count skill's result key and "stop" and
// "continue" for the reason codes of the interruptions; those are not types.
TEST(TaskRules, ThePlannersSharedFilesNameNoTaskType) {
  struct Shared {
    const char* path;
    std::set<std::string> allowed;
  };
  for (const auto& [path, allowed] : {Shared{"src/planner/plan_builder.cpp", {}}, Shared{"src/planner/describe.cpp", {}},
                                      Shared{"src/planner/interleave.cpp", {}},
                                      Shared{"src/planner/task_planner.cpp", {"count", "stop", "continue"}}}) {
    const auto text = source(path);
    ASSERT_FALSE(text.empty()) << path;
    for (const auto& rules : all_rules()) {
      if (allowed.contains(std::string(rules.type))) continue;
      const std::string literal = "\"" + std::string(rules.type) + "\"";
      EXPECT_EQ(text.find(literal), std::string::npos) << path << " names " << literal;
    }
  }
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
