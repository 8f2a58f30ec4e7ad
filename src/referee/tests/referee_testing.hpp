#pragma once
// What the referee's tests share: frames as the spec writes them, quiet referee options, records
// made by hand on the simulator's test home (the checks' tests), and the Incheon world with
// errand's parser (the tests that referee whole commands). Used by the module's tests and by the
// referee tests in the task types' own folders (src/task_types/<type>/tests/referee_test.cpp).

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../../sim/tests/test_home.hpp"
#include "errand/frames/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/config.hpp"
#include "errand/referee/checks.hpp"
#include "errand/referee/evaluation.hpp"
#include "errand/referee/referee.hpp"
#include "errand/referee/scenario.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::referee::testing {

// Frames as the spec writes them.
inline std::vector<language::Frame> frames_of(const char* json) {
  return frames::frames_from_json(nlohmann::json::parse(json));
}

inline RefereeOptions quiet(bool scramble = false, std::uint64_t seed = 3) {
  RefereeOptions options;
  options.seed = seed;
  options.scramble = scramble;
  options.sim.answers["what is the capital of korea"] = "Seoul";
  return options;
}

// A run record of the test home made by hand: the world before and after, the skills run, what
// was said, who holds what.
struct Fixture : ::testing::Test {
  world::World before = sim::testing::home_world();
  world::World after = sim::testing::home_world();
  RunRecord record;
  std::map<std::string, std::string> holders;

  void SetUp() override {
    record.before = &before;
    record.after = &after;
    record.reach = 1.2;
    record.final_pose = {3.5, 2.5, 0.0};
    record.holder = [this](const std::string& id) {
      auto found = holders.find(id);
      return found == holders.end() ? std::string() : found->second;
    };
  }

  sim::SkillRecord& run(const std::string& type, world::Pose2D end, bool succeeded = true) {
    sim::SkillRecord skill;
    skill.info.type = type;
    skill.started = static_cast<double>(record.skills.size()) * 10.0;
    skill.ended = skill.started + 5.0;
    skill.start_pose = record.final_pose;
    skill.end_pose = end;
    skill.succeeded = succeeded;
    for (const auto& person : after.semantic().people) skill.people.emplace_back(person.id, person.position);
    record.skills.push_back(skill);
    record.final_pose = end;
    return record.skills.back();
  }

  void say(const std::string& text, const std::string& to, double time = 50.0) {
    record.speech.push_back({time, text, to, to.empty() ? 0.0 : 1.0});
  }

  static Check check(CheckKind kind) {
    Check made;
    made.kind = kind;
    made.what = "it";
    return made;
  }
};

// The Incheon 2026 world and errand's parser, loaded once for a suite, and the bench whole
// commands are refereed on.
struct IncheonBench : ::testing::Test {
  static void SetUpTestSuite() {
    folder_ = std::string(ERRAND_SOURCE_DIR) + "/data/worlds/incheon2026";
    loaded_ = new world::LoadedWorld(world::load_world(folder_));
    parser_ = new language::Parser(language::vocabulary_for_world(folder_),
                                   language::load_language_file(language::default_language_file()));
  }
  static void TearDownTestSuite() {
    delete parser_;
    delete loaded_;
    parser_ = nullptr;
    loaded_ = nullptr;
  }

  static Bench bench(bool scramble) {
    Bench made;
    made.map = &loaded_->world;
    made.knowledge = loaded_->knowledge;
    made.sim = sim::default_sim_options("none");
    made.planner = planner::default_planner_config();
    made.scramble = scramble;
    return made;
  }

  static inline std::filesystem::path folder_;
  static inline world::LoadedWorld* loaded_ = nullptr;
  static inline language::Parser* parser_ = nullptr;
};

}  // namespace errand::referee::testing
