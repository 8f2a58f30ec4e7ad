// `errand parse` and `errand eval parse` end to end.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;

std::string world_arg() {
  // The Incheon world when the world module has built it; else the generated vocabulary.
  auto folder = std::filesystem::path(ERRAND_SOURCE_DIR) / "data" / "worlds" / "incheon2026";
  if (std::filesystem::is_directory(folder)) return folder.string();
  return (std::filesystem::path(ERRAND_SOURCE_DIR) / "data" / "corpora" / "vocabularies" / "incheon2026.yaml").string();
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("errand_parse_cli_" + std::to_string(::getpid()) + "_" + name);
}

TEST(ParseCommand, PrintsFramesReadably) {
  auto result = run_errand({"parse", "--world", world_arg(), "Bring me a coke from the sofa"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("1. grab object=coke from=sofa"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("2. deliver object=coke to=\"me\""), std::string::npos) << result.out;
}

TEST(ParseCommand, JsonIsTheSpecShape) {
  auto result = run_errand({"parse", "--world", world_arg(), "--json", "Go to the kitchen"});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["text"], "Go to the kitchen");
  EXPECT_EQ(json["ok"], true);
  EXPECT_EQ(json["steps"], nlohmann::json::parse(R"([{"task":"navigate","to":"kitchen"}])"));
}

TEST(ParseCommand, NotUnderstoodExitsOne) {
  auto result = run_errand({"parse", "--world", world_arg(), "--json", "bring me something"});
  EXPECT_EQ(result.exit_code, 1);
  auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["ok"], false);
  EXPECT_EQ(json["question"], "What should I bring?");
}

TEST(ParseCommand, MissingWorldIsBadInput) {
  auto result = run_errand({"parse", "--world", "/no/such/world", "go to the kitchen"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/no/such/world"), std::string::npos) << result.err;
}

// A bad line is refused with its place before any line is parsed: no output is written, so no
// result file ever stands for part of its input.
TEST(ParseCommand, JsonlKeepsOrderCopiesFieldsAndRefusesABadLineWhole) {
  auto in = temp_file("in.jsonl");
  auto out = temp_file("out.jsonl");
  std::filesystem::remove(out);
  std::ofstream(in) << R"({"id": "a", "text": "Go to the kitchen"})" "\n"
                    << "this is not json\n"
                    << R"({"id": "c", "text": "Follow Jane"})" "\n";
  auto refused = run_errand({"parse", "--world", world_arg(), "--jsonl", in.string(), out.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find(in.string() + ":2:2: not valid JSON"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ofstream(in) << R"({"id": "a", "text": "Go to the kitchen"})" "\n"
                    << "\n"
                    << R"({"id": "c", "text": "Follow Jane", "note": 3})" "\n";
  auto result = run_errand({"parse", "--world", world_arg(), "--jsonl", in.string(), out.string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  std::ifstream lines(out);
  std::vector<nlohmann::json> records;
  std::string line;
  while (std::getline(lines, line)) records.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["id"], "a");
  EXPECT_EQ(records[0]["ok"], true);
  EXPECT_EQ(records[1]["id"], "c");
  EXPECT_EQ(records[1]["note"], 3);
  EXPECT_EQ(records[1]["steps"][0]["task"], "follow");
  std::filesystem::remove(in);
  std::filesystem::remove(out);
}

TEST(EvalParse, ReportsAccuracyPerTypeAndFailures) {
  auto corpus = temp_file("corpus.jsonl");
  std::ofstream(corpus) << R"({"id":"1","type":"goToLoc","text":"Go to the kitchen","expected":[{"task":"navigate","to":"kitchen"}]})" "\n"
                        << R"({"id":"2","type":"goToLoc","text":"Go to the bedroom","expected":[{"task":"navigate","to":"kitchen"}]})" "\n";
  auto result = run_errand({"eval", "parse", "--world", world_arg(), "--corpus", corpus.string()});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.out.find("goToLoc"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("50.0%"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("Go to the bedroom"), std::string::npos) << result.out;
  auto json = run_errand({"eval", "parse", "--world", world_arg(), "--corpus", corpus.string(), "--json"});
  auto report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["passed"], 1);
  EXPECT_EQ(report["failures"].size(), 1u);
  std::filesystem::remove(corpus);
}

// Acting on a wrong understanding (ok but wrong steps, or ok where the robot should have asked)
// is counted apart from refusing: a refusal asks back, a wrong action does not.
TEST(EvalParse, CountsActingOnAWrongUnderstandingApartFromRefusals) {
  auto corpus = temp_file("acted.jsonl");
  std::ofstream(corpus)
      << R"({"id":"right","phenomenon":"plain","text":"Go to the kitchen","ok":true,"expected":[{"task":"navigate","to":"kitchen"}]})" "\n"
      << R"({"id":"wrong","phenomenon":"plain","text":"Go to the bedroom","ok":true,"expected":[{"task":"navigate","to":"kitchen"}]})" "\n"
      << R"({"id":"refused","phenomenon":"refuse","text":"Bring me the unicorn","ok":false,"expected":[]})" "\n"
      << R"({"id":"not-refused","phenomenon":"refuse","text":"Go to the kitchen","ok":false,"expected":[]})" "\n"
      << R"({"id":"asked","phenomenon":"plain","text":"Bring me the unicorn","ok":true,"expected":[{"task":"grab"}]})" "\n";
  auto json = run_errand({"eval", "parse", "--world", world_arg(), "--corpus", corpus.string(), "--json"});
  EXPECT_EQ(json.exit_code, 1);
  auto report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["total"], 5);
  EXPECT_EQ(report["passed"], 2);  // right, refused
  EXPECT_EQ(report["acted_on_wrong"], 2);  // wrong, not-refused; "asked" is a miss, not a wrong act
  EXPECT_EQ(report["types"]["refuse"]["acted_on_wrong"], 1);
  EXPECT_EQ(report["types"]["plain"]["total"], 3);
  auto text = run_errand({"eval", "parse", "--world", world_arg(), "--corpus", corpus.string()});
  EXPECT_NE(text.out.find("acted on a wrong understanding: 2 of 5"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("WRONG not-refused"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("FAIL asked"), std::string::npos) << text.out;
  std::filesystem::remove(corpus);
}

TEST(ParseCommand, VersionTwoFramesInJson) {
  auto result = run_errand({"parse", "--world", world_arg(), "--json", "bring me both cups from the counter, but not the plate"});
  auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["steps"][0]["quantity"], 2) << result.out;
  auto wait = run_errand({"parse", "--world", world_arg(), "--json", "wait here for a minute and a half"});
  EXPECT_EQ(nlohmann::json::parse(wait.out)["steps"], nlohmann::json::parse(R"([{"task":"wait","seconds":90}])")) << wait.out;
  auto refused = run_errand({"parse", "--world", world_arg(), "--json", "bring me the cup from the garden"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(nlohmann::json::parse(refused.out)["ok"], false) << refused.out;
}

}  // namespace
