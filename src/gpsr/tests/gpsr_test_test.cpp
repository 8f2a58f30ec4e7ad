// One GPSR test end to end on the simulated robot, with a referee that records what it was
// asked and judges from the robot's own report (the real referee is tested with eval run).
#include "errand/gpsr/gpsr_test.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "errand/common/error.hpp"
#include "errand/frames/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/report.hpp"
#include "errand/world/world_folder.hpp"
#include "temp_folders.hpp"

namespace errand::gpsr {
namespace {

const std::filesystem::path source = ERRAND_SOURCE_DIR;

struct Incheon {
  world::LoadedWorld loaded = world::load_world(source / "data" / "worlds" / "incheon2026");
  language::Parser parser{language::vocabulary_for_world(source / "data" / "worlds" / "incheon2026"),
                          language::load_language_file(source / "data" / "language" / "en.yaml")};
};
Incheon& incheon() {
  static Incheon instance;
  return instance;
}

// Sets nothing up; a frame counts as done when the planner reported the frame it ran for it done
// (acted-on frames are matched to expected frames by position).
class ReportJudge final : public Judge {
 public:
  std::unique_ptr<Scenario> set_up(const std::vector<language::Frame>& expected, std::uint64_t) override {
    set_up_with = expected.size();
    auto scenario = std::make_unique<Scenario>();
    scenario->truth = incheon().loaded.world;
    return scenario;
  }
  std::vector<FrameCheck> judge(const Scenario&, const std::vector<language::Frame>& expected,
                                const std::vector<language::Frame>&,
                                const simulation::SimulationResult& result) override {
    std::vector<FrameCheck> checks(expected.size(), FrameCheck{false, true, "not reported done"});
    judged_with = expected.size();
    if (everything_done)
      for (auto& check : checks) check.done = true;
    last_report = result.report.to_text();
    return checks;
  }
  std::size_t set_up_with = 0, judged_with = 0;
  std::string last_report;
  bool everything_done = true;
};

GpsrCommand command(const std::string& text, const std::string& expected,
                    std::vector<std::string> rephrasings = {}) {
  GpsrCommand c;
  c.id = "t";
  c.type = "test";
  c.text = text;
  c.rephrasings = std::move(rephrasings);
  c.expected = frames::frames_from_json(nlohmann::json::parse(expected));
  return c;
}

const char* bring_coke =
    R"([{"task": "grab", "object": "coke", "from": "sofa"}, {"task": "deliver", "to": "me", "object": "coke"}])";
const char* tell_time =
    R"([{"task": "talk", "topic": "time", "to": {"gesture": "waving", "at": "kitchen"}}])";
const char* guide_jules =
    R"([{"task": "guide", "person": {"name": "jules"}, "from": "coffee table", "to": "tv stand"}])";

GpsrOptions fast_options() {
  GpsrOptions options;
  options.sim = sim::default_sim_options("none");
  options.instruction_point = "living room";
  return options;
}

TEST(GpsrTest, ThreeUnderstoodCommandsScoreWhatTheRefereeFoundDone) {
  auto& world = incheon();
  std::vector<GpsrCommand> commands{command("Bring me a coke from the sofa", bring_coke),
                                    command("Say the time to the waving person in the kitchen", tell_time),
                                    command("Lead Jules from the coffee table to the tv stand", guide_jules)};
  std::vector<const GpsrCommand*> pointers{&commands[0], &commands[1], &commands[2]};
  TextFrontEnd text(world.parser);
  ReportJudge judge;
  auto result =
      run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, text, judge, fast_options(), 1);
  EXPECT_EQ(judge.set_up_with, 4u) << "the referee sets up every expected frame of the three commands";
  EXPECT_EQ(judge.judged_with, 4u);
  EXPECT_EQ(result.instruction_point, "living room");
  EXPECT_GT(result.entry_time, 0.0);
  EXPECT_GT(result.listening_time, 0.0);
  EXPECT_GT(result.run_time, 0.0);
  EXPECT_NEAR(result.sim_time, result.entry_time + result.listening_time + result.run_time, 1e-9);
  for (const auto& c : result.commands) {
    EXPECT_TRUE(c.outcome.understood) << c.command->text << ": " << c.outcome.why_not_understood;
    EXPECT_TRUE(c.outcome.bypassed_speech);
  }
  // Text in, so the bypass penalty; the bonus only if the interleaved order was measured faster.
  int expected = 3 * (80 + 100 + 250 - 50);
  if (result.interleaved && result.run_time < result.one_by_one_time) expected += 200;
  EXPECT_EQ(result.sheet.total, expected) << to_table(result, 1);
  if (std::getenv("ERRAND_GPSR_DEBUG"))
    std::printf("%s\n%s\n", to_table(result, 1).c_str(), judge.last_report.c_str());
}

TEST(GpsrTest, NotUnderstoodScoresZeroForThatCommandAndTheTestGoesOn) {
  auto& world = incheon();
  std::vector<GpsrCommand> commands{command("Flibber the wobbly zork", bring_coke),
                                    command("Say the time to the waving person in the kitchen", tell_time),
                                    command("Lead Jules from the coffee table to the tv stand", guide_jules)};
  std::vector<const GpsrCommand*> pointers{&commands[0], &commands[1], &commands[2]};
  TextFrontEnd text(world.parser);
  ReportJudge judge;
  auto result =
      run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, text, judge, fast_options(), 2);
  ASSERT_EQ(result.commands.size(), 3u);
  EXPECT_FALSE(result.commands[0].outcome.understood);
  EXPECT_EQ(result.commands[0].outcome.share_solved, 0.0);
  EXPECT_FALSE(result.commands[0].outcome.why_not_understood.empty());
  EXPECT_EQ(judge.set_up_with, 4u) << "the arena is set up for every command, understood or not";
  EXPECT_TRUE(result.commands[1].outcome.understood);
  EXPECT_EQ(result.sheet.items.back().points, 0) << "no bonus with a command not done";
}

