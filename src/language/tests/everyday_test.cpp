// Version 2 of the frames: everyday requests (docs/command-frames.md, "Version 2"). Phrasings
// here are errand's own, not the shared dev corpus's. Every phenomenon is checked for the frames
// it must give and, where a wrong reading is likely, for the one it must not give; refusals
// check that the robot asks back instead of acting on a guess.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

TEST(Quantities, NumbersAndQuantityWordsGoOnEveryStepOfTheThing) {
  EXPECT_EQ(
      exactly("fetch three forks and put them in the dishwasher"),
      json(
          R"([{"task":"grab","object":"fork","quantity":3},{"task":"place","object":"fork","quantity":3,"on":"dishwasher"}])")
          .dump());
  EXPECT_EQ(
      mismatch(
          incheon(), "i need 2 plates",
          R"([{"task":"grab","object":"plate","quantity":2},{"task":"deliver","object":"plate","quantity":2,"to":"me"}])"),
      "");
  EXPECT_EQ(mismatch(incheon(), "take every drink off the cabinet",
                     R"([{"task":"grab","category":"drink","quantity":"all","from":"cabinet"}])"),
            "");
  EXPECT_EQ(
      mismatch(
          incheon(), "bring Axel a pair of lemons",
          R"([{"task":"grab","object":"lemon","quantity":2},{"task":"deliver","object":"lemon","quantity":2,"to":{"name":"axel"}}])"),
      "");
}

// Things said in the plural with no number are more than one, but how many is not said: the
// robot asks ("put the apples in the dishwasher" put one apple away). Said of one ("a linens",
// the generator's words, "one of the fabrics") they are one.
TEST(Quantities, APluralWithoutANumberIsAskedHowMany) {
  auto apples = incheon().parse("put the apples in the dishwasher");
  EXPECT_FALSE(apples.ok) << steps(apples).dump();
  EXPECT_EQ(apples.question, "How many apples do you mean?");
  for (const char* unsaid : {"bring me some apples", "bring me the drinks", "take the apples and put them in the dishwasher"})
    expect_refused(unsaid);
  EXPECT_EQ(exactly("bring me one of the apples"),
            json(R"([{"task":"grab","object":"apple"},{"task":"deliver","object":"apple","to":"me"}])").dump());
  EXPECT_EQ(exactly("bring me one of the drinks"),
            json(R"([{"task":"grab","category":"drink"},{"task":"deliver","category":"drink","to":"me"}])").dump());
  EXPECT_EQ(exactly("find the apples in the kitchen"), json(R"([{"task":"find_object","object":"apple","at":"kitchen"}])").dump())
      << "nothing is taken";
}

TEST(Quantities, OneThingHasNoQuantity) {
  auto result = incheon().parse("bring me a fork");
  ASSERT_TRUE(result.ok);
  for (const auto& step : result.steps) EXPECT_EQ(step.quantity, Frame::one) << step.task;
}

TEST(PickAndExcept, SuperlativeAndExclusionGoOnTheChoosingStep) {
  EXPECT_EQ(exactly("give Jules the lightest fruit from the counter, but not the lemon"),
            json(R"([{"task":"grab","category":"fruit","pick":"lightest","except":"lemon","from":"counter"},)"
                 R"({"task":"deliver","category":"fruit","to":{"name":"jules"}}])")
                .dump());
  EXPECT_EQ(mismatch(incheon(), "look for a snack apart from the seaweed on the shelf",
                     R"([{"task":"find_object","category":"snack","except":"seaweed","at":"shelf"}])"),
            "");
}

TEST(Restrictive, APlaceSaidOfTheThingIsWhereItIsTakenFrom) {
  EXPECT_EQ(
      exactly("put the fork that is on the counter on the dinner table"),
      json(
          R"([{"task":"grab","object":"fork","from":"counter"},{"task":"place","object":"fork","on":"dinner table"}])")
          .dump());
  // Without the restricting clause the only place is where it goes.
  EXPECT_EQ(exactly("put the fork on the dinner table"),
            json(R"([{"task":"grab","object":"fork"},{"task":"place","object":"fork","on":"dinner table"}])")
                .dump());
}

// "take the cup from the milk" (heard for "from the balcony"): a thing where a place should be
// is asked about; read as one more thing, the robot brought the milk as well.
TEST(Fetch, AThingSaidWhereThePlaceShouldBeIsAskedAbout) {
  auto result = incheon().parse("take the cup from the milk to me");
  EXPECT_FALSE(result.ok) << steps(result).dump();
  EXPECT_EQ(result.question, "I did not understand the part with 'from the milk'. Where should I take it from?");
  EXPECT_EQ(exactly("take the milk out of the refrigerator"), json(R"([{"task":"grab","object":"milk","from":"refrigerator"}])").dump());
}

// A time said for a task that takes none ("... just off one minute", heard for "just not the
// knife") is asked about, not dropped.
TEST(Wait, ATimeOnlyAWaitTakesIsAskedAboutElsewhere) {
  auto result = incheon().parse("pass me a dish from the dinner table just off one minute");
  EXPECT_FALSE(result.ok) << steps(result).dump();
  EXPECT_EQ(result.question, "I did not understand what the time is for. What should I do?");
  expect_refused("follow jane for two minutes");
  EXPECT_EQ(exactly("wait 30 seconds and then bring me a coke"),
            json(R"([{"task":"wait","seconds":30},{"task":"grab","object":"coke"},{"task":"deliver","object":"coke","to":"me"}])")
                .dump());
}

