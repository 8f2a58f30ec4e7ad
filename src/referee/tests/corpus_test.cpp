// The referee on real commands: lines of the GPSR dev corpus (Incheon 2026) carried out by the
// simulated robot on its own parse. Unchanged, they are solved; with their expected frames
// changed in one slot (the text still says the original), they must be judged failed, and the
// outcome checks alone must catch nearly all of them, not only the comparison of the parse.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/config.hpp"
#include "errand/frames/json.hpp"
#include "errand/referee/corpus.hpp"
#include "errand/referee/evaluation.hpp"
#include "errand/referee/mutate.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::referee {
namespace {

struct Line {
  std::string text;
  std::vector<language::Frame> expected;
};

// Every `step`-th line of the dev corpus, so every command kind is among them.
std::vector<Line> sample_of_dev_corpus(std::size_t step) {
  std::ifstream in(std::string(ERRAND_SOURCE_DIR) + "/data/corpora/gpsr-incheon2026-dev.jsonl");
  std::vector<Line> lines;
  std::string text;
  for (std::size_t number = 0; std::getline(in, text); ++number) {
    if (number % step != 0) continue;
    auto entry = nlohmann::json::parse(text);
    lines.push_back({entry["text"], frames::frames_from_json(entry["expected"])});
  }
  return lines;
}

struct Corpus : ::testing::Test {
  static void SetUpTestSuite() {
    folder_ = std::string(ERRAND_SOURCE_DIR) + "/data/worlds/incheon2026";
    loaded_ = new world::LoadedWorld(world::load_world(folder_));
    parser_ = new language::Parser(language::vocabulary_for_world(folder_),
                                   language::load_language_file(language::default_language_file()));
  }
  static void TearDownTestSuite() {
    delete parser_;
    delete loaded_;
  }

