#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "errand/common/error.hpp"
#include "errand/report/report.hpp"

namespace {

using errand::report::parse_run;
using errand::report::read_run;

TEST(ReadRun, JsonLinesOneRecordEach) {
  auto run = parse_run("{\"id\":\"a\",\"ok\":true}\n\n{\"id\":\"b\",\"ok\":false}\n", "x.jsonl");
  ASSERT_EQ(run.records.size(), 2U);
  EXPECT_EQ(run.records[1]["id"], "b");
  EXPECT_TRUE(run.problems.empty());
  EXPECT_EQ(run.source, "x.jsonl");
}

TEST(ReadRun, OneIndentedDocumentIsOneRecord) {
  auto run = parse_run("{\n  \"corpus\": \"c\",\n  \"accuracy\": 0.5\n}\n", "parse.json");
  ASSERT_EQ(run.records.size(), 1U);
  EXPECT_EQ(run.records[0]["accuracy"], 0.5);
  EXPECT_TRUE(run.problems.empty());
}

TEST(ReadRun, TruncatedLastLineIsSaidAndTheRestKept) {
  auto run = parse_run("{\"id\":\"a\",\"ok\":true}\n{\"id\":\"b\",\"ok\":fa", "cut.jsonl");
  ASSERT_EQ(run.records.size(), 1U);
  ASSERT_EQ(run.problems.size(), 2U);
  EXPECT_NE(run.problems[0].find("line 2"), std::string::npos);
  EXPECT_NE(run.problems[1].find("cut short"), std::string::npos);
}

TEST(ReadRun, BadLinesInTheMiddleAreNamedNotFatal) {
  auto run =
      parse_run("{\"id\":\"a\",\"ok\":true}\nnot json\n[1,2]\n{\"id\":\"c\",\"ok\":true}\n", "bad.jsonl");
  EXPECT_EQ(run.records.size(), 2U);
  ASSERT_EQ(run.problems.size(), 2U);
  EXPECT_NE(run.problems[0].find("line 2: not JSON"), std::string::npos);
  EXPECT_NE(run.problems[1].find("line 3: a JSON array"), std::string::npos);
}

TEST(ReadRun, ManyBadLinesAreCountedNotAllListed) {
  std::string text;
  for (int i = 0; i < 100; ++i) text += "garbage\n";
  auto run = parse_run(text, "g");
  EXPECT_TRUE(run.records.empty());
  EXPECT_EQ(run.problems.size(), 21U);
  EXPECT_NE(run.problems.back().find("80 more"), std::string::npos);
}

TEST(ReadRun, CutShortDocumentSaysWhere) {
  auto run = parse_run("{\n  \"corpus\": \"c\",\n  \"types\": {\n", "doc.json");
  EXPECT_TRUE(run.records.empty());
  ASSERT_FALSE(run.problems.empty());
  EXPECT_NE(run.problems.back().find("one JSON document"), std::string::npos);
}

TEST(ReadRun, ADocumentWithANumberNoDoubleHoldsIsSaidNotThrown) {
  auto run = parse_run("{\n  \"corpus\": \"c\",\n  \"total\": 1e99999\n}\n", "doc.json");
  EXPECT_TRUE(run.records.empty());
  ASSERT_FALSE(run.problems.empty());
  EXPECT_NE(run.problems.back().find("number overflow"), std::string::npos) << run.problems.back();
}

TEST(ReadRun, EmptyFileIsSaid) {
  auto run = parse_run("  \n", "empty");
  EXPECT_TRUE(run.records.empty());
  ASSERT_EQ(run.problems.size(), 1U);
  EXPECT_NE(run.problems[0].find("empty"), std::string::npos);
}

TEST(ReadRun, MissingFileThrowsNamingIt) {
  try {
    (void)read_run("/nonexistent/run.jsonl");
    FAIL() << "no error";
  } catch (const errand::LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/run.jsonl"), std::string::npos);
  }
}

TEST(ReadRun, ReadsAFile) {
  auto path = std::filesystem::temp_directory_path() / "errand_report_read_test.jsonl";
  std::ofstream(path) << "{\"id\":\"a\",\"ok\":true}\n";
  auto run = read_run(path);
  EXPECT_EQ(run.records.size(), 1U);
  EXPECT_EQ(run.source, path.string());
  std::filesystem::remove(path);
}

}  // namespace
