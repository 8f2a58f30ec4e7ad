// One place per task type (issue 13): the files of the planner and the referee that plan, run,
// set up, judge and draw commands name no task type; what they know of a type they ask its
// declarations (the planner's TaskRules in src/planner/rules/, the referee's SetUpRules in
// src/referee/set_up/). A literal in them would be knowledge outside the type's file.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <initializer_list>
#include <set>
#include <sstream>

#include "errand/planner/task_rules.hpp"
#include "../set_up_rules.hpp"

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

// The task planner reads what a type's rules declare (the count's number, the reason code of an
// interruption is the interrupting type's name); it names no type.
TEST(TaskRules, ThePlannersSharedFilesNameNoTaskType) {
  expect_no_task_type_named({{"src/planner/plan_builder.cpp", {}},
                             {"src/planner/describe.cpp", {}},
                             {"src/planner/interleave.cpp", {}},
                             {"src/planner/task_planner.cpp", {}}});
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

// A task type with meaning for the planner, in one place (issue 13's proof): open_door's skill,
// planning rules and referee set-up are all in src/task_types/open_door/, which the simulated
// robot, the planner and the referee compile and register by themselves. Outside that folder
// no code of errand names the type: only comments may, and its words and timeout in data/.
TEST(TaskTypes, NoCodeOutsideItsFolderNamesOpenDoor) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(ERRAND_SOURCE_DIR) / "src";
  const std::regex name(R"(\bopen_door\b)");
  std::size_t files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    const auto& path = entry.path();
    const auto relative = fs::relative(path, src).generic_string();
    if (!entry.is_regular_file() || relative.starts_with("task_types/") || relative.find("/tests/") != std::string::npos)
      continue;
    const auto ext = path.extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".in" && path.filename() != "CMakeLists.txt") continue;
    ++files;
    const bool cmake = path.filename() == "CMakeLists.txt";
    std::ifstream in(path);
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
      const auto code = line.substr(0, line.find(cmake ? "#" : "//"));
      EXPECT_FALSE(std::regex_search(code, name)) << relative << ":" << number << ": " << line;
    }
  }
  EXPECT_GT(files, 100U);
  EXPECT_TRUE(fs::exists(src / "task_types" / "open_door" / "planning.cpp"));
  EXPECT_TRUE(fs::exists(src / "task_types" / "open_door" / "set_up.cpp"));
  EXPECT_TRUE(fs::exists(src / "task_types" / "open_door" / "skill.cpp"));
}

// What the folder declares is registered: the planner plans it, the referee sets it up.
TEST(TaskTypes, ATypeInItsOwnFolderIsRegisteredWithEveryModule) {
  const auto* planning = planner::rules_for("open_door");
  ASSERT_NE(planning, nullptr);
  EXPECT_NE(planning->plan, nullptr);
  EXPECT_NE(planning->opens_door, nullptr);
  EXPECT_EQ(planning->opens_door("kitchen door").location, "kitchen door");
  EXPECT_NE(setup::set_up_rules_of("open_door").set_up_by, nullptr);
  EXPECT_EQ(setup::set_up_rules_of("close_door").set_up_by, nullptr);
}

}  // namespace
}  // namespace errand::referee
