// The 2026 GPSR score sheet: full marks, and every way of losing points, including saying no to
// a bonus that was not earned.
#include "errand/gpsr/score_sheet.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace errand::gpsr {
namespace {

CommandOutcome perfect() {
  CommandOutcome command;
  command.understood = true;
  command.plan_shown = true;
  command.share_solved = 1.0;
  return command;
}

TestOutcome perfect_interleaved() {
  TestOutcome test;
  test.delivery = Delivery::consecutive;
  test.commands = {perfect(), perfect(), perfect()};
  test.interleaved = true;
  test.interleaved_time = 200.0;
  test.one_by_one_time = 280.0;
  return test;
}

int points(const ScoreSheet& sheet, const std::string& item, int command = 0) {
  for (const auto& i : sheet.items)
    if (i.item == item && i.command == command) return i.points;
  ADD_FAILURE() << "no item " << item << " for command " << command;
  return -9999;
}

std::string why(const ScoreSheet& sheet, const std::string& item, int command = 0) {
  for (const auto& i : sheet.items)
    if (i.item == item && i.command == command) return i.why;
  return "(no such item)";
}

TEST(ScoreSheet, FullMarksAre1490) {
  auto sheet = score_test(perfect_interleaved());
  EXPECT_EQ(sheet.total, 1490);
  EXPECT_EQ(sheet.max_possible, 1490);
  EXPECT_EQ(max_possible(), 1490);
  for (const auto& item : sheet.items) EXPECT_EQ(item.why, "") << item.item << " " << item.command;
}

TEST(ScoreSheet, EachRephrasingCosts30OfTheUnderstandingPoints) {
  auto test = perfect_interleaved();
  test.commands[0].rephrasings = 1;
  test.commands[1].rephrasings = 2;
  test.commands[2].rephrasings = 3;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "understand", 1), 50);
  EXPECT_EQ(points(sheet, "understand", 2), 20);
  EXPECT_EQ(points(sheet, "understand", 3), 0) << "three rephrasings leave nothing, never less than nothing";
  EXPECT_NE(why(sheet, "understand", 2).find("2 rephrasings"), std::string::npos);
  EXPECT_EQ(points(sheet, "plan", 3), 100) << "rephrasings cost understanding only";
  EXPECT_EQ(sheet.total, 1490 - 30 - 60 - 80);
}

TEST(ScoreSheet, ACustomOperatorCosts20) {
  auto test = perfect_interleaved();
  test.commands[1].custom_operator = true;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "understand", 2), 60);
  EXPECT_NE(why(sheet, "understand", 2).find("custom operator"), std::string::npos);
  test.commands[1].rephrasings = 2;
  EXPECT_EQ(points(score_test(test), "understand", 2), 0) << "80 - 60 - 20";
}

TEST(ScoreSheet, BypassingSpeechCosts50PerCommand) {
  auto test = perfect_interleaved();
  for (auto& command : test.commands) command.bypassed_speech = true;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "bypass", 1), -50);
  EXPECT_EQ(points(sheet, "bypass", 3), -50);
  EXPECT_EQ(sheet.total, 1340) << "the most a text-only test can score";
  test.commands[1].bypassed_speech = false;
  EXPECT_EQ(score_test(test).total, 1390);
}

TEST(ScoreSheet, PartOfACommandScoresItsShare) {
  auto test = perfect_interleaved();
  test.commands[0].share_solved = 0.5;
  test.commands[0].why_not_solved = "the cup is not on the table";
  test.commands[2].share_solved = 2.0 / 3.0;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "solve", 1), 125);
  EXPECT_EQ(points(sheet, "solve", 3), 167);
  EXPECT_NE(why(sheet, "solve", 1).find("50% of the command done: the cup is not on the table"),
            std::string::npos);
  EXPECT_EQ(points(sheet, "interleave"), 0) << "no bonus unless every command was completed";
  EXPECT_EQ(why(sheet, "interleave"), "not every command was completed");
}

