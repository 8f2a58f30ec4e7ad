#include <gtest/gtest.h>

#include <stdexcept>

#include "errand/report/report.hpp"

namespace {

using errand::report::compare;
using errand::report::Json;
using errand::report::parse_run;

std::vector<std::string> ids(const Json& rows) {
  std::vector<std::string> out;
  for (const auto& row : rows) out.push_back(row["id"].get<std::string>());
  return out;
}

const char* run_a = R"({"id":"1","type":"bring","text":"bring a cup","ok":true,"reason":""}
{"id":"2","type":"bring","text":"bring a plate","ok":false,"reason":"not understood: plate"}
{"id":"3","type":"greet","text":"greet Mike","ok":true,"reason":""}
{"id":"4","type":"greet","text":"greet Anna","ok":false,"reason":"not understood: Anna"}
{"id":"5","type":"greet","text":"greet Bo","ok":false,"reason":"x","cause":"not_found"}
)";
const char* run_b = R"({"id":"1","type":"bring","text":"bring a cup","ok":true,"reason":""}
{"id":"2","type":"bring","text":"bring a plate","ok":true,"reason":""}
{"id":"3","type":"greet","text":"greet Mike","ok":false,"reason":"y","cause":"fault:grasp"}
{"id":"4","type":"greet","text":"greet Anna","ok":false,"reason":"not understood: still"}
{"id":"5","type":"greet","text":"greet Bo","ok":false,"reason":"z","cause":"misunderstood:person"}
{"id":"6","type":"greet","text":"greet Cy","ok":true,"reason":""}
)";

TEST(Compare, BetterWorseAndChangedCommandByCommand) {
  auto model = compare(parse_run(run_a, "a.jsonl"), parse_run(run_b, "b.jsonl"));
  EXPECT_EQ(model["of"], "eval run");
  EXPECT_EQ(ids(model["better"]), std::vector<std::string>{"2"});
  EXPECT_EQ(ids(model["worse"]), std::vector<std::string>{"3"});
  // 4 fails in both for the same reason class: not listed; 5 fails for another cause.
  EXPECT_EQ(ids(model["changed"]), std::vector<std::string>{"5"});
  EXPECT_EQ(model["worse"][0]["b"]["reason"], "y");
  EXPECT_EQ(model["shared"], 5);
  EXPECT_TRUE(model["only_a"].empty());
  EXPECT_EQ(ids(model["only_b"]), std::vector<std::string>{"6"});
  ASSERT_EQ(model["types"].size(), 2U);
  EXPECT_EQ(model["types"][0]["a"]["ok"], 1);
  EXPECT_EQ(model["types"][0]["b"]["ok"], 2);
}

TEST(Compare, RunsOverDifferentCorporaListTheCommandsTheyDoNotShare) {
  auto model =
      compare(parse_run(run_a, "a.jsonl"), parse_run(R"({"id":"9","ok":true,"reason":""})", "b.jsonl"));
  EXPECT_EQ(model["only_a"].size(), 5U);
  EXPECT_EQ(ids(model["only_b"]), std::vector<std::string>{"9"});
  EXPECT_EQ(model["shared"], 0);
  bool said = false;
  for (const auto& note : model["notes"])
    said |= note.get<std::string>().find("do not share") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(Compare, SameRunHasNothingBetterOrWorse) {
  auto model = compare(parse_run(run_a, "a"), parse_run(run_a, "a"));
  EXPECT_TRUE(model["better"].empty());
  EXPECT_TRUE(model["worse"].empty());
  EXPECT_TRUE(model["changed"].empty());
}

TEST(Compare, GpsrTestsByScore) {
  auto model = compare(
      parse_run("{\"test\":1,\"score\":10,\"items\":{}}\n{\"test\":2,\"score\":50,\"items\":{}}\n", "a"),
      parse_run("{\"test\":1,\"score\":30,\"items\":{}}\n{\"test\":2,\"score\":40,\"items\":{}}\n", "b"));
  EXPECT_EQ(ids(model["better"]), std::vector<std::string>{"test 1"});
  EXPECT_EQ(ids(model["worse"]), std::vector<std::string>{"test 2"});
  EXPECT_DOUBLE_EQ(model["worse"][0]["change"].get<double>(), -10.0);
}

TEST(Compare, ParseRunsCompareTheirFailures) {
  auto a =
      R"({"total":3,"passed":1,"accuracy":0.33,"types":{},"failures":[{"id":"1","why":"x"},{"id":"2","why":"y"}]})";
  auto b =
      R"({"total":3,"passed":2,"accuracy":0.66,"types":{},"failures":[{"id":"2","why":"y"},{"id":"3","why":"z"}]})";
  auto model = compare(parse_run(a, "a"), parse_run(b, "b"));
  EXPECT_EQ(ids(model["better"]), std::vector<std::string>{"1"});
  EXPECT_EQ(ids(model["worse"]), std::vector<std::string>{"3"});
  EXPECT_FALSE(model["notes"].empty());
}

TEST(Compare, RunsOfDifferentKindsAreRefused) {
  EXPECT_THROW((void)compare(parse_run(run_a, "a"), parse_run("{\"test\":1,\"score\":3,\"items\":{}}", "g")),
               std::invalid_argument);
  EXPECT_THROW((void)compare(parse_run(run_a, "a"), parse_run("{\"x\":1}", "x")), std::invalid_argument);
}

}  // namespace
