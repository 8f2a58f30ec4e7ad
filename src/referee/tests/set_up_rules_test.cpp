// One place per task type (issue 13), on the referee's side: the files that set scenarios up,
// judge checks and draw the scene name no task type; each type's set-up and evidence live in
// src/referee/set_up/<type>.cpp.

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "errand/planner/task_rules.hpp"

namespace errand::referee {
namespace {

std::string source(const std::string& path) {
  std::ifstream in(std::string(ERRAND_SOURCE_DIR) + "/" + path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// scene.cpp reads the count skill's result key "count", and mutate.cpp names the slot "place" it
// changes; those are not types.
TEST(RefereeSetUp, TheRefereesSharedFilesNameNoTaskType) {
  struct Shared {
    const char* path;
    std::set<std::string> allowed;
  };
  for (const auto& [path, allowed] :
       {Shared{"src/referee/scenario.cpp", {}}, Shared{"src/referee/scenario_builder.hpp", {}},
        Shared{"src/referee/set_up_rules.hpp", {}}, Shared{"src/referee/checks.cpp", {}},
        Shared{"src/referee/judge.cpp", {}}, Shared{"src/referee/scene.cpp", {"count"}},
        Shared{"src/referee/mutate.cpp", {"place"}}}) {
    const auto text = source(path);
    ASSERT_FALSE(text.empty()) << path;
    for (const auto& rules : planner::all_rules()) {
      if (allowed.contains(std::string(rules.type))) continue;
      const std::string literal = "\"" + std::string(rules.type) + "\"";
      EXPECT_EQ(text.find(literal), std::string::npos) << path << " names " << literal;
    }
  }
}

}  // namespace
}  // namespace errand::referee
