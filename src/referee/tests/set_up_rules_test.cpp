// One place per task type (issue 13): the files of the planner and the referee that plan, run,
// set up, judge and draw commands name no task type; what they know of a type they ask its
// declarations (the planner's TaskRules in src/planner/rules/, the referee's SetUpRules in
// src/referee/set_up/). A literal in them would be knowledge outside the type's file.

#include <gtest/gtest.h>

#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

#include "errand/planner/task_rules.hpp"

namespace errand::referee {
namespace {

struct Shared {
  const char* path;
  std::set<std::string> allowed;  // quoted words that are not types there
};

void expect_no_task_type_named(std::initializer_list<Shared> files) {
  for (const auto& [path, allowed] : files) {
    std::ifstream in(std::string(ERRAND_SOURCE_DIR) + "/" + path);
    std::stringstream read;
    read << in.rdbuf();
    const auto text = read.str();
    ASSERT_FALSE(text.empty()) << path;
    for (const auto& rules : planner::all_rules()) {
      if (allowed.contains(std::string(rules.type))) continue;
      const std::string literal = "\"" + std::string(rules.type) + "\"";
      EXPECT_EQ(text.find(literal), std::string::npos) << path << " names " << literal;
    }
  }
}

// The task planner still says "count" for the count skill's result key and "stop" and
// "continue" for the reason codes of the interruptions; those are not types.
TEST(TaskRules, ThePlannersSharedFilesNameNoTaskType) {
  expect_no_task_type_named({{"src/planner/plan_builder.cpp", {}},
                             {"src/planner/describe.cpp", {}},
                             {"src/planner/interleave.cpp", {}},
                             {"src/planner/task_planner.cpp", {"count", "stop", "continue"}}});
}

// scene.cpp reads the count skill's result key "count", and mutate.cpp names the slot "place" it
// changes; those are not types.
TEST(RefereeSetUp, TheRefereesSharedFilesNameNoTaskType) {
  expect_no_task_type_named({{"src/referee/scenario.cpp", {}},
                             {"src/referee/scenario_builder.hpp", {}},
                             {"src/referee/set_up_rules.hpp", {}},
                             {"src/referee/checks.cpp", {}},
                             {"src/referee/judge.cpp", {}},
                             {"src/referee/scene.cpp", {"count"}},
                             {"src/referee/mutate.cpp", {"place"}}});
}

}  // namespace
}  // namespace errand::referee
