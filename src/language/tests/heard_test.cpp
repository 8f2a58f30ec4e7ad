// Parsing what a recogniser heard: names_left_out, the check that a parse of heard words holds
// every world name heard (errand/language/heard.hpp). It must say "left out" for a garbled
// hypothesis the parser reads by skipping a name, and nothing for the right parse of a command
// as it is said (no punctuation: speech has none).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "errand/language/heard.hpp"
#include "test_support.hpp"

namespace errand::language::testing {
namespace {

std::vector<std::string> spoken_words(const std::string& text) {
  std::vector<std::string> words;
  for (auto& token : tokenize(text))
    if (token != "," && token != ".") words.push_back(token);
  return words;
}

std::string joined(const std::vector<std::string>& words) {
  std::string said;
  for (const auto& word : words) said += (said.empty() ? "" : " ") + word;
  return said;
}

std::vector<std::string> left_out(const std::string& text) {
  auto words = spoken_words(text);
  return names_left_out(incheon().lexicon(), words, incheon().parse(joined(words)));
}

using Names = std::vector<std::string>;

// The parser refuses a parse that leaves a name out itself (everyday_test.cpp,
// Refusals.ANameNoStepHoldsIsAskedAbout); names_left_out checks the heard words again, phrase by
// phrase, for the listener. Here it is given the parse's steps as if they had been accepted.
std::vector<std::string> left_out_of_steps(const std::string& text) {
  auto words = spoken_words(text);
  auto result = incheon().parse(joined(words));
  EXPECT_FALSE(result.ok) << text << ": the parser asks about the name itself";
  result.ok = true;
  return names_left_out(incheon().lexicon(), words, result);
}

TEST(NamesLeftOut, ANameNoStepHoldsIsSaid) {
  EXPECT_EQ(left_out_of_steps("tail the person at the dishwasher but over the person at the cooking table"),
            Names{"cooking table"});
  EXPECT_EQ(left_out_of_steps("okay over theres an plate in the laundry time"), (Names{"plate", "laundry"}));
  EXPECT_EQ(left_out_of_steps("wave at the entrance until the person wearing a red coats sofa"), Names{"entrance"});
}

TEST(NamesLeftOut, EveryNameOfARightParseIsHeld) {
  EXPECT_EQ(left_out("bring me a drink from the cabinet"), Names{});
  EXPECT_EQ(left_out("guide the person wearing a white shirt to the kitchen"), Names{}) << "the shirt is worn";
  EXPECT_EQ(left_out("say hello to the person in the kitchen and tell them the time"), Names{});
  EXPECT_EQ(left_out("if jane is in the kitchen tell her the time"), Names{});
}

TEST(NamesLeftOut, WhatACommandSaysNoToOrCorrectsIsLeftOutOnPurpose) {
  EXPECT_EQ(left_out("go to the living room but dont greet jane"), Names{});
  EXPECT_EQ(left_out("bring me the coke no the pepsi"), Names{});
  EXPECT_EQ(left_out("bring me a drink but not the milk"), Names{});
}

TEST(NamesLeftOut, NothingForAParseThatIsNotOk) {
  EXPECT_EQ(left_out("bring me the"), Names{});
  EXPECT_EQ(names_left_out(incheon().lexicon(), {}, ParseResult{}), Names{});
}

TEST(ArticlesThatDisagree, AnArticleOfOneBeforeAPluralIsSaid) {
  auto disagree = [](const std::string& text) { return articles_that_disagree(incheon().lexicon(), spoken_words(text)); };
  EXPECT_EQ(disagree("grab a drinks from the cabinet and bring it to me"), Names{"a drinks"});
  EXPECT_EQ(disagree("bring me an apples"), Names{"an apples"});
  EXPECT_EQ(disagree("afterwards spot a angel to the dishwasher"), Names{"a angel"});
  EXPECT_EQ(disagree("follow angel to the dishwasher"), Names{});
  EXPECT_EQ(disagree("grab all the drinks from the cabinet"), Names{});
  EXPECT_EQ(disagree("grab a drink from the cabinet"), Names{});
  EXPECT_EQ(disagree("bring me a couple of apples"), Names{}) << "a quantity, not an article";
  EXPECT_EQ(disagree("get a cornflakes from the shelf"), Names{}) << "an object named in the plural is one thing";
  EXPECT_EQ(disagree("put both milk in the dishwasher"), Names{"both milk"});
  EXPECT_EQ(disagree("put both apples in the dishwasher"), Names{});
  EXPECT_EQ(disagree("put my cup to the sink put both of milk in the dishwasher"), Names{"both of milk"});
  EXPECT_EQ(disagree("put both of them in the dishwasher"), Names{});
  EXPECT_EQ(disagree("put both some milk in the dishwasher"), Names{"both some"});
  EXPECT_EQ(disagree("put both of the cups in the dishwasher"), Names{});
  EXPECT_EQ(disagree("bring me both the soju"), Names{"both the soju"});
  EXPECT_EQ(disagree("bring me both the cups"), Names{});
  EXPECT_EQ(disagree("give morgan a drink it anything both a soju"), Names{"both a"});
  EXPECT_EQ(disagree("bring me both a coke and a pepsi"), Names{});
  // A number before a name in the singular is most often a plural "s" not heard: "two apple".
  EXPECT_EQ(disagree("could you bring me two apple"), Names{});
  EXPECT_EQ(disagree("bring me a couple of cups"), Names{});
  EXPECT_EQ(disagree(""), Names{});
}

// Said without punctuation, the corpora's commands parse right, hold every name they name and
// use every verb: the checks would ask back about none of them.
TEST(NamesLeftOut, TheCorporasRightParsesExplainEveryNameVerbAndArticle) {
  for (const char* corpus : {"gpsr-incheon2026-dev.jsonl", "rewordings.jsonl", "gpsr-incheon2026-dev-rephrased.jsonl"}) {
    std::ifstream in(corpora() / corpus);
    std::size_t right = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      auto entry = nlohmann::json::parse(line);
      const auto text = entry["text"].get<std::string>();
      auto words = spoken_words(text);
      auto result = incheon().parse(joined(words));
      EXPECT_EQ(result.unused_verbs, Names{}) << corpus << ": every verb said heads a step: " << text;
      if (!result.ok) continue;
      ++right;
      EXPECT_EQ(names_left_out(incheon().lexicon(), words, result), Names{}) << corpus << ": " << text;
      EXPECT_EQ(articles_that_disagree(incheon().lexicon(), words), Names{}) << corpus << ": " << text;
    }
    EXPECT_GT(right, 200U) << corpus;
  }
}

}  // namespace
}  // namespace errand::language::testing
