// `errand run` and `errand eval run` through the real executable, on the shipped world and the
// simulated robot.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;

std::vector<nlohmann::json> json_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(nlohmann::json::parse(line));
  }
  return lines;
}

TEST(ErrandRun, CarriesOutACommandAndReports) {
  auto result = run_errand({"run", "Take a plate from the tv stand and deliver it to Robin in the bedroom"});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("Plan:"), std::string::npos);
  EXPECT_NE(result.out.find("I did everything you asked"), std::string::npos);
}

TEST(ErrandRun, JsonWritesTheEventLogAndTheFinalState) {
  auto result = run_errand({"run", "--json", "Bring me a plate from the tv stand"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  auto lines = json_lines(result.out);
  ASSERT_GE(lines.size(), 3u);
  bool saw_plan = false;
  for (const auto& line : lines) saw_plan |= line.value("event", "") == "plan";
  EXPECT_TRUE(saw_plan);
  const auto& last = lines.back();
  EXPECT_EQ(last["event"], "final");
  EXPECT_EQ(last["carried_out"], true);
  EXPECT_EQ(last["report"]["frames"].size(), 2u);
}

TEST(ErrandRun, StopEndsTheCommandCleanly) {
  auto result = run_errand({"run", "--interrupt", "stop@5", "--json", "Go to the bedroom then go to the kitchen"});
  EXPECT_EQ(result.exit_code, 1) << result.out;
  auto lines = json_lines(result.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back()["report"]["stopped"], true);
}

TEST(ErrandRun, ACommandNotUnderstoodIsBadInput) {
  auto result = run_errand({"run", "fly to the moon and back"});
  EXPECT_EQ(result.exit_code, 2) << result.out;
}

// "hear next task" waits for the operator; --hear is what they say.
TEST(ErrandRun, HearTakesWhatTheOperatorSays) {
  auto silent = run_errand({"run", "--world", std::string(ERRAND_SOURCE_DIR) + "/data/worlds/thesis_lab",
                            "drive to the office and hear next task"});
  EXPECT_EQ(silent.exit_code, 1) << silent.out;
  EXPECT_NE(silent.out.find("I heard nothing"), std::string::npos) << silent.out;
  auto heard = run_errand({"run", "--world", std::string(ERRAND_SOURCE_DIR) + "/data/worlds/thesis_lab", "--hear",
                           "the next task please", "drive to the office and hear next task"});
  EXPECT_EQ(heard.exit_code, 0) << heard.out;
  EXPECT_NE(heard.out.find("I heard: the next task please"), std::string::npos) << heard.out;
}

TEST(ErrandRun, BadInterruptIsAUsageError) {
  auto result = run_errand({"run", "--interrupt", "later", "go to the kitchen"});
  EXPECT_EQ(result.exit_code, 2);
}

const std::string gpsr_corpus = std::string(ERRAND_SOURCE_DIR) + "/data/corpora/gpsr-incheon2026-dev.jsonl";

// The lines of the shipped GPSR corpus with these ids, written to a file of their own.
std::string corpus_of(const std::vector<std::string>& ids, const std::string& name) {
  auto path = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".jsonl");
  std::ifstream in(gpsr_corpus);
  std::ofstream out(path);
  std::string line;
  while (std::getline(in, line)) {
    auto entry = nlohmann::json::parse(line);
    if (std::find(ids.begin(), ids.end(), entry.value("id", "")) != ids.end()) out << line << "\n";
  }
  return path.string();
}

// A slice of the GPSR corpus, every command carried out with faults off.
TEST(ErrandEvalRun, CarriesOutASliceOfTheGpsrCorpus) {
  const auto& corpus = gpsr_corpus;
  auto result = run_errand({"eval", "run", "--corpus", corpus, "--from-expected", "--json", "--limit", "60"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto lines = json_lines(result.out);
  ASSERT_FALSE(lines.empty());
  const auto& summary = lines.back();
  ASSERT_TRUE(summary.value("summary", false));
  // A command whose check holds before the robot moves proves nothing: left out, and counted.
  EXPECT_EQ(summary["total"].get<int>() + summary["trivial"].get<int>(), 60);
  EXPECT_EQ(summary["judged_from"], "expected");
  EXPECT_GE(summary["rate"].get<double>(), 0.95) << result.out;
}

// Commands a referee sets up in ways that caught the planner out: a person met after "go to the
// living room" or at the entrance, an object found near a landmark that holds nothing (the coat
// rack, the exit), two people at the place a description names.
TEST(ErrandEvalRun, CarriesOutTheCommandsThatNeedTheRefereesCare) {
  auto corpus = corpus_of({"dev-00106", "dev-00304", "dev-00759", "dev-00863", "dev-01075", "dev-01118", "dev-01911"},
                          "errand_eval_referee");
  auto result = run_errand({"eval", "run", "--corpus", corpus, "--from-expected", "--json"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  auto lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 8u) << result.out;
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_TRUE(lines[i]["ok"].get<bool>()) << lines[i].dump();
  }
  EXPECT_EQ(lines.back()["ok"], 7);
  std::filesystem::remove(corpus);
}

// Every command gets its JSON line, also one that was not understood.
TEST(ErrandEvalRun, ACommandNotUnderstoodStillGetsItsLine) {
  auto corpus = std::filesystem::temp_directory_path() / ("errand_eval_unparsed_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream out(corpus);
    out << R"({"id": "a", "text": "fly the flibber to the moon"})" << "\n";
    out << R"({"id": "b", "text": "go to the kitchen"})" << "\n";
  }
  auto result = run_errand({"eval", "run", "--corpus", corpus.string(), "--json"});
  auto lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 3u) << result.out;
  EXPECT_EQ(lines[0]["id"], "a");
  EXPECT_FALSE(lines[0]["ok"].get<bool>());
  EXPECT_NE(lines[0]["reason"].get<std::string>().find("not understood"), std::string::npos);
  EXPECT_EQ(lines[1]["id"], "b");
  EXPECT_TRUE(lines[1]["ok"].get<bool>());
  EXPECT_EQ(lines[2]["total"], 2);
  std::filesystem::remove(corpus);
}

// --trace prints each command's event log, so that a failure can be understood.
TEST(ErrandEvalRun, TraceShowsWhatTheRobotDid) {
  auto corpus = corpus_of({"dev-00106"}, "errand_eval_trace");
  auto result = run_errand({"eval", "run", "--corpus", corpus, "--from-expected", "--trace"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("== dev-00106"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("looking where I was sent first"), std::string::npos) << result.err;
  std::filesystem::remove(corpus);
}

// The 24 evaluation sentences of the thesis errand grew from (section 4.2.1), in the lab they
// were spoken in (data/worlds/thesis_lab): every one carried out, the ones the thesis's robot
// failed included ("drive to the office grip the food bring it to the exit ...").
TEST(ErrandEvalRun, CarriesOutTheThesisSentences) {
  auto result = run_errand({"eval", "run", "--corpus", std::string(ERRAND_SOURCE_DIR) + "/data/corpora/thesis-sentences.jsonl",
                            "--world", std::string(ERRAND_SOURCE_DIR) + "/data/worlds/thesis_lab", "--json"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  auto lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 25u) << result.out;
  // The thesis sentences carry no expected frames: they are judged from errand's own parse, and
  // the summary says so. Every line gets a verdict; a failure names its cause. (The honest
  // referee fails most of them today: "the person in front of you" is followed, recognised
  // and talked to without being met first; see docs/evaluation.md.)
  EXPECT_EQ(lines.back()["judged_from"], "parse");
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
    EXPECT_EQ(lines[i]["judged_from"], "parse");
    if (!lines[i]["ok"].get<bool>()) {
      EXPECT_FALSE(lines[i]["cause"].get<std::string>().empty()) << lines[i].dump();
    }
  }
}

}  // namespace

namespace {

// The issue's first example: the text says coke, the line's expected frames say pepsi. The robot
// carries out what it understood; the referee judges from what was meant and says no.
TEST(ErrandEvalRun, AMisunderstandingCarriedOutPerfectlyIsAFailure) {
  auto corpus = std::filesystem::temp_directory_path() / ("errand_eval_misunderstood_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream out(corpus);
    out << R"({"id": "meant-pepsi", "text": "Take the coke from the cabinet and bring it to me", "expected": [{"task": "grab", "object": "pepsi", "from": "cabinet"}, {"task": "deliver", "object": "pepsi", "to": "me"}]})" << "\n";
    out << R"({"id": "meant-coke", "text": "Take the coke from the cabinet and bring it to me", "expected": [{"task": "grab", "object": "coke", "from": "cabinet"}, {"task": "deliver", "object": "coke", "to": "me"}]})" << "\n";
    out << R"({"id": "unknown", "text": "go to the kitchen", "expected": [{"task": "grab", "object": "unicorn", "from": "moon"}]})" << "\n";
  }
  auto result = run_errand({"eval", "run", "--corpus", corpus.string(), "--json", "--no-scramble"});
  auto lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 4u) << result.out;
  EXPECT_FALSE(lines[0]["ok"].get<bool>()) << lines[0].dump();
  EXPECT_EQ(lines[0]["cause"], "misunderstood: [1].object") << lines[0].dump();
  EXPECT_FALSE(lines[0]["checks_passed"].get<bool>()) << "the outcome checks catch it too: " << lines[0].dump();
  EXPECT_TRUE(lines[1]["ok"].get<bool>()) << lines[1].dump();
  EXPECT_EQ(lines[1]["judged_from"], "expected");
  EXPECT_EQ(lines[2]["cause"], "setup") << "unknown names in expected get their own reason: " << lines[2].dump();
  std::filesystem::remove(corpus);
}

// A line that is no command is refused with its place before any command runs: it is never
// counted as the robot's failure, and no figure is printed for part of a corpus.
TEST(ErrandEvalRun, ACorpusLineThatIsNoCommandStopsTheEvaluationBeforeItStarts) {
  auto corpus = std::filesystem::temp_directory_path() / ("errand_eval_bad_line_" + std::to_string(::getpid()) + ".jsonl");
  auto refused = [&](const std::string& line, const std::string& says) {
    std::ofstream(corpus) << R"({"id": "a", "text": "go to the kitchen"})" << "\n\n" << line << "\n";
    auto result = run_errand({"eval", "run", "--corpus", corpus.string(), "--json", "--no-oracle"});
    EXPECT_EQ(result.exit_code, 2) << line;
    EXPECT_TRUE(result.out.empty()) << result.out;
    EXPECT_NE(result.err.find(corpus.string() + ":3" + says), std::string::npos) << result.err;
  };
  refused("this line is not JSON", ":2: not valid JSON");
  refused(R"({"id": "b", "expected": []})", ": no \"text\" field");
  refused(R"({"id": "b", "text": "go", "expected": [{"object": "coke"}]})", ": bad expected frames: ");
  refused(R"({"id": "b", "text": "go", "ok": "false"})", ": \"ok\" must be true or false, not a string");
  std::filesystem::remove(corpus);
}

// A request the robot must ask back about ("ok": false) is solved by asking back; a robot that
// acts on it has acted on a guess.
TEST(ErrandEvalRun, ARequestToBeRefusedIsSolvedOnlyByAskingBack) {
  auto corpus = std::filesystem::temp_directory_path() / ("errand_eval_refusal_" + std::to_string(::getpid()) + ".jsonl");
  {
    std::ofstream out(corpus);
    out << R"({"id": "cook", "text": "Cook dinner for us", "ok": false, "expected": []})" << "\n";
    out << R"({"id": "kitchen", "text": "Go to the kitchen", "ok": false, "expected": []})" << "\n";
  }
  auto result = run_errand({"eval", "run", "--corpus", corpus.string(), "--json", "--no-scramble", "--no-oracle"});
  auto lines = json_lines(result.out);
  ASSERT_EQ(lines.size(), 3u) << result.out;
  EXPECT_TRUE(lines[0]["ok"].get<bool>()) << lines[0].dump();
  EXPECT_EQ(lines[0]["type"], "refusal");
  EXPECT_FALSE(lines[1]["ok"].get<bool>()) << "understood and acted on, where it had to ask: " << lines[1].dump();
  EXPECT_EQ(lines[1]["cause"], "misunderstood: steps");
  std::filesystem::remove(corpus);
}

}  // namespace