TEST(Wait, ForAPersonOrForATime) {
  EXPECT_EQ(exactly("stay by the coat rack until Adel shows up"),
            json(R"([{"task":"wait","for":{"name":"adel"},"at":"coat rack"}])").dump());
  EXPECT_EQ(exactly("hold on for 3 minutes"), json(R"([{"task":"wait","seconds":180}])").dump());
  EXPECT_EQ(exactly("wait an hour and a half"), json(R"([{"task":"wait","seconds":5400}])").dump());
  EXPECT_EQ(exactly("wait at the exit until i get back"),
            json(R"([{"task":"wait","for":"me","at":"exit"}])").dump());
  expect_refused("wait");  // for whom, or how long?
  // A thing is never waited for: "wait it to me" was heard for "bring it to me".
  expect_refused("wait it to me");
  expect_refused("wait the coke");
}

// "half a minute" is half of the unit after it; "and a half" half of the unit said with it. A
// half of things is asked about: "bring me half of the apples" brought one apple.
TEST(Wait, AHalfIsHalfOfItsUnit) {
  auto seconds = [](const char* text) { return nlohmann::json::parse(exactly(text)).at(0).at("seconds").get<int>(); };
  EXPECT_EQ(seconds("wait half a minute"), 30);  // was 60
  EXPECT_EQ(seconds("wait for half an hour"), 1800);
  EXPECT_EQ(seconds("wait a minute and a half"), 90);
  EXPECT_EQ(seconds("wait one and a half minutes"), 90);    // was 30
  EXPECT_EQ(seconds("wait two and a half minutes"), 150);   // was 120
  EXPECT_EQ(seconds("wait five minutes and thirty seconds"), 330);
  auto half = incheon().parse("bring me half of the apples");
  EXPECT_FALSE(half.ok) << steps(half).dump();
  EXPECT_EQ(half.question, "I cannot do the part with 'half of the apples'. How many do you mean?");
  expect_refused("bring me two and a half apples");
}

TEST(Wait, WhenSomeoneArrivesIsWaitingForThem) {
  EXPECT_EQ(
      exactly("when Adel comes, tell him the time"),
      json(R"([{"task":"wait","for":{"name":"adel"}},{"task":"talk","topic":"time","to":{"name":"adel"}}])")
          .dump());
  // Speech has no commas: the "when" clause ends at the arrival it waits for.
  EXPECT_EQ(exactly("when Adel comes tell him the time"), exactly("when Adel comes, tell him the time"));
  EXPECT_EQ(exactly("once jane arrives greet her"),
            json(R"([{"task":"wait","for":{"name":"jane"}},{"task":"greet","person":{"name":"jane"}}])").dump());
}

TEST(Questions, WhereWhatAndWhether) {
  EXPECT_EQ(exactly("where are the instant noodles"),
            json(R"([{"task":"tell_info","info":"location","about":{"object":"instant noodles"},"to":"me"}])")
                .dump());
  EXPECT_EQ(exactly("tell Axel where Robin is"),
            json(R"([{"task":"tell_info","info":"location","about":{"name":"robin"},"to":{"name":"axel"}}])")
                .dump());
  EXPECT_EQ(exactly("what is inside the dishwasher"),
            json(R"([{"task":"tell_info","info":"contents","about":{"at":"dishwasher"},"to":"me"}])").dump());
  EXPECT_EQ(
      exactly("is there a lemon on the counter"),
      json(R"([{"task":"tell_info","info":"presence","about":{"object":"lemon","at":"counter"},"to":"me"}])")
          .dump());
  EXPECT_EQ(
      exactly("is Axel in the laundry"),
      json(R"([{"task":"tell_info","info":"presence","about":{"name":"axel","at":"laundry"},"to":"me"}])")
          .dump());
  expect_refused("what is on the");  // no place
}

TEST(Order, StepsFollowWhatMustHappenFirst) {
  EXPECT_EQ(exactly("take the knife after you go to the kitchen"),
            json(R"([{"task":"navigate","to":"kitchen"},{"task":"grab","object":"knife"}])").dump());
  EXPECT_EQ(exactly("before you go to the exit, greet Jules"),
            json(R"([{"task":"greet","person":{"name":"jules"}},{"task":"navigate","to":"exit"}])").dump());
  EXPECT_EQ(exactly("go to the exit, but first greet Jules"),
            json(R"([{"task":"greet","person":{"name":"jules"}},{"task":"navigate","to":"exit"}])").dump());
  EXPECT_EQ(exactly("once you are at the sink, take the sponge"),
            json(R"([{"task":"navigate","to":"sink"},{"task":"grab","object":"sponge"}])").dump());
  // Plain order stays as said.
  EXPECT_EQ(exactly("go to the exit and greet Jules"),
            json(R"([{"task":"navigate","to":"exit"},{"task":"greet","person":{"name":"jules"}}])").dump());
}

