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
// planning rules and referee set-up, and their tests, are all in src/task_types/open_door/,
// which the simulated robot, the planner and the referee (and their test programs) compile and
// register by themselves. Outside that folder no code and no test of errand names the type:
// only comments may, its words and timeout in data/, and this file, which checks the claim.
TEST(TaskTypes, NoCodeOrTestOutsideItsFolderNamesOpenDoor) {
  namespace fs = std::filesystem;
  const fs::path root(ERRAND_SOURCE_DIR);
  const std::regex name(R"(\bopen_door\b)");
  std::size_t files = 0, test_files = 0;
  for (const auto* top : {"src", "tests", "bench", "fuzz"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const auto& path = entry.path();
      const auto relative = fs::relative(path, root).generic_string();
      if (!entry.is_regular_file() || relative.starts_with("src/task_types/") ||
          relative == "src/referee/tests/set_up_rules_test.cpp")
        continue;
      const auto ext = path.extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".in" && path.filename() != "CMakeLists.txt") continue;
      ++files;
      if (relative.find("tests/") != std::string::npos) ++test_files;
      const bool cmake = path.filename() == "CMakeLists.txt";
      std::ifstream in(path);
      std::string line;
      for (std::size_t number = 1; std::getline(in, line); ++number) {
        const auto code = line.substr(0, line.find(cmake ? "#" : "//"));
        EXPECT_FALSE(std::regex_search(code, name)) << relative << ":" << number << ": " << line;
      }
    }
  }
  EXPECT_GT(files, 200U);
  EXPECT_GT(test_files, 80U);
  for (const auto* part : {"planning.cpp", "set_up.cpp", "skill.cpp", "tests/planner_test.cpp", "tests/referee_test.cpp",
                           "tests/sim_test.cpp", "tests/language_test.cpp"})
    EXPECT_TRUE(fs::exists(root / "src" / "task_types" / "open_door" / part)) << part;
}

// Every folder's referee tests are compiled into this program and run with the referee's own.
TEST(TaskTypes, AFoldersRefereeTestsRunWithTheReferees) {
  namespace fs = std::filesystem;
  std::set<std::string> compiled;
  const auto* unit = ::testing::UnitTest::GetInstance();
  for (int i = 0; i < unit->total_test_suite_count(); ++i) {
    const auto* suite = unit->GetTestSuite(i);
    for (int j = 0; j < suite->total_test_count(); ++j) {
      // The path the build gave the compiler: absolute, or relative to the build folder.
      fs::path file(suite->GetTestInfo(j)->file());
      if (file.is_relative()) file = fs::path(ERRAND_BINARY_DIR) / file;
      compiled.insert(fs::weakly_canonical(file).generic_string());
    }
  }
  std::size_t folders = 0;
  for (const auto& folder : fs::directory_iterator(fs::path(ERRAND_SOURCE_DIR) / "src" / "task_types")) {
    const auto tests = fs::weakly_canonical(folder.path() / "tests" / "referee_test.cpp");
    if (!fs::exists(tests)) continue;
    ++folders;
    EXPECT_TRUE(compiled.count(tests.generic_string())) << tests << " is not compiled into the referee's tests";
  }
  EXPECT_GE(folders, 1U);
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
