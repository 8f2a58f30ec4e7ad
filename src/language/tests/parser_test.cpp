// The parser's behaviour beyond the corpora: ambiguity resolved by meaning, pronouns, misheard
// words, conditions, questions back, and input that must neither crash nor hang.
#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

TEST(Ambiguity, TakeIsGraspWithAnObjectAndGuideWithAPerson) {
  EXPECT_EQ(mismatch(incheon(), "take the cup from the sink", R"([{"task":"grab","object":"cup","from":"sink"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "take Jane from the sink to the exit",
                     R"([{"task":"guide","person":{"name":"jane"},"from":"sink","to":"exit"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "take the sitting person to the bedroom",
                     R"([{"task":"guide","person":{"pose":"sitting"},"to":"bedroom"}])"), "");
}

TEST(Ambiguity, BringMeFromDiffersFromBringItTo) {
  EXPECT_EQ(mismatch(incheon(), "bring me a cup from the sink",
                     R"([{"task":"grab","object":"cup","from":"sink"},{"task":"deliver","object":"cup","to":"me"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "grab the cup and bring it to the sink",
                     R"([{"task":"grab","object":"cup"},{"task":"deliver","object":"cup","to":"sink"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "find the cup and bring it to Jane",
                     R"([{"task":"find_object","object":"cup"},{"task":"grab","object":"cup"},)"
                     R"({"task":"deliver","object":"cup","to":{"name":"jane"}}])"), "");
}

// A word that is a person's name and a place (the thesis's failure case) is resolved by the verb
// and the preposition.
TEST(Ambiguity, NameThatIsAlsoAPlaceIsResolvedByVerbAndPreposition) {
  Vocabulary vocabulary = load_vocabulary(corpora() / "vocabularies" / "thesis.yaml");
  vocabulary.rooms.push_back({"paris", {}});
  vocabulary.people.push_back({"paris", {}});
  Parser parser(vocabulary, load_language_file(source_dir() / "data" / "language" / "en.yaml"));
  EXPECT_EQ(mismatch(parser, "go to paris", R"([{"task":"navigate","to":"paris"}])"), "");
  EXPECT_EQ(mismatch(parser, "follow paris", R"([{"task":"follow","person":{"name":"paris"}}])"), "");
  EXPECT_EQ(mismatch(parser, "meet paris in the kitchen", R"([{"task":"find_person","person":{"name":"paris","at":"kitchen"}}])"), "");
  EXPECT_EQ(mismatch(parser, "bring the juice to paris",
                     R"([{"task":"grab","object":"juice"},{"task":"deliver","object":"juice","to":{"name":"paris"}}])"), "");
  EXPECT_EQ(mismatch(parser, "find the juice in paris", R"([{"task":"find_object","object":"juice","at":"paris"}])"), "");
  EXPECT_EQ(mismatch(parser, "guide susi to paris", R"([{"task":"guide","person":{"name":"susi"},"to":"paris"}])"), "");
  EXPECT_EQ(mismatch(parser, "put the juice on paris",
                     R"([{"task":"grab","object":"juice"},{"task":"place","object":"juice","on":"paris"}])"), "");
}

TEST(References, ThereIsTheLatestPlaceAndThemTheLatestPerson) {
  EXPECT_EQ(mismatch(incheon(), "go to the kitchen and find Jane there then follow her",
                     R"([{"task":"navigate","to":"kitchen"},{"task":"find_person","person":{"name":"jane","at":"kitchen"}},)"
                     R"({"task":"follow","person":{"name":"jane"}}])"), "");
  EXPECT_EQ(mismatch(incheon(), "find a drink in the kitchen, grasp it",
                     R"([{"task":"find_object","category":"drink","at":"kitchen"},{"task":"grab","category":"drink"}])"), "");
}

TEST(Rewording, DroppedArticlesAndPrepositions) {
  EXPECT_EQ(mismatch(incheon(), "go kitchen take cup give it Jane",
                     R"([{"task":"navigate","to":"kitchen"},{"task":"grab","object":"cup"},)"
                     R"({"task":"deliver","object":"cup","to":{"name":"jane"}}])"), "");
}

TEST(Rewording, CaseAndPunctuationDoNotMatter) {
  EXPECT_EQ(mismatch(incheon(), "GO TO THE KITCHEN!!! then... FIND the COKE?!",
                     R"([{"task":"navigate","to":"kitchen"},{"task":"find_object","object":"coke"}])"), "");
}

TEST(Rewording, PeopleDescribedInOtherWords) {
  for (const char* text : {"follow the person with their left arm up", "follow whoever is raising their left hand",
                           "follow the person who has their left arm raised"}) {
    auto result = incheon().parse(text);
    EXPECT_TRUE(result.ok) << text << ": " << result.error;
    ASSERT_EQ(result.steps.size(), 1u) << text;
    ASSERT_TRUE(result.steps[0].person) << text;
    EXPECT_EQ(result.steps[0].person->gesture, "raising_left_arm") << text;
  }
  EXPECT_EQ(mismatch(incheon(), "greet whoever is sitting in the kitchen",
                     R"([{"task":"greet","person":{"pose":"sitting","at":"kitchen"}}])"), "");
}