TEST(Corrections, TheLastWordInTheSameRoleWins) {
  EXPECT_EQ(
      exactly("take the fork to the sink, sorry, the knife"),
      json(R"([{"task":"grab","object":"knife"},{"task":"deliver","object":"knife","to":"sink"}])").dump());
  EXPECT_EQ(exactly("follow Axel to the bedroom, I mean to the exit"),
            json(R"([{"task":"follow","person":{"name":"axel"},"to":"exit"}])").dump());
  EXPECT_EQ(exactly("wait 20 seconds, no, make it 40"), json(R"([{"task":"wait","seconds":40}])").dump());
}

TEST(Corrections, HeardWithoutCommasAndNumbersThatCorrectTheirThing) {
  // Speech has no commas: "no" right after a name still corrects it, never fetches both.
  EXPECT_EQ(
      exactly("take the fork no the spoon to the sink"),
      json(R"([{"task":"grab","object":"spoon"},{"task":"deliver","object":"spoon","to":"sink"}])").dump());
  EXPECT_EQ(
      exactly("bring me a lemon. no wait, three lemons"),
      json(
          R"([{"task":"grab","object":"lemon","quantity":3},{"task":"deliver","object":"lemon","quantity":3,"to":"me"}])")
          .dump());
  // A correction marker with nothing of its role before it changes nothing.
  EXPECT_EQ(exactly("sorry, go to the kitchen"), json(R"([{"task":"navigate","to":"kitchen"}])").dump());
}

// A correction followed by a verb says the request again: it replaces the request said last, and
// never adds to it (heard without commas, "bring me the coke no bring me the pepsi" brought both).
TEST(Corrections, ARequestSaidAgainReplacesTheOneBeforeIt) {
  const auto pepsi = json(R"([{"task":"grab","object":"pepsi"},{"task":"deliver","object":"pepsi","to":"me"}])").dump();
  EXPECT_EQ(exactly("bring me the coke no bring me the pepsi"), pepsi);
  EXPECT_EQ(exactly("Bring me the coke. No, bring me the pepsi."), pepsi);
  EXPECT_EQ(exactly("go to the bedroom, actually, go to the laundry"), json(R"([{"task":"navigate","to":"laundry"}])").dump());
  // Only the request said last is taken back.
  EXPECT_EQ(exactly("go to the kitchen and bring me the coke, no, bring me the pepsi"),
            json(R"([{"task":"navigate","to":"kitchen"},{"task":"grab","object":"pepsi"},)"
                 R"({"task":"deliver","object":"pepsi","to":"me"}])")
                .dump());
  // Said between two requests, after "and then", the marker takes nothing back.
  EXPECT_EQ(exactly("go to the kitchen and then, sorry, bring me the coke"),
            json(R"([{"task":"navigate","to":"kitchen"},{"task":"grab","object":"coke"},)"
                 R"({"task":"deliver","object":"coke","to":"me"}])")
                .dump());
  // A "wait" said alone before the correction hesitates; a "don't" after it still says no.
  EXPECT_EQ(exactly("bring me the coke, wait, no, bring me the pepsi"), pepsi);
  EXPECT_EQ(exactly("go to the kitchen, no, dont go to the kitchen"), "[]");
  EXPECT_EQ(exactly("bring me the coke no dont bring me the pepsi"), "[]");
  // Where what is taken back is unclear, the robot asks: another task, a verb of what is said,
  // a verb of an order.
  for (const char* unclear : {"follow me, sorry, bring me the coke", "go to the kitchen and grab the coke, no, go to the bedroom",
                              "tell jane to wait, no, tell robin to wait", "tell jane no follow me",
                              "bring me the coke after you go to the kitchen, no, bring me the pepsi"})
    expect_refused(unclear);
}

TEST(Corrections, LongContradictoryRequestsEndInBoundedTimeWithTheLastWord) {
  std::string text = "bring me the coke";
  for (int i = 0; i < 120; ++i) text += i % 2 == 0 ? ", no, the pepsi" : ", no, the coke";
  auto result = incheon().parse(text);
  ASSERT_TRUE(result.ok) << result.error;
  EXPECT_EQ(steps(result),
            json(R"([{"task":"grab","object":"coke"},{"task":"deliver","object":"coke","to":"me"}])"));
}

TEST(Negation, WhatIsSaidNotToBeDoneGivesNoStep) {
  EXPECT_EQ(exactly("don't take the soju, take the milk"),
            json(R"([{"task":"grab","object":"milk"}])").dump());
  EXPECT_EQ(exactly("do not follow Jules"), "[]");
  // "don't forget to" asks for it: a step, not a refusal to act.
  EXPECT_EQ(exactly("don't forget to greet Jules"), json(R"([{"task":"greet","person":{"name":"jules"}}])").dump());
  EXPECT_TRUE(incheon().parse("do not follow Jules").ok);
  // "it" after a negated request is what that request named.
  EXPECT_EQ(
      exactly("don't bring me the sponge, put it on the shelf"),
      json(R"([{"task":"grab","object":"sponge"},{"task":"place","object":"sponge","on":"shelf"}])").dump());
}