TEST(GpsrTest, ARephrasingIsAskedForAndCosts30) {
  auto& world = incheon();
  std::vector<GpsrCommand> commands{
      command("Flibber the wobbly zork", bring_coke, {"Bring me a coke from the sofa"}),
      command("Say the time to the waving person in the kitchen", tell_time),
      command("Lead Jules from the coffee table to the tv stand", guide_jules)};
  std::vector<const GpsrCommand*> pointers{&commands[0], &commands[1], &commands[2]};
  TextFrontEnd text(world.parser);
  ReportJudge judge;
  auto result =
      run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, text, judge, fast_options(), 3);
  EXPECT_TRUE(result.commands[0].outcome.understood);
  EXPECT_EQ(result.commands[0].outcome.rephrasings, 1);
  EXPECT_EQ(result.commands[0].text_acted_on, "Bring me a coke from the sofa");
  EXPECT_EQ(result.sheet.items[0].points, 50);
}

// Hears every text right, but is unsure of the names and asks "Did you say ...?" first.
class UnsureFrontEnd final : public FrontEnd {
 public:
  explicit UnsureFrontEnd(const language::Parser& parser) : parser_(parser) {}
  Attempt hear(const std::string& text, std::uint64_t) override {
    Attempt attempt;
    attempt.parse = parser_.parse(text);
    attempt.confirm = true;
    return attempt;
  }
  [[nodiscard]] bool bypasses_speech() const override { return false; }

 private:
  const language::Parser& parser_;
};

TEST(GpsrTest, AConfirmationIsNoRephrasingButANoIsOne) {
  auto& world = incheon();
  // The first wording means another object: the operator says no, and rephrases.
  std::vector<GpsrCommand> commands{
      command("Bring me a pringles from the sofa", bring_coke, {"Bring me a coke from the sofa"}),
      command("Say the time to the waving person in the kitchen", tell_time),
      command("Lead Jules from the coffee table to the tv stand", guide_jules)};
  std::vector<const GpsrCommand*> pointers{&commands[0], &commands[1], &commands[2]};
  UnsureFrontEnd unsure(world.parser);
  ReportJudge judge;
  auto result =
      run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, unsure, judge, fast_options(), 4);
  EXPECT_EQ(result.commands[0].outcome.rephrasings, 1);
  EXPECT_TRUE(result.commands[0].outcome.understood);
  EXPECT_EQ(result.commands[1].outcome.rephrasings, 0) << "a yes costs nothing";
  EXPECT_FALSE(result.commands[1].outcome.bypassed_speech);
}

TEST(GpsrTest, UnknownInstructionPointIsRefused) {
  auto& world = incheon();
  std::vector<GpsrCommand> commands{command("Bring me a coke from the sofa", bring_coke)};
  std::vector<const GpsrCommand*> pointers{&commands[0]};
  TextFrontEnd text(world.parser);
  ReportJudge judge;
  auto options = fast_options();
  options.instruction_point = "moon base";
  try {
    (void)run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, text, judge, options, 1);
    FAIL() << "an unknown instruction point must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("moon base"), std::string::npos);
  }
}

TEST(GpsrTest, OneByOneNeverClaimsTheBonus) {
  auto& world = incheon();
  std::vector<GpsrCommand> commands{command("Bring me a coke from the sofa", bring_coke),
                                    command("Say the time to the waving person in the kitchen", tell_time),
                                    command("Lead Jules from the coffee table to the tv stand", guide_jules)};
  std::vector<const GpsrCommand*> pointers{&commands[0], &commands[1], &commands[2]};
  TextFrontEnd text(world.parser);
  ReportJudge judge;
  auto options = fast_options();
  options.delivery = Delivery::one_by_one;
  auto result = run_gpsr_test(world.loaded.world, world.loaded.knowledge, pointers, text, judge, options, 1);
  EXPECT_FALSE(result.interleaved);
  EXPECT_EQ(result.sheet.items.back().item, "interleave");
  EXPECT_EQ(result.sheet.items.back().points, 0);
  EXPECT_EQ(result.sheet.total, 3 * (80 + 100 + 250 - 50));
}

std::filesystem::path write(const std::string& text) {
  auto file = std::filesystem::temp_directory_path() /
              ("errand-gpsr-corpus-" + std::to_string(::getpid()) + ".jsonl");
  errand::testing::remove_at_exit(file);
  std::ofstream(file) << text;
  return file;
}

TEST(GpsrCorpus, RefusesBadCorpora) {
  std::string line = R"({"id": "a", "text": "Bring me a coke from the sofa", "expected": )" +
                     std::string(bring_coke) + "}\n";
  EXPECT_EQ(load_gpsr_corpus(write(line + line + line)).size(), 3u);
  auto refuses = [](const std::string& text, const std::string& why) {
    try {
      (void)load_gpsr_corpus(write(text));
      ADD_FAILURE() << "accepted: " << text;
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refuses(line + line, "needs three commands");
  refuses(line + R"({"id": "b", "text": "Bring me a coke"})" + "\n" + line, ":2");
  refuses(line + R"({"id": "b", "text": "Bring me a coke"})" + "\n" + line, "no \"expected\"");
  refuses(line + "not json\n" + line, "not valid JSON");
  refuses(line + "[1]\n" + line, "not an object");
  refuses(line + R"({"text": "x", "expected": [], "rephrasings": "one"})" + "\n" + line, ":2");
}

}  // namespace
}  // namespace errand::gpsr
