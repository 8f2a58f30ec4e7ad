// The referee on real commands: lines of the GPSR dev corpus (Incheon 2026) carried out by the
// simulated robot on its own parse. Unchanged, they are solved; with their expected frames
// changed in one slot (the text still says the original), they must be judged failed, and the
// outcome checks alone must catch nearly all of them, not only the comparison of the parse.
#include <gtest/gtest.h>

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
#include "referee_testing.hpp"

namespace errand::referee {
namespace {

struct Line {
  std::string text;
  std::vector<language::Frame> expected;
};

// Every `step`-th line of the dev corpus, so every command kind is among them.
std::vector<Line> sample_of_dev_corpus(std::size_t step) {
  const auto corpus = read_corpus(std::string(ERRAND_SOURCE_DIR) + "/data/corpora/gpsr-incheon2026-dev.jsonl",
                                  CorpusEvaluator::line_shape());
  std::vector<Line> lines;
  for (std::size_t i = 0; i < corpus.lines.size(); i += step) {
    const auto& entry = corpus.lines[i].entry;
    lines.push_back({entry["text"], frames::frames_from_json(entry["expected"])});
  }
  return lines;
}

using Corpus = testing::IncheonBench;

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

// CorpusEvaluator, line by line as eval run and the studio's evaluations read a corpus: it says
// "no" to a request that should have been asked back and to a line meant otherwise, each with
// its cause, and the tally counts them.
TEST_F(Corpus, TheCorpusEvaluatorJudgesEachLineAndTheTallyCountsThem) {
  CorpusSettings settings;
  settings.details = true;
  CorpusEvaluator evaluator(bench(true), parser_, settings);
  const auto corpus = read_corpus_text("test.jsonl",
                                       R"({"id":"a","text":"go to the kitchen","expected":[{"task":"navigate","to":"kitchen"}]}
{"id":"b","text":"go to the bedroom","expected":[{"task":"navigate","to":"kitchen"}]}
{"id":"c","text":"cook dinner","ok":false}

{"id":"d","text":"go to the kitchen","ok":false}
{"text":"go to the moon"})",
                                       CorpusEvaluator::line_shape());
  std::vector<LineOutcome> outcomes;
  for (const auto& line : corpus.lines) outcomes.push_back(evaluator.evaluate(line));
  ASSERT_EQ(outcomes.size(), 5U);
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
  EXPECT_EQ(outcomes[4].id, "line-6") << "a line without an id is named by its line in the file";

  CorpusTally tally;
  for (const auto& outcome : outcomes) tally.add(outcome);
  EXPECT_EQ(tally.all().total, 5U);
  EXPECT_EQ(tally.all().ok, 2U);
  EXPECT_EQ(tally.causes().at("not_understood"), 1U);
  auto summary = tally.summary(settings, true, 1.5);
  EXPECT_EQ(summary["total"], 5);
  EXPECT_EQ(summary["ok"], 2);
  EXPECT_EQ(summary["judged_from"], "expected and parse");
  EXPECT_EQ(summary["by_type"]["navigate"]["total"], 2);
}

// A line that is no command is refused with its place before any command runs: never counted
// as the robot's failure.
TEST_F(Corpus, ACorpusLineThatIsNoCommandIsRefusedBeforeAnyRuns) {
  auto refusal = [](const std::string& line) {
    try {
      (void)read_corpus_text("test.jsonl", R"({"text":"go to the kitchen"})" "\n" + line, CorpusEvaluator::line_shape());
    } catch (const LoadError& error) {
      return error.where().to_string() + ": " + error.reason();
    }
    return std::string();
  };
  EXPECT_EQ(refusal(R"({"id":"f","text":"go to the kitchen","expected":"the kitchen"})"),
            "test.jsonl:2: \"expected\" must be a list, not a string");
  EXPECT_EQ(refusal(R"({"id":"f","text":"go to the kitchen","expected":[{"to":"kitchen"}]})").substr(0, 35),
            "test.jsonl:2: bad expected frames: ");
  EXPECT_EQ(refusal(R"({"id":"g","expected":[]})"), "test.jsonl:2: no \"text\" field");
  EXPECT_EQ(refusal(R"({"text":"go","ok":"no"})"), "test.jsonl:2: \"ok\" must be true or false, not a string");
  EXPECT_EQ(refusal("{\"id\": \"g\", \"te").substr(0, 31), "test.jsonl:2:16: not valid JSON");
  EXPECT_EQ(refusal(R"({"text":"go to the kitchen","expected":[{"task":"navigate","to":"kitchen","x":)" +
                    std::string(5000, '[') + std::string(5000, ']') + "}]}"),
            "test.jsonl:2: nested deeper than 64 levels");
  EXPECT_EQ(refusal(R"({"id":"a","text":"go to the kitchen","expected":[{"task":"navigate","to":"kitchen"}]})"), "");
}

}  // namespace
}  // namespace errand::referee