// A "don't" that names no task takes back something unclear: asked about, not ignored (heard by
// eval listen: "tail the waving person in the laundry but dont it is" was a follow).
TEST(Negation, SayingNoToNothingNamedIsAskedAbout) {
  for (const char* text : {"follow jane but dont", "tail the waving person in the laundry but dont it is"}) {
    auto result = incheon().parse(text);
    EXPECT_FALSE(result.ok) << text << " -> " << steps(result).dump();
    EXPECT_EQ(result.question, "What should I not do?") << text;
  }
  // A task said no to, known or not, is no question.
  EXPECT_EQ(exactly("put the plate in the dishwasher but dont touch the knife"),
            json(R"([{"task":"grab","object":"plate"},{"task":"place","object":"plate","on":"dishwasher"}])").dump());
  EXPECT_EQ(exactly("dont go to the kitchen"), "[]");
  EXPECT_EQ(exactly("you dont have to wait for me"), "[]");
  EXPECT_EQ(exactly("follow me and dont talk"), json(R"([{"task":"follow","person":"me"}])").dump());
}

// Speech has no commas: "but don't ..." after a connective is said no to as after a comma, and
// never carried out (found by eval listen: "dont bother greeting anyone" was a greeting).
// What a "don't" says no to must be a task it names, and a time it says must be one that task
// takes: heard for other words, "tail me but dont and then to me tomorrows date" followed the
// operator and "... dont put a minute" brought the dish.
TEST(Negation, ADeclinedClauseNamesItsTaskAndItsTime) {
  expect_refused("tail me but dont and then to me tomorrows date");
  expect_refused("pass me a dish from the dinner table dont put a minute");
  EXPECT_EQ(exactly("dont wait for five minutes, bring me a coke"),
            json(R"([{"task":"grab","object":"coke"},{"task":"deliver","object":"coke","to":"me"}])").dump());
}

TEST(Negation, ANegationAfterAConnectiveIsSaidNoToWithoutAComma) {
  EXPECT_EQ(exactly("go to the living room but dont bother greeting anyone"),
            json(R"([{"task":"navigate","to":"living room"}])").dump());
  EXPECT_EQ(exactly("put the plate in the dishwasher but don't touch the knife"),
            json(R"([{"task":"grab","object":"plate"},{"task":"place","object":"plate","on":"dishwasher"}])").dump());
  EXPECT_EQ(exactly("tell Robin the time but don't tell her the date"),
            json(R"([{"task":"talk","topic":"time","to":{"name":"robin"}}])").dump());
  // An exception without a comma is still an exception of the choice before it.
  EXPECT_EQ(exactly("bring me a drink but not the milk"),
            json(R"([{"task":"grab","category":"drink","except":"milk"},{"task":"deliver","category":"drink","to":"me"}])")
                .dump());
}

// With no comma and no connective a negation before a verb still says no to that verb's task,
// not to the one said before it (heard by eval listen: "bring the apple dont tail me" followed
// the operator, "go dont have to wait for me" waited).
TEST(Negation, ANegationBeforeAVerbSaysNoToThatTaskWithoutAComma) {
  EXPECT_EQ(exactly("bring the apple dont follow me"),
            json(R"([{"task":"grab","object":"apple"},{"task":"deliver","object":"apple","to":"me"}])").dump());
  EXPECT_EQ(exactly("go to the kitchen dont wait for me"), json(R"([{"task":"navigate","to":"kitchen"}])").dump());
  EXPECT_EQ(exactly("go dont have to wait for me"), "[]");
  EXPECT_EQ(exactly("dont bring the apple dont follow me"), "[]");
  // In what is said, a negation is part of the message: nothing else is done.
  EXPECT_EQ(exactly("tell jane dont follow me"), json(R"([{"task":"talk","text":"jane dont follow me","to":{"name":"jane"}}])").dump());
  EXPECT_EQ(exactly("tell jane to not follow you"),
            json(R"([{"task":"talk","text":"jane to not follow you","to":{"name":"jane"}}])").dump());
  // Said of a thing, a negation is still the exception of the choice before it.
  EXPECT_EQ(exactly("bring me a drink not the milk"),
            json(R"([{"task":"grab","category":"drink","except":"milk"},{"task":"deliver","category":"drink","to":"me"}])")
                .dump());
}

// No frame says where not to take a thing from, or what a person must not be doing: a negation
// of such a detail is asked about. Dropped, "bring me the coke not from the kitchen" took the
// coke from the kitchen.
TEST(Negation, ANegationOfADetailNoFrameHoldsIsAskedAbout) {
  auto result = incheon().parse("bring me the coke not from the kitchen");
  EXPECT_FALSE(result.ok) << steps(result).dump();
  EXPECT_EQ(result.question, "I cannot do the part with 'not from the kitchen'. What should I do?");
  for (const char* detail : {"bring me a coke but not from the kitchen", "bring me a coke except from the kitchen",
                             "bring me a coke, but not from the kitchen", "find someone who is not sitting in the kitchen"})
    expect_refused(detail);
  // A negation a frame holds is still read: the exception of a choice, a test, what is said.
  EXPECT_EQ(exactly("bring me a drink but not the milk"),
            json(R"([{"task":"grab","category":"drink","except":"milk"},{"task":"deliver","category":"drink","to":"me"}])")
                .dump());
  EXPECT_EQ(exactly("if jane is not in the kitchen go to the bedroom"),
            json(R"([{"task":"find_person","person":{"name":"jane","at":"kitchen"},"condition":true,)"
                 R"("otherwise":[{"task":"navigate","to":"bedroom"}]}])")
                .dump());
  EXPECT_EQ(exactly("tell robin to please not go to the kitchen"),
            json(R"([{"task":"talk","text":"robin to please not go to the kitchen","to":{"name":"robin"}}])").dump());
}

