// `errand run` and `errand eval run` through the real executable, on the shipped world and the
// simulated robot.

#include <gtest/gtest.h>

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

TEST(ErrandRun, BadInterruptIsAUsageError) {
  auto result = run_errand({"run", "--interrupt", "later", "go to the kitchen"});
  EXPECT_EQ(result.exit_code, 2);
}

// A slice of the GPSR corpus, every command carried out with faults off.
TEST(ErrandEvalRun, CarriesOutASliceOfTheGpsrCorpus) {
  auto corpus = std::string(ERRAND_SOURCE_DIR) + "/../shared/gpsr/dev.jsonl";
  if (!std::ifstream(corpus)) corpus = "/work/shared/gpsr/dev.jsonl";
  auto result = run_errand({"eval", "run", "--corpus", corpus, "--from-expected", "--json", "--limit", "60"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto lines = json_lines(result.out);
  ASSERT_FALSE(lines.empty());
  const auto& summary = lines.back();
  ASSERT_TRUE(summary.value("summary", false));
  EXPECT_EQ(summary["total"], 60);
  EXPECT_GE(summary["rate"].get<double>(), 0.95) << result.out;
}

}  // namespace