  Bench bench(bool scramble) const {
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

TEST_F(Corpus, UnchangedCommandsAreSolved) {
  auto lines = sample_of_dev_corpus(25);
  std::size_t solved = 0, judged = 0;
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto parsed = parser_->parse(lines[i].text);
    ASSERT_TRUE(parsed.ok) << lines[i].text;
    auto refereed = referee_command(bench(false), lines[i].expected, parsed.steps, i + 1);
    if (!refereed.verdict) continue;  // trivial
    ++judged;
    if (refereed.verdict->solved)
      ++solved;
    else
      failures.push_back(lines[i].text + ": " + refereed.verdict->reason);
  }
  ASSERT_GT(judged, 70u);
  EXPECT_GE(static_cast<double>(solved), 0.97 * static_cast<double>(judged))
      << ::testing::PrintToString(failures);
}

TEST_F(Corpus, ACommandMeantOtherwiseIsJudgedFailed) {
  auto lines = sample_of_dev_corpus(25);
  std::mt19937_64 random(11);
  std::size_t mutated = 0, failed = 0, outcome_caught = 0;
  std::vector<std::string> passed;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto mutation = mutate_one_slot(lines[i].expected, loaded_->world, random);
    if (!mutation) continue;
    auto parsed = parser_->parse(lines[i].text);
    auto refereed = referee_command(bench(false), mutation->frames, parsed.steps, i + 1);
    if (!refereed.verdict) continue;
    ++mutated;
    failed += refereed.verdict->solved ? 0 : 1;
    EXPECT_EQ(refereed.verdict->cause.rfind("misunderstood: ", 0), 0u) << refereed.verdict->cause;
    if (!refereed.verdict->checks_passed)
      ++outcome_caught;
    else
      passed.push_back(lines[i].text + " [" + mutation->slot + " " + mutation->from + " -> " + mutation->to +
                       "]");
  }
  ASSERT_GT(mutated, 60u);
  EXPECT_EQ(failed, mutated);
  // The checks themselves, without comparing the parse, catch nearly every misunderstanding.
  EXPECT_GE(static_cast<double>(outcome_caught), 0.9 * static_cast<double>(mutated))
      << ::testing::PrintToString(passed);
}

TEST(Misunderstanding, NamesTheSlotThatDiffers) {
  auto meant = frames::frames_from_json(
      nlohmann::json::parse(R"([{"task": "grab", "object": "pepsi", "from": "cabinet"}])"));
  auto understood = frames::frames_from_json(
      nlohmann::json::parse(R"([{"task": "grab", "object": "coke", "from": "cabinet"}])"));
  EXPECT_EQ(misunderstood_slot(meant, understood), "object");
  EXPECT_EQ(misunderstood_slot(meant, meant), std::nullopt);
  EXPECT_EQ(misunderstood_slot(meant, {}), "steps");
}

// open_door end to end: said, planned by its rules, done by the simulated robot at a door the
// referee shut (the robot's map still says open), and judged from the ground truth.
TEST_F(Corpus, TheDoorToARoomIsOpenedWhenAsked) {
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

// CorpusEvaluator, line by line as eval run and the studio's evaluations read a corpus: it says
// "no" to a request that should have been asked back, to a line meant otherwise, and to bad
// lines, each with its cause, and the tally counts them.
TEST_F(Corpus, TheCorpusEvaluatorJudgesEachLineAndTheTallyCountsThem) {
  CorpusSettings settings;
  settings.source = "test.jsonl";
  settings.details = true;
  CorpusEvaluator evaluator(bench(true), parser_, settings);
  const auto kitchen = R"({"task":"navigate","to":"kitchen"})";
  std::vector<LineOutcome> outcomes = {
      evaluator.evaluate(std::string(R"({"id":"a","text":"go to the kitchen","expected":[)") + kitchen + "]}", 1),
      evaluator.evaluate(R"({"id":"b","text":"go to the bedroom","expected":[{"task":"navigate","to":"kitchen"}]})", 2),
      evaluator.evaluate(R"({"id":"c","text":"cook dinner","ok":false})", 3),
      evaluator.evaluate(R"({"id":"d","text":"go to the kitchen","ok":false})", 4),
      evaluator.evaluate(R"({"id":"e","text":"go to the moon"})", 5),
      evaluator.evaluate(R"({"id":"f","text":"go to the kitchen","expected":"the kitchen"})", 6),
      evaluator.evaluate("{\"id\": \"g\", \"te", 7),
  };
  EXPECT_TRUE(outcomes[0].ok) << outcomes[0].reason;
  EXPECT_EQ(outcomes[0].type, "navigate");
  EXPECT_GT(outcomes[0].sim_time, 0.0);
  EXPECT_FALSE(outcomes[0].record()["events"].empty()) << "details: the event log is recorded";
  EXPECT_FALSE(outcomes[1].ok) << "went to the bedroom when the kitchen was meant";
  EXPECT_TRUE(outcomes[2].ok) << outcomes[2].reason;
  EXPECT_EQ(outcomes[2].type, "refusal");
  EXPECT_FALSE(outcomes[3].ok) << "acted on a request it should have asked back about";
  EXPECT_EQ(outcomes[3].cause, "misunderstood: steps");
  EXPECT_EQ(outcomes[4].cause, "not_understood");
  EXPECT_EQ(outcomes[5].cause, "setup");
  EXPECT_EQ(outcomes[6].cause, "malformed");
  EXPECT_NE(outcomes[6].reason.find("test.jsonl:7"), std::string::npos) << outcomes[6].reason;
  EXPECT_EQ(outcomes[6].id, "line-7");
  // A line nested beyond any command is refused before it is copied or dumped (recursion).
  auto deep = evaluator.evaluate(R"({"text":"go to the kitchen","expected":[{"task":"navigate","to":"kitchen","x":)" +
                                     std::string(5000, '[') + std::string(5000, ']') + "}]}",
                                 8);
  EXPECT_EQ(deep.cause, "malformed");
  EXPECT_NE(deep.reason.find("nested deeper than"), std::string::npos) << deep.reason;

  CorpusTally tally;
  for (const auto& outcome : outcomes) tally.add(outcome);
  EXPECT_EQ(tally.all().total, 7U);
  EXPECT_EQ(tally.all().ok, 2U);
  EXPECT_EQ(tally.causes().at("malformed"), 1U);
  auto summary = tally.summary(settings, true, 1.5);
  EXPECT_EQ(summary["total"], 7);
  EXPECT_EQ(summary["ok"], 2);
  EXPECT_EQ(summary["judged_from"], "expected and parse");
  EXPECT_EQ(summary["by_type"]["navigate"]["total"], 2);
}

}  // namespace
}  // namespace errand::referee