// "instead of" and "rather than" name what is not chosen: "bring me the pepsi instead of the
// coke" brought both. Said of a place, no frame holds it, and the robot asks.
TEST(Negation, WhatIsSaidInsteadIsNotChosen) {
  EXPECT_EQ(exactly("bring me the pepsi instead of the coke"),
            json(R"([{"task":"grab","object":"pepsi","except":"coke"},{"task":"deliver","object":"pepsi","to":"me"}])").dump());
  EXPECT_EQ(exactly("bring me a drink rather than the coke"),
            json(R"([{"task":"grab","category":"drink","except":"coke"},{"task":"deliver","category":"drink","to":"me"}])")
                .dump());
  expect_refused("go to the kitchen instead of the bedroom");
}

// "stop following me": the doing after "stop" or "continue" is what is stopped or let go on, not
// a task of its own (the robot stopped and then followed). Without "-ing" it is a new request.
TEST(Interruptions, TheTaskStoppedIsNotStarted) {
  EXPECT_EQ(exactly("stop following me"), json(R"([{"task":"stop"}])").dump());
  EXPECT_EQ(exactly("please stop bringing me the coke"), json(R"([{"task":"stop"}])").dump());
  EXPECT_EQ(exactly("continue following me"), json(R"([{"task":"continue"}])").dump());
  EXPECT_EQ(exactly("stop go to the kitchen"), json(R"([{"task":"stop"},{"task":"navigate","to":"kitchen"}])").dump());
  EXPECT_EQ(exactly("stop and go to the kitchen"), json(R"([{"task":"stop"},{"task":"navigate","to":"kitchen"}])").dump());
}

TEST(Conditions, TheTestCarriesConditionAndTheAlternative) {
  EXPECT_EQ(
      exactly("if Axel is at the entrance, greet him, otherwise go to the kitchen"),
      json(R"([{"task":"find_person","person":{"name":"axel","at":"entrance"},"condition":true,)"
           R"("otherwise":[{"task":"navigate","to":"kitchen"}]},{"task":"greet","person":{"name":"axel"}}])")
          .dump());
  EXPECT_EQ(mismatch(incheon(), "if there is a sponge at the sink, bring it to me",
                     R"([{"task":"find_object","object":"sponge","at":"sink","condition":true},)"
                     R"({"task":"grab","object":"sponge"},{"task":"deliver","object":"sponge","to":"me"}])"),
            "");
}

// Speech has no commas: what to do after a condition starts at the verb after the name the
// condition ends on (found by eval listen: the consequent was dropped, the robot only looked).
TEST(Conditions, WhatToDoAfterAConditionNeedsNoComma) {
  for (const std::string text : {"if jane is in the kitchen, tell her the time", "if jane is in the kitchen tell her the time",
                                 "if jane is in the kitchen could you tell her the time"})
    EXPECT_EQ(exactly(text),
              json(R"([{"task":"find_person","person":{"name":"jane","at":"kitchen"},"condition":true},)"
                   R"({"task":"talk","topic":"time","to":{"name":"jane"}}])")
                  .dump())
        << text;
  EXPECT_EQ(exactly("if the cornflakes are on the shelf put them on the dinner table"),
            json(R"([{"task":"find_object","object":"cornflakes","at":"shelf","condition":true},)"
                 R"({"task":"grab","object":"cornflakes"},{"task":"place","object":"cornflakes","on":"dinner table"}])")
                .dump());
  // Without its comma, a condition said of what someone does reads as it does with it.
  EXPECT_EQ(exactly("if jane is waiting in the kitchen greet her"), exactly("if jane is waiting in the kitchen, greet her"));
  EXPECT_EQ(exactly("if someone is waving in the kitchen greet them"),
            exactly("if someone is waving in the kitchen, greet them"));
}

// A test with nothing to do when it holds is half a command: asked about, never only looked for
// (heard by eval listen: "if the milk it the refrigerator" was a search with nothing after it).
TEST(Conditions, ATestWithNothingToDoWhenItHoldsIsAskedAbout) {
  for (const char* text : {"if the milk is in the refrigerator", "if jane is in the kitchen",
                           "please dont give jane the soju if theres a milk"}) {
    auto result = incheon().parse(text);
    EXPECT_FALSE(result.ok) << text << " -> " << steps(result).dump();
    EXPECT_EQ(result.question, "What should I do if so?") << text;
  }
  // A test whose alternative is what to do, and one followed by what to do, are whole.
  EXPECT_TRUE(incheon().parse("if you cannot find the cup bring me a spoon").ok);
  EXPECT_TRUE(incheon().parse("if jane is in the kitchen greet her").ok);
}

// A grab verb said of a place is going there; a verb of handing over said of nothing to hand is
// asked about (heard by eval listen: "whats hand me all to the cabinet" was a drive).
TEST(Refusals, HandingOverNothingIsAskedNotDriven) {
  EXPECT_EQ(exactly("get to the kitchen"), json(R"([{"task":"navigate","to":"kitchen"}])").dump());
  expect_refused("hand me to the cabinet");
  expect_refused("whats hand me all to the cabinet");
}

