// The 24 evaluation sentences of the thesis (section 4.2.1) in its vocabulary: locations kitchen,
// office, table, exit; objects juice (drink) and pringles (food); persons Carmen, Susi, Viktor.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

struct Case {
  const char* text;
  const char* expected;
};

const char* const hello = R"({"task":"talk","text":"hello my name is lisa"})";
const char* const front = R"({"at":"here"})";

std::string follow() { return std::string(R"({"task":"follow","person":)") + front + "}"; }
std::string recognize() { return std::string(R"({"task":"recognize","person":)") + front + "}"; }
const char* const hear = R"({"task":"hear","text":"next task"})";

TEST(ThesisSentences, AllTwentyFourParseAsTheThesisIntended) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"go to the kitchen and take the drink.", R"([{"task":"navigate","to":"kitchen"},{"task":"grab","category":"drink"}])"},
      {"follow the person in front of you learn Carmen say hello my name is lisa and grab the drink.",
       "[" + follow() + R"(,{"task":"learn","person":{"name":"carmen"}},)" + hello + R"(,{"task":"grab","category":"drink"}])"},
      {"move to the exit.", R"([{"task":"navigate","to":"exit"}])"},
      {"talk hello my name is lisa and hear next task.", std::string("[") + hello + "," + hear + "]"},
      {"follow the person in front of you talk hello my name is lisa and recognize the person in front of you.",
       "[" + follow() + "," + hello + "," + recognize() + "]"},
      {"drive to the table grab the drink learn Susi bring it to the kitchen and talk hello my name is lisa.",
       R"([{"task":"navigate","to":"table"},{"task":"grab","category":"drink"},{"task":"learn","person":{"name":"susi"}},)"
       R"({"task":"deliver","category":"drink","to":"kitchen"},)" + std::string(hello) + "]"},
      {"follow the person in front of you get the food and drive to the office.",
       "[" + follow() + R"(,{"task":"grab","category":"food"},{"task":"navigate","to":"office"}])"},
      {"recognize the person in front of you learn Viktor follow the person in front of you hear next task and identify the person in front of you.",
       "[" + recognize() + R"(,{"task":"learn","person":{"name":"viktor"}},)" + follow() + "," + hear + "," + recognize() + "]"},
      {"drive to the office grip the food bring it to the exit follow the person in front of you and hear next task.",
       R"([{"task":"navigate","to":"office"},{"task":"grab","category":"food"},{"task":"deliver","category":"food","to":"exit"},)" +
           follow() + "," + hear + "]"},
      {"follow the person in front of you.", "[" + follow() + "]"},
      {"recognize the person in front of you introduce yourself and drive to the office.",
       "[" + recognize() + R"(,{"task":"talk","topic":"self_introduction"},{"task":"navigate","to":"office"}])"},
      {"talk hello my name is lisa go to the kitchen hear next task and recognize the person in front of you.",
       std::string("[") + hello + R"(,{"task":"navigate","to":"kitchen"},)" + hear + "," + recognize() + "]"},
      {"grasp the food and identify the person in front of you.", R"([{"task":"grab","category":"food"},)" + recognize() + "]"},
      {"talk hello my name is lisa get the food give it to Susi talk hello my name is lisa and hear next task.",
       std::string("[") + hello + R"(,{"task":"grab","category":"food"},{"task":"deliver","category":"food","to":{"name":"susi"}},)" +
           hello + "," + hear + "]"},
      {"move to the table grasp the food introduce yourself and put it in the table.",
       R"([{"task":"navigate","to":"table"},{"task":"grab","category":"food"},{"task":"talk","topic":"self_introduction"},)"
       R"({"task":"place","category":"food","on":"table"}])"},
      {"say hello my name is lisa recognize the person in front of you and hear next task.",
       std::string("[") + hello + "," + recognize() + "," + hear + "]"},
      {"get the juice hear next task go to the table and identify the person in front of you.",
       std::string(R"([{"task":"grab","object":"juice"},)") + hear + R"(,{"task":"navigate","to":"table"},)" + recognize() + "]"},
      {"talk hello my name is lisa and talk hello my name is lisa.", std::string("[") + hello + "," + hello + "]"},
      {"follow the person in front of you follow the person in front of you take the food and navigate to the table.",
       "[" + follow() + "," + follow() + R"(,{"task":"grab","category":"food"},{"task":"navigate","to":"table"}])"},
      {"learn Susi grab the food and hear next task.",
       std::string(R"([{"task":"learn","person":{"name":"susi"}},{"task":"grab","category":"food"},)") + hear + "]"},
      // Alyssa is no known name: learning a new person is what "learn" is for.
      {"learn Alyssa and follow the person in front of you.", R"([{"task":"learn","person":{"name":"alyssa"}},)" + follow() + "]"},
      {"take the drink talk hello my name is lisa and release it in the kitchen.",
       R"([{"task":"grab","category":"drink"},)" + std::string(hello) + R"(,{"task":"place","category":"drink","on":"kitchen"}])"},
      {"identify the person in front of you.", "[" + recognize() + "]"},
      {"drive to the office and hear next task.", R"([{"task":"navigate","to":"office"},)" + std::string(hear) + "]"},
  };
  ASSERT_EQ(cases.size(), 24u);
  for (const auto& [text, expected] : cases) EXPECT_EQ(mismatch(thesis(), text, expected), "") << text;
}

TEST(ThesisSentences, UnknownPeopleAreNotUnderstoodOutsideLearning) {
  auto result = thesis().parse("follow Alyssa to the kitchen");
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("alyssa"), std::string::npos) << result.error;
}

}  // namespace
}  // namespace errand::language::testing
