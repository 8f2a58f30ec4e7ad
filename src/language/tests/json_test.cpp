// The spec's JSON shape and comparison rules.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

TEST(FramesJson, ShapeAsTheSpecShowsIt) {
  auto json = to_json(incheon().parse("Meet Charlie in the kitchen and follow them to the sink"));
  EXPECT_EQ(json.dump(),
            R"({"text":"Meet Charlie in the kitchen and follow them to the sink","ok":true,"steps":[)"
            R"({"task":"find_person","person":{"name":"charlie","at":"kitchen"}},)"
            R"({"task":"follow","person":{"name":"charlie"},"to":"sink"}]})");
}

TEST(FramesJson, PersonMeIsAString) {
  auto json = to_json(incheon().parse("Give me a hand towel from the laundry table"));
  EXPECT_EQ(json["steps"][1]["to"], "me");
  EXPECT_EQ(json["steps"][0].size(), 3u) << "only the fields the frame has";
}

TEST(FramesJson, NotUnderstoodCarriesErrorAndQuestion) {
  auto json = to_json(incheon().parse("bring me something"));
  EXPECT_EQ(json["ok"], false);
  EXPECT_TRUE(json.contains("error"));
  EXPECT_TRUE(json.contains("question"));
}

TEST(FramesComparison, CaseSeparatorsAndExtraFields) {
  auto expected = nlohmann::json::parse(R"([{"task":"grab","object":"hand towel"}])");
  EXPECT_TRUE(json_matches(expected, nlohmann::json::parse(R"([{"task":"GRAB","object":"Hand_Towel","from":"sofa"}])")));
  EXPECT_TRUE(json_matches(expected, nlohmann::json::parse(R"([{"task":"grab","object":"hand-towel"}])")));
  std::string why;
  EXPECT_FALSE(json_matches(expected, nlohmann::json::parse(R"([{"task":"grab","category":"fabric"}])"), &why));
  EXPECT_NE(why.find("object"), std::string::npos) << why;
  EXPECT_FALSE(json_matches(expected, nlohmann::json::parse(R"([])")));
  EXPECT_FALSE(json_matches(nlohmann::json::parse(R"([{"to":"me"}])"), nlohmann::json::parse(R"([{"to":{"name":"me"}}])")));
}

}  // namespace
}  // namespace errand::language::testing