// A verb that heads no step would leave out a task asked for: the steps of the other words are
// not what was asked.
TEST(Refusals, AVerbNoStepStandsForIsAskedAbout) {
  for (const char* text : {"can you to release where the toothpaste is", "head to the kitchen with find a cup",
                           "how many people in guiding living room", "tail the waving person in the kitchen with find a"}) {
    auto result = incheon().parse(text);
    EXPECT_FALSE(result.ok) << text << " -> " << steps(result).dump();
    ASSERT_EQ(result.unused_verbs.size(), 1U) << text;
    EXPECT_EQ(result.question, "I did not understand the part with '" + result.unused_verbs.front() + "'. What should I do?");
  }
  EXPECT_EQ(incheon().parse("can you to release where the toothpaste is").unused_verbs, std::vector<std::string>{"release"});
  // Verbs that head steps, are what to say, are what was said no to, say how a wait ends, or are
  // what a verb of wanting wants are used.
  for (const char* text : {"go and find the cup", "tell jane to go to the kitchen", "tell jane to follow you",
                           "dont go to the kitchen", "bring me the coke and then follow jane", "wait for jane to come",
                           "i would like to get a coke", "id like to get a coke"}) {
    auto result = incheon().parse(text);
    EXPECT_TRUE(result.ok) << text << ": " << result.error;
    EXPECT_TRUE(result.unused_verbs.empty()) << text;
  }
}

// "go to the bedroom to look for jane": what the first task is for is a task of its own.
TEST(Order, AVerbAfterToIsATaskOfItsOwn) {
  EXPECT_EQ(exactly("please go to the bedroom to look for jane"),
            json(R"([{"task":"navigate","to":"bedroom"},{"task":"find_person","person":{"name":"jane"}}])").dump());
  EXPECT_EQ(exactly("could you go to the kitchen to grab me a coke"),
            json(R"([{"task":"navigate","to":"kitchen"},{"task":"grab","object":"coke"},)"
                 R"({"task":"deliver","object":"coke","to":"me"}])").dump());
  EXPECT_EQ(exactly("take the cup to the kitchen"),
            json(R"([{"task":"grab","object":"cup"},{"task":"deliver","object":"cup","to":"kitchen"}])").dump());
  // Not in what is said no to, nor right after the verb, nor after a verb of saying.
  EXPECT_EQ(exactly("dont go to the kitchen to get the coke"), "[]");
  EXPECT_EQ(exactly("id like to get a coke"),
            json(R"([{"task":"grab","object":"coke"},{"task":"deliver","object":"coke","to":"me"}])").dump());
  EXPECT_EQ(exactly("tell jane to follow you"),
            json(R"([{"task":"talk","text":"jane to follow you","to":{"name":"jane"}}])").dump());
}

// A name no step holds was dropped, and the steps rest on the other words alone: "take jane to
// the kitchen and the coke to the bedroom" took the coke to Jane. The robot asks instead.
TEST(Refusals, ANameNoStepHoldsIsAskedAbout) {
  auto result = incheon().parse("take jane to the kitchen and the coke to the bedroom");
  EXPECT_FALSE(result.ok) << steps(result).dump();
  EXPECT_EQ(result.question, "I did not understand what 'kitchen' is for. What should I do?");
  // What is asked about is held too: "go meet name of the person at the entrance" (heard for
  // "tell me the name of ...") went to find the person.
  for (const char* dropped : {"go to the kitchen and the bedroom", "bring the coke to jane or robin",
                              "go meet name of the person at the entrance"})
    expect_refused(dropped);
  // Names said no to, said in a message, or said of where a thing lies are held by nothing, rightly.
  EXPECT_EQ(exactly("dont bring me the coke bring me the pepsi"),
            json(R"([{"task":"grab","object":"pepsi"},{"task":"deliver","object":"pepsi","to":"me"}])").dump());
  EXPECT_EQ(exactly("put the blue shirt that's lying on the bed on the laundry table"),
            json(R"([{"task":"grab","object":"blue shirt","from":"bed"},{"task":"place","object":"blue shirt","on":"laundry table"}])")
                .dump());
}

// An object noun or "it" where no step is about a thing stands for lost words: "how many people item
// living room" was heard for "how many people are lying in the living room" and counted everyone.
TEST(Refusals, AnObjectNounNoStepIsAboutIsAskedAbout) {
  auto lost = incheon().parse("how many people item living room");
  EXPECT_FALSE(lost.ok) << steps(lost).dump();
  EXPECT_EQ(lost.question, "I did not understand what 'item' is for. What should I do?");
  expect_refused("follow me item");
  // So does "it" where no step is about a thing.
  expect_refused("tail the waving person in the laundry whats on it is");
  expect_refused("follow me what is on it");
  // An object noun that a step is about, or that a message or topic holds, is no lost word.
  for (const char* held : {"how many items are on the shelf", "tell me something about yourself", "find something to drink",
                           "tell me what the biggest object on the shelf is", "grab the coke and bring it to me",
                           "tell me what time it is", "stop it", "go on with it"}) {
    auto result = incheon().parse(held);
    EXPECT_TRUE(result.ok) << held << ": " << result.error;
  }
}