TEST(Rewording, TopicsInOtherWords) {
  EXPECT_EQ(mismatch(incheon(), "say what time it is", R"([{"task":"talk","topic":"time"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "tell me the name of your team", R"([{"task":"talk","topic":"team_name"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "say hello my name is robot", R"([{"task":"talk","text":"hello my name is robot"}])"), "");
}

TEST(Rewording, SingularAndPluralCategoryWords) {
  EXPECT_EQ(mismatch(incheon(), "how many drinks are on the cabinet",
                     R"([{"task":"count","what":"objects","category":"drink","at":"cabinet"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "count every drink on the cabinet",
                     R"([{"task":"count","what":"objects","category":"drink","at":"cabinet"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "find foods in the kitchen", R"([{"task":"find_object","category":"food","at":"kitchen"}])"), "");
}

TEST(MisheardWords, CloseWordsAreCorrectedWithAConfidence) {
  auto result = incheon().parse("bring me the spunge from the kitchin");
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(mismatch(incheon(), "bring me the spunge from the kitchin",
                     R"([{"task":"grab","object":"sponge","from":"kitchen"},{"task":"deliver","object":"sponge","to":"me"}])"), "");
  ASSERT_EQ(result.corrections.size(), 2u);
  EXPECT_EQ(result.corrections[0].heard, "spunge");
  EXPECT_EQ(result.corrections[0].taken_for, "sponge");
  EXPECT_GT(result.corrections[0].confidence, 0.5);
  EXPECT_LT(result.corrections[0].confidence, 1.0);
  EXPECT_LT(result.confidence, 1.0);
}

TEST(MisheardWords, SoundingAlikeCountsToo) {
  EXPECT_EQ(mismatch(incheon(), "follow charly", R"([{"task":"follow","person":{"name":"charlie"}}])"), "");
  EXPECT_EQ(mismatch(incheon(), "go to the bedrom", R"([{"task":"navigate","to":"bedroom"}])"), "");
}

TEST(MisheardWords, OrdinaryWordsAreNotTakenForNames) {
  auto result = incheon().parse("find the person waiting in the kitchen");
  for (const auto& correction : result.corrections) EXPECT_NE(correction.heard, "waiting");
}

TEST(Conditions, AnAlternativeFillsOtherwise) {
  EXPECT_EQ(mismatch(incheon(), "if you cannot find the cup, bring me a bowl",
                     R"([{"task":"find_object","object":"cup","otherwise":[{"task":"grab","object":"bowl"},)"
                     R"({"task":"deliver","object":"bowl","to":"me"}]}])"), "");
  EXPECT_EQ(mismatch(incheon(), "bring me the cup. If you can't find it, bring me a bowl.",
                     R"([{"task":"grab","object":"cup","otherwise":[{"task":"grab","object":"bowl"},)"
                     R"({"task":"deliver","object":"bowl","to":"me"}]},{"task":"deliver","object":"cup","to":"me"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "take the cup from the sink, otherwise take the bowl",
                     R"([{"task":"grab","object":"cup","from":"sink","otherwise":[{"task":"grab","object":"bowl"}]}])"), "");
}

TEST(NotUnderstood, MissingSlotGetsAQuestion) {
  auto result = incheon().parse("bring me something");
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.question, "What should I bring?");
  EXPECT_FALSE(result.error.empty());
  result = incheon().parse("go to");
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.question, "Where should I go?");
}

TEST(NotUnderstood, ErrorNamesTheUnknownWord) {
  auto result = incheon().parse("bring me the unicorn from the kitchen");
  EXPECT_FALSE(result.ok);
  EXPECT_EQ(result.error, "unknown object 'unicorn'");
  ASSERT_EQ(result.unknown_words.size(), 1u);
  EXPECT_EQ(result.unknown_words[0], "unicorn");
}

TEST(NotUnderstood, GarbageEmptyHugeAndBinaryInput) {
  EXPECT_FALSE(incheon().parse("").ok);
  EXPECT_FALSE(incheon().parse("   ,,, ... ").ok);
  auto garbage = incheon().parse("qwzx plorf glibber");
  EXPECT_FALSE(garbage.ok);
  EXPECT_NE(garbage.error.find("qwzx"), std::string::npos) << garbage.error;
  std::string huge;
  while (huge.size() < (1u << 20)) huge += "go to the kitchen and ";
  auto long_result = incheon().parse(huge);
  EXPECT_FALSE(long_result.ok);
  EXPECT_NE(long_result.error.find("too long"), std::string::npos);
  std::mt19937 random(7);
  std::string binary(1u << 16, '\0');
  for (auto& byte : binary) byte = static_cast<char>(random() & 0xff);
  auto binary_result = incheon().parse(binary);
  EXPECT_FALSE(binary_result.text.empty());
  std::string no_spaces(1u << 20, 'a');
  EXPECT_FALSE(incheon().parse(no_spaces).ok);
}

TEST(SimpleTasks, LearnRecognizeStopContinue) {
  EXPECT_EQ(mismatch(incheon(), "memorize the cup", R"([{"task":"learn","object":"cup"}])"), "");
  // A person errand does not know is named by the words said, and the result says it guessed.
  auto stranger = incheon().parse("learn Alyssa");
  ASSERT_TRUE(stranger.ok) << stranger.error;
  EXPECT_EQ(stranger.unknown_names, std::vector<std::string>{"alyssa"});
  EXPECT_LT(stranger.confidence, 1.0);
  EXPECT_TRUE(incheon().parse("learn Jane").unknown_names.empty());
  EXPECT_EQ(mismatch(incheon(), "identify the person in front of you", R"([{"task":"recognize","person":{"at":"here"}}])"), "");
  EXPECT_EQ(mismatch(incheon(), "stop", R"([{"task":"stop"}])"), "");
  EXPECT_EQ(mismatch(incheon(), "continue", R"([{"task":"continue"}])"), "");
}

}  // namespace
}  // namespace errand::language::testing