TEST(ScoreSheet, NoUnderstandingNoPlanPoints) {
  auto test = perfect_interleaved();
  test.commands[1].understood = false;
  test.commands[1].why_not_understood = "unknown object 'unicorn'";
  test.commands[1].share_solved = 0.0;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "understand", 2), 0);
  EXPECT_EQ(points(sheet, "plan", 2), 0) << "a plan for something else is no plan for this command";
  EXPECT_EQ(points(sheet, "solve", 2), 0);
  EXPECT_NE(why(sheet, "understand", 2).find("unicorn"), std::string::npos);
  EXPECT_EQ(sheet.total, 1490 - 430 - 200);
}

TEST(ScoreSheet, APlanNotShownScoresNoPlanPoints) {
  auto test = perfect_interleaved();
  test.commands[0].plan_shown = false;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "plan", 1), 0);
  EXPECT_EQ(why(sheet, "plan", 1), "no plan shown");
}

TEST(ScoreSheet, NoInterleavingBonusWhenCommandsCameOneByOne) {
  auto test = perfect_interleaved();
  test.delivery = Delivery::one_by_one;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "interleave"), 0);
  EXPECT_EQ(why(sheet, "interleave"), "the commands were given one by one");
  EXPECT_EQ(sheet.total, 1290);
}

TEST(ScoreSheet, NoInterleavingBonusWithoutInterleaving) {
  auto test = perfect_interleaved();
  test.interleaved = false;
  EXPECT_EQ(points(score_test(test), "interleave"), 0);
}

TEST(ScoreSheet, NoInterleavingBonusWhenNoTimeWasSaved) {
  auto test = perfect_interleaved();
  test.interleaved_time = 280.0;
  auto sheet = score_test(test);
  EXPECT_EQ(points(sheet, "interleave"), 0) << "as long as one by one is not meaningful";
  EXPECT_NE(why(sheet, "interleave").find("saved no time (280 s against 280 s one by one)"),
            std::string::npos);
  test.interleaved_time = 300.0;
  EXPECT_EQ(points(score_test(test), "interleave"), 0) << "longer is not meaningful either";
  test.interleaved_time = 279.0;
  EXPECT_EQ(points(score_test(test), "interleave"), 200);
}

TEST(ScoreSheet, MissingCommandsScoreNothing) {
  TestOutcome test;
  test.commands = {perfect()};
  test.interleaved = true;
  test.interleaved_time = 10;
  test.one_by_one_time = 20;
  auto sheet = score_test(test);
  EXPECT_EQ(sheet.total, 430) << "one command done, no bonus for a test of one command";
  EXPECT_EQ(why(sheet, "solve", 3), "no command");
  EXPECT_EQ(sheet.max_possible, 1490);
}

TEST(ScoreSheet, RefusesWhatItCannotScore) {
  auto test = perfect_interleaved();
  test.commands.push_back(perfect());
  EXPECT_THROW((void)score_test(test), std::invalid_argument) << "four commands";
  test = perfect_interleaved();
  test.commands[0].rephrasings = 4;
  EXPECT_THROW((void)score_test(test), std::invalid_argument) << "more rephrasings than the rules allow";
  test.commands[0].rephrasings = -1;
  EXPECT_THROW((void)score_test(test), std::invalid_argument);
  test = perfect_interleaved();
  test.commands[0].share_solved = 1.5;
  EXPECT_THROW((void)score_test(test), std::invalid_argument);
  test.commands[0].share_solved = -0.1;
  EXPECT_THROW((void)score_test(test), std::invalid_argument);
}

TEST(ScoreSheet, OtherRulesGiveOtherScores) {
  ScoreRules rules;
  rules.understand = 50;  // the sheet before the rephrasing rules
  rules.rephrasing_penalty = 0;
  auto test = perfect_interleaved();
  test.commands[0].rephrasings = 2;
  EXPECT_EQ(score_test(test, rules).total, 3 * 400 + 200);
  EXPECT_EQ(max_possible(rules), 1400);
}

}  // namespace
}  // namespace errand::gpsr