// A question said of a person with no verb does not say to tell them: "if someone is sitting on
// the sofa, tell them what day it is tomorrow" was heard as "someone is sitting on the sofa to him
// what day is tomorrow", and the robot told them unasked, whatever the condition.
TEST(Refusals, AQuestionSaidOfAPersonWithNoVerbIsAskedAbout) {
  auto heard = incheon().parse("someone is sitting on the sofa to him what day is tomorrow");
  EXPECT_FALSE(heard.ok) << steps(heard).dump();
  EXPECT_EQ(heard.question, "What should I do?");
  expect_refused("jane is in the kitchen what time is it");
  expect_refused("the person sitting on the sofa what day is tomorrow");
  // A verb of saying, or no person at all, says who is told.
  EXPECT_EQ(exactly("tell jane what day is tomorrow"),
            json(R"([{"task":"talk","topic":"date_tomorrow","to":{"name":"jane"}}])").dump());
  EXPECT_EQ(exactly("what day is tomorrow"), json(R"([{"task":"talk","topic":"date_tomorrow"}])").dump());
}

// A frame holds one exception, and one thing once: "any fruit except the lemon and the apple"
// brought the apple; "a coke and a pepsi, no, just the coke" brought two cokes.
TEST(Refusals, TwoExceptionsOrOneThingTwiceAreAskedAbout) {
  auto two = incheon().parse("bring me any fruit except the lemon and the apple");
  EXPECT_FALSE(two.ok) << steps(two).dump();
  EXPECT_EQ(two.question, "I cannot do the part with 'except the lemon and the apple'. What should I do?");
  auto twice = incheon().parse("bring me a coke and a pepsi, no, just the coke");
  EXPECT_FALSE(twice.ok) << steps(twice).dump();
  EXPECT_EQ(twice.question, "Which one do you mean by 'coke'?");
  EXPECT_EQ(exactly("bring me any fruit except the lemon and then follow me"),
            json(R"([{"task":"grab","category":"fruit","except":"lemon"},{"task":"deliver","category":"fruit","to":"me"},)"
                 R"({"task":"follow","person":"me"}])")
                .dump());
}

// A person with no name, no look and no place is anyone anywhere: heard for "greet the man beside
// Robin", "meet man that find robin" went looking for anyone. After a trip it is anyone there.
TEST(Refusals, APersonSaidOfNothingIsAskedAbout) {
  for (const char* anyone : {"meet man that find robin", "greet the person", "guide the person to the kitchen"})
    expect_refused(anyone);
  EXPECT_EQ(exactly("go to the kitchen and find a person"),
            json(R"([{"task":"navigate","to":"kitchen"},{"task":"find_person","person":{}}])").dump());
  EXPECT_EQ(exactly("find a person in the kitchen"), json(R"([{"task":"find_person","person":{"at":"kitchen"}}])").dump());
}

// Heard for other words, each of these was acted on: a question with no answer ("what is move
// over the person at the sink" went to the sink), a command starting with a doing ("following
// the person ..." for "how many persons ..."), one object taken twice ("give a grey shirt on the
// washing machine and give it to me" fetched it twice).
TEST(Refusals, AQuestionUnansweredADoingOrOneObjectTakenTwiceIsAskedAbout) {
  for (const char* heard : {"what is move over the person at the sink",
                            "following the person pointing to the left in the living room",
                            "could you give a grey shirt on the washing machine and give it to me"})
    expect_refused(heard);
  EXPECT_EQ(exactly("what is the pose of the person at the sink"),
            json(R"([{"task":"tell_info","info":"pose","about":{"at":"sink"},"to":"me"}])").dump());
  EXPECT_EQ(exactly("bring me a coke from the sofa"),
            json(R"([{"task":"grab","object":"coke","from":"sofa"},{"task":"deliver","object":"coke","to":"me"}])").dump())
      << "'bring' is no doing";
  EXPECT_EQ(exactly("bring me a drink and then bring jane a drink"),
            json(R"([{"task":"grab","category":"drink"},{"task":"deliver","category":"drink","to":"me"},)"
                 R"({"task":"grab","category":"drink"},{"task":"deliver","category":"drink","to":{"name":"jane"}}])")
                .dump());
}

// What the checks above must not ask about: a person "them" found by place, a place said of the
// place before it, an object taken again to go elsewhere, "any of", "a minute and half".
TEST(Refusals, WhatTheChecksOfDroppedWordsLeaveAlone) {
  EXPECT_EQ(exactly("find the person in the kitchen and follow them"),
            json(R"([{"task":"find_person","person":{"at":"kitchen"}},{"task":"follow","person":{}}])").dump());
  EXPECT_EQ(exactly("go to the shelf in the kitchen"), json(R"([{"task":"navigate","to":"shelf"}])").dump());
  EXPECT_EQ(exactly("bring me the coke from the shelf next to the sink"),
            json(R"([{"task":"grab","object":"coke","from":"shelf"},{"task":"deliver","object":"coke","to":"me"}])").dump());
  for (const char* again : {"take the coke to the kitchen and then bring it back to me", "bring me a coke and bring jane a coke",
                            "bring me any of the apples", "wait for a minute and half",
                            "tell me how many people in the kitchen are wearing yellow jackets"})
    EXPECT_TRUE(incheon().parse(again).ok) << again;
  // And what they still catch: a second exception, a place an interruption drops, the operator
  // dropped ("bring a drink to jane and a drink to me" took both to Jane).
  for (const char* dropped : {"bring me any fruit but not the lemon and not the apple", "continue to the kitchen",
                              "stop at the entrance", "bring a drink to jane and a drink to me"})
    expect_refused(dropped);
}

