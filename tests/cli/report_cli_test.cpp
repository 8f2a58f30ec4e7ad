// Progress on standard error and the HTML reports, through the real executable: `eval run
// --report`, `eval parse --report`, `eval compare` and `eval report`.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;
namespace fs = std::filesystem;

fs::path corpus() { return fs::path(ERRAND_SOURCE_DIR) / "data/corpora/gpsr-incheon2026-dev.jsonl"; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("errand_report_cli_" + std::to_string(::getpid()) + "_" + name);
}

TEST(ReportCli, EvalRunWritesAReportAndKeepsProgressOutOfRedirectedOutput) {
  auto report = temp("run.html");
  auto result = run_errand(
      {"eval", "run", "--corpus", corpus().string(), "--limit", "12", "--json", "--report", report.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // Standard error is a file here: no progress line, and standard output is pure JSON lines.
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << result.err;
  auto records = errand::testing::json_lines_of(result.out);
  for (const auto& record : records) {
    if (!record.contains("summary")) {
      EXPECT_TRUE(record.contains("type"));
      if (record["ok"].get<bool>()) {
        EXPECT_TRUE(record.contains("sim_time"));  // it ran
      }
    }
  }
  EXPECT_EQ(records.size(), 13U);
  auto html = read_text(report);
  EXPECT_NE(html.find("errand-report-data"), std::string::npos);
  EXPECT_NE(html.find("\"kind\":\"eval run\""), std::string::npos);
  EXPECT_NE(html.find("\"total\":12"), std::string::npos);
  fs::remove(report);
}

TEST(ReportCli, EvalGpsrWritesAReportOfItsTests) {
  auto report = temp("gpsr.html");
  auto rephrased = fs::path(ERRAND_SOURCE_DIR) / "data/corpora/gpsr-incheon2026-dev-rephrased.jsonl";
  auto result = run_errand({"eval", "gpsr", "--corpus", rephrased.string(), "--tests", "3", "--json", "--report",
                            report.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.err.find('\r'), std::string::npos) << result.err;
  EXPECT_EQ(errand::testing::json_lines_of(result.out).size(), 4U);  // pure JSON lines: no progress mixed in
  auto html = read_text(report);
  EXPECT_NE(html.find("\"kind\":\"eval gpsr\""), std::string::npos);
  EXPECT_NE(html.find("\"points_lost\""), std::string::npos);
  EXPECT_NE(html.find("\"item_names\":[\"understand\""), std::string::npos);
  fs::remove(report);
}

TEST(ReportCli, ProgressShowsOnATerminal) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  using errand::testing::errand_on_a_terminal;
  auto text = errand_on_a_terminal({"eval", "parse", "--corpus", corpus().string()});
  EXPECT_NE(text.find("\reval parse  "), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("1964/1964  100.0%"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find(" ok "), std::string::npos);
  // --quiet: nothing.
  EXPECT_EQ(errand_on_a_terminal({"eval", "parse", "--quiet", "--corpus", corpus().string()}).find("eval parse  "),
            std::string::npos);
  // eval gpsr shows its running mean score.
  auto rephrased = fs::path(ERRAND_SOURCE_DIR) / "data/corpora/gpsr-incheon2026-dev-rephrased.jsonl";
  text = errand_on_a_terminal({"eval", "gpsr", "--tests", "2", "--corpus", rephrased.string()});
  EXPECT_NE(text.find("\reval gpsr  2/2  100.0%"), std::string::npos) << text.substr(0, 400);
  EXPECT_NE(text.find("  mean "), std::string::npos) << text.substr(0, 400);
}

TEST(ReportCli, EvalParseReport) {
  auto report = temp("parse.html");
  auto result =
      run_errand({"eval", "parse", "--corpus", corpus().string(), "--report", report.string(), "--quiet"});
  EXPECT_NE(result.exit_code, 2) << result.err;
  EXPECT_NE(read_text(report).find("\"kind\":\"eval parse\""), std::string::npos);
  fs::remove(report);
}

TEST(ReportCli, CompareListsWhatGotBetterAndWorseAndTheUnsharedCommands) {
  auto a = temp("a.jsonl"), b = temp("b.jsonl"), html = temp("compare.html");
  std::ofstream(a) << R"({"id":"1","type":"t","text":"go","ok":true,"reason":""}
{"id":"2","type":"t","text":"take","ok":false,"reason":"not understood: take"}
{"id":"3","type":"t","text":"only a","ok":true,"reason":""}
)";
  std::ofstream(b) << R"({"id":"1","type":"t","text":"go","ok":false,"reason":"stopped"}
{"id":"2","type":"t","text":"take","ok":true,"reason":""}
{"id":"4","type":"t","text":"only b","ok":true,"reason":""}
)";
  auto result = run_errand({"eval", "compare", a.string(), b.string(), "--report", html.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("got worse (1)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("got better (1)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("only in A (1)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("only in B (1)"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("do not share"), std::string::npos) << result.out;
  EXPECT_NE(read_text(html).find("\"kind\":\"compare\""), std::string::npos);
  auto json = run_errand({"eval", "compare", a.string(), b.string(), "--json"});
  auto model = nlohmann::json::parse(json.out);
  EXPECT_EQ(model["worse"][0]["id"], "1");
  EXPECT_EQ(model["better"][0]["id"], "2");
  for (const auto& path : {a, b, html}) fs::remove(path);
}

TEST(ReportCli, CompareRefusesRunsOfDifferentKindsAndMissingFiles) {
  auto a = temp("k.jsonl"), g = temp("g.jsonl");
  std::ofstream(a) << "{\"id\":\"1\",\"ok\":true}\n";
  std::ofstream(g) << "{\"test\":1,\"score\":10,\"items\":{}}\n";
  auto result = run_errand({"eval", "compare", a.string(), g.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("only runs of one kind"), std::string::npos) << result.err;
  result = run_errand({"eval", "compare", a.string(), "/nonexistent.jsonl"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/nonexistent.jsonl"), std::string::npos) << result.err;
  fs::remove(a);
  fs::remove(g);
}

TEST(ReportCli, ReportOfATruncatedRunSaysSo) {
  auto run = temp("cut.jsonl"), html = temp("cut.html");
  std::ofstream(run) << "{\"id\":\"1\",\"ok\":true}\n{\"id\":\"2\",\"ok\":fal";
  auto result = run_errand({"eval", "report", run.string(), "-o", html.string()});
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("cut short"), std::string::npos) << result.err;
  EXPECT_NE(read_text(html).find("cut short"), std::string::npos);
  std::ofstream(run) << "{\"name\":\"not a run\"}\n";
  result = run_errand({"eval", "report", run.string(), "-o", html.string()});
  EXPECT_EQ(result.exit_code, 2);
  fs::remove(run);
  fs::remove(html);
}

}  // namespace
