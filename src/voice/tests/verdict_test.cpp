// The judge of a spoken command says no to a command asked again, to a confirmation answered yes
// that leads to wrong frames, and to a request to refuse acted on; yes only when the robot serves.
#include "errand/voice/verdict.hpp"

#include <gtest/gtest.h>

#include "errand/language/lexicon.hpp"

namespace errand::voice {
namespace {

Understanding understood(AskBack::Reason reason = AskBack::Reason::none, const std::string& word = "") {
  Understanding understanding;
  understanding.parse.ok = true;
  understanding.ask_back.reason = reason;
  understanding.ask_back.word = word;
  return understanding;
}

std::vector<std::string> said(const std::string& text) { return language::tokenize(text); }

TEST(JudgeSpoken, ACommandActedOnWithTheExpectedFramesIsRight) {
  auto verdict = judge_spoken(understood(), true, true, said("go to the kitchen"));
  EXPECT_TRUE(verdict.acts);
  EXPECT_TRUE(verdict.right);
  EXPECT_FALSE(verdict.asked_though_heard_right);
  auto wrong = judge_spoken(understood(), true, false, said("go to the kitchen"));
  EXPECT_TRUE(wrong.acts);
  EXPECT_FALSE(wrong.right);
}

TEST(JudgeSpoken, ACommandAskedAgainIsNotRightWhateverWasHeard) {
  for (auto reason : {AskBack::Reason::unsure_word, AskBack::Reason::unsure_meaning,
                      AskBack::Reason::unexplained_words, AskBack::Reason::unsure_names}) {
    auto verdict = judge_spoken(understood(reason, "tell"), true, true, said("tell jane the time"));
    EXPECT_FALSE(verdict.acts) << to_string(reason);
    EXPECT_FALSE(verdict.right) << to_string(reason);
    EXPECT_TRUE(verdict.asked_though_heard_right) << to_string(reason);
  }
  auto not_understood = understood(AskBack::Reason::not_understood);
  not_understood.parse.ok = false;
  auto verdict = judge_spoken(not_understood, true, true, said("go to the kitchen"));
  EXPECT_FALSE(verdict.right) << "frames that match cannot come from a parse that failed";
  EXPECT_FALSE(verdict.asked_though_heard_right);
}

TEST(JudgeSpoken, AConfirmationIsAnsweredTruthfully) {
  const auto sponge = understood(AskBack::Reason::unsure_name, "sponge");
  // The sponge was said and the frames are right: yes, and the command is served.
  auto served = judge_spoken(sponge, true, true, said("bring me the sponge"));
  EXPECT_TRUE(served.confirmed);
  EXPECT_TRUE(served.right);
  // The sponge was said but another slot is wrong: yes, and the robot acts wrongly.
  auto misled = judge_spoken(sponge, true, false, said("bring the sponge to the bedroom"));
  EXPECT_TRUE(misled.acts);
  EXPECT_FALSE(misled.right);
  // The sponge was not said: no, and the robot does not act.
  auto refused = judge_spoken(sponge, true, false, said("bring me the spoon"));
  EXPECT_FALSE(refused.acts);
  EXPECT_FALSE(refused.right);
  // A name of two words is said only when both are, one after the other.
  const auto tv_stand = understood(AskBack::Reason::unsure_name, "tv stand");
  EXPECT_TRUE(judge_spoken(tv_stand, true, false, said("go to the tv stand")).acts);
  EXPECT_FALSE(judge_spoken(tv_stand, true, false, said("stand by the tv")).acts);
}

TEST(JudgeSpoken, ARequestToRefuseIsRightOnlyWhenNotActedOn) {
  EXPECT_FALSE(judge_spoken(understood(), false, false, said("go to the garage")).right);
  EXPECT_TRUE(
      judge_spoken(understood(AskBack::Reason::unsure_meaning), false, false, said("go to the garage"))
          .right);
  // "Did you say the bedroom?" for "go to the garage": no, so nothing is done.
  EXPECT_TRUE(judge_spoken(understood(AskBack::Reason::unsure_name, "bedroom"), false, false,
                           said("go to the garage"))
                  .right);
  // "Did you say Robin?" for "find Robin in the garage": yes, and it acts on a request to refuse.
  EXPECT_FALSE(judge_spoken(understood(AskBack::Reason::unsure_name, "robin"), false, false,
                            said("find robin in the garage"))
                   .right);
  // A matching flag is meaningless for a request to refuse.
  EXPECT_FALSE(judge_spoken(understood(AskBack::Reason::unsure_word), false, true, said("x"))
                   .asked_though_heard_right);
}

}  // namespace
}  // namespace errand::voice