// A thing found by the thing beside it has no frame: "bring me the coke next to the pepsi"
// brought both. "both the coke and the pepsi" is one of each (it was two cokes and a pepsi), and
// "a couple of minutes" two minutes (it was one).
TEST(Refusals, AThingBesideAThingIsAskedAboutAndBothCountsTwoThings) {
  auto beside = incheon().parse("bring me the coke next to the pepsi");
  EXPECT_FALSE(beside.ok) << steps(beside).dump();
  EXPECT_EQ(beside.question, "Where do you mean?");
  EXPECT_EQ(exactly("bring me both the coke and the pepsi"),
            json(R"([{"task":"grab","object":"coke"},{"task":"deliver","object":"coke","to":"me"},)"
                 R"({"task":"grab","object":"pepsi"},{"task":"deliver","object":"pepsi","to":"me"}])")
                .dump());
  EXPECT_EQ(exactly("bring me both cups"),
            json(R"([{"task":"grab","object":"cup","quantity":2},{"task":"deliver","object":"cup","quantity":2,"to":"me"}])").dump());
  EXPECT_EQ(exactly("wait for a couple of minutes"), json(R"([{"task":"wait","seconds":120}])").dump());
}

TEST(Refusals, UnknownThingsPlacesAndTasksAreAskedBack) {
  expect_refused("bring me the remote control");    // an object the world does not have
  expect_refused("take the cup from the balcony");  // a place it does not have, in the from slot
  expect_refused("bring me a pepsi and a pizza");   // one known, one not: not half of it
  expect_refused("wash the dishes");                // no skill washes
  expect_refused("switch off the lights");
  expect_refused("greet the man beside Robin");  // people are not found by other people
  expect_refused("give it to Jane");             // "it" refers to nothing
  expect_refused("guide them to the exit");      // "them" refers to no one
  expect_refused("follow them in the kitchen");  // where "them" are does not say who
  expect_refused("tell me the kitchen");         // a name alone is no message
  expect_refused("state in the kitchen");
  expect_refused("hand me a fork and say at them");
  EXPECT_EQ(exactly("say the kitchen is clean"), json(R"([{"task":"talk","text":"the kitchen is clean"}])").dump());
  expect_refused("put them in the dishwasher");
  expect_refused("bring me a purple");         // a colour alone is no thing and no one's clothes
  expect_refused("recharge yourself");         // an unknown word where the verb must be
  expect_refused("take the knife from the kitchen drawer");  // "kitchen" + an unknown word is no place
}

// place_tasks in the language file: a task said of no place (open_door, said of one place or
// of none, is tested in its own folder: src/task_types/open_door/tests/language_test.cpp).
TEST(PlaceTasks, WaveIsSaidOfNoPlaceAndWavingToSomeoneIsAGreeting) {
  EXPECT_EQ(exactly("robot, wave your hand"), json(R"([{"task":"wave"}])").dump());
  EXPECT_EQ(exactly("wave to jane"), json(R"([{"task":"greet","person":{"name":"jane"}}])").dump());
}

TEST(Restrictive, ARoomBeforeALocationNamesTheLocation) {
  EXPECT_EQ(exactly("take the knife from the kitchen shelf"), json(R"([{"task":"grab","object":"knife","from":"shelf"}])").dump());
}

TEST(Refusals, UnknownWordsOutsideSlotsDoNotRefuse) {
  auto result = incheon().parse("um, bring me the coke tonight");
  EXPECT_TRUE(result.ok) << result.error;
}

TEST(MisheardNames, VerbFormsAreNotTakenForNames) {
  // "gone" is a form of "go", not a misheard "gown" or name.
  auto result = incheon().parse("grab the coke after you have gone to the kitchen");
  ASSERT_TRUE(result.ok) << result.error;
  for (const auto& correction : result.corrections) EXPECT_NE(correction.heard, "gone");
}

TEST(VersionOne, EverythingRefusedBeforeIsStillRefused) {
  for (const char* text : {"bring me something", "go to", "", "follow", "put the cup", "count the"})
    EXPECT_FALSE(incheon().parse(text).ok) << text;
}

}  // namespace
}  // namespace errand::language::testing

namespace errand::language::testing {
namespace {

// errand's own everyday requests (data/corpora/everyday-extra.jsonl, phrasings not in the shared
// dev corpus): every line right, and above all none acted on a wrong understanding.
TEST(EverydayCorpus, EveryOwnRequestIsRightAndNoneActsWrong) {
  std::ifstream in(corpora() / "everyday-extra.jsonl");
  ASSERT_TRUE(in.good());
  std::size_t total = 0, refusals = 0;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto record = nlohmann::json::parse(line);
    ++total;
    auto result = incheon().parse(record["text"].get<std::string>());
    std::string why;
    if (!record["ok"].get<bool>()) {
      ++refusals;
      EXPECT_FALSE(result.ok) << record["id"] << " acted on a wrong understanding: " << record["text"]
                              << " -> " << steps(result).dump();
      EXPECT_FALSE(result.question.empty()) << record["id"];
      continue;
    }
    EXPECT_TRUE(result.ok && json_matches(record["expected"], steps(result), &why))
        << record["id"] << " " << record["text"] << "\n  got " << steps(result).dump() << "\n  " << why
        << result.error;
  }
  EXPECT_GE(total, 40u);
  EXPECT_GE(refusals, 8u);
}

}  // namespace
}  // namespace errand::language::testing
