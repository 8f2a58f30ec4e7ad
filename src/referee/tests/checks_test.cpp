// Each check of the referee says "yes" to the right outcome and "no" to the wrong ones: the
// wrong object, the wrong person, the wrong place, the wrong count, said to the wrong person
// or to nobody, nothing done. The records are made by hand on the simulator's test home.
#include "errand/referee/checks.hpp"

#include <gtest/gtest.h>

#include "errand/referee/referee.hpp"
#include "referee_testing.hpp"

namespace errand::referee {
namespace {

using testing::Fixture;

TEST_F(Fixture, NavigateIsDoneOnlyWhereTheRobotReallyStood) {
  auto inside_bedroom = check(CheckKind::reached_place);
  inside_bedroom.place_id = "bedroom";
  EXPECT_FALSE(judge_check(inside_bedroom, record, 0.0).done) << "nothing done";
  run("navigate", {3.0, 6.0, 0.0});
  EXPECT_TRUE(judge_check(inside_bedroom, record, 0.0).done);
  auto living_room = inside_bedroom;
  living_room.place_id = "living_room";
  EXPECT_FALSE(judge_check(living_room, record, 0.0).done) << "the wrong room";
  auto at_cabinet = check(CheckKind::reached_place);
  at_cabinet.place_id = "cabinet";
  EXPECT_FALSE(judge_check(at_cabinet, record, 0.0).done) << "far from the location";
  run("navigate", {8.5, 1.5, 0.0});
  EXPECT_TRUE(judge_check(at_cabinet, record, 0.0).done);
  EXPECT_FALSE(judge_check(inside_bedroom, record, 100.0).done)
      << "only what happened after the frames before counts";
}

TEST_F(Fixture, FindObjectNeedsTheRightObjectReallyThere) {
  auto coke_on_table = check(CheckKind::object_found);
  coke_on_table.object_name = "coke";
  coke_on_table.place_id = "table";
  run("find_object", {2.5, 1.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_FALSE(judge_check(coke_on_table, record, 0.0).done) << "the wrong object";
  run("find_object", {2.5, 1.5, 0.0}).results = {{"object_id", "phantom_1"}};
  EXPECT_FALSE(judge_check(coke_on_table, record, 0.0).done) << "something that is not there";
  run("find_object", {2.5, 1.5, 0.0}, false).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(coke_on_table, record, 0.0).done) << "a run that failed reports nothing";
  auto coke_on_cabinet = coke_on_table;
  coke_on_cabinet.place_id = "cabinet";
  run("find_object", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_TRUE(judge_check(coke_on_table, record, 0.0).done);
  EXPECT_FALSE(judge_check(coke_on_cabinet, record, 0.0).done) << "the right object at the wrong place";
  auto a_drink = check(CheckKind::object_found);
  a_drink.object_category = "drink";
  EXPECT_TRUE(judge_check(a_drink, record, 0.0).done);
  auto a_cleaning_supply = check(CheckKind::object_found);
  a_cleaning_supply.object_category = "cleaning_supply";
  EXPECT_FALSE(judge_check(a_cleaning_supply, record, 0.0).done) << "the wrong category";
}

TEST_F(Fixture, DeliverNeedsTheRightPersonToHoldTheRightObject) {
  auto coke_to_jane = check(CheckKind::object_with_person);
  coke_to_jane.object_id = "coke";
  coke_to_jane.object_name = "coke";
  coke_to_jane.person.id = "jane";
  EXPECT_FALSE(judge_check(coke_to_jane, record, 0.0).done) << "nothing done";
  holders["coke"] = "robot";
  EXPECT_FALSE(judge_check(coke_to_jane, record, 0.0).done) << "still in the robot's hand";
  holders["coke"] = "bob";
  EXPECT_FALSE(judge_check(coke_to_jane, record, 0.0).done) << "the wrong person";
  holders.clear();
  holders["milk"] = "jane";
  EXPECT_FALSE(judge_check(coke_to_jane, record, 0.0).done) << "the wrong object";
  holders["coke"] = "jane";
  EXPECT_TRUE(judge_check(coke_to_jane, record, 0.0).done);
}

TEST_F(Fixture, PlaceNeedsAnObjectTheRobotMovedAtThePlace) {
  auto sponge_on_table = check(CheckKind::object_on_place);
  sponge_on_table.object_id = "sponge";
  sponge_on_table.object_name = "sponge";
  sponge_on_table.place_id = "table";
  EXPECT_FALSE(judge_check(sponge_on_table, record, 0.0).done) << "nothing done";
  (void)after.apply(
      world::UpdateRequest().move_object("sponge", {"shelf", world::Relation::in, std::nullopt}));
  EXPECT_FALSE(judge_check(sponge_on_table, record, 0.0).done) << "the wrong place";
  auto a_drink_on_table = check(CheckKind::object_on_place);
  a_drink_on_table.object_id = "sponge";
  a_drink_on_table.object_category = "drink";
  a_drink_on_table.place_id = "table";
  EXPECT_FALSE(judge_check(a_drink_on_table, record, 0.0).done)
      << "drinks that stood there already prove nothing";
  (void)after.apply(
      world::UpdateRequest().move_object("sponge", {"table", world::Relation::on, std::nullopt}));
  EXPECT_TRUE(judge_check(sponge_on_table, record, 0.0).done);
}

TEST_F(Fixture, FindPersonNeedsTheRobotBesideAndFacingThePersonDescribed) {
  auto jane = check(CheckKind::person_met);
  jane.person.id = "jane";
  jane.person.fits = language::PersonRef{};
  jane.person.fits->name = "Jane";
  run("find_person", {3.0, 2.5, 0.0}).results = {{"person_id", "jane"}};
  EXPECT_FALSE(judge_check(jane, record, 0.0).done) << "too far away";
  run("find_person", {6.2, 2.5, 3.14}).results = {{"person_id", "jane"}};
  EXPECT_FALSE(judge_check(jane, record, 0.0).done) << "beside her but facing away";
  run("find_person", {2.0, 5.2, 1.57}).results = {{"person_id", "bob"}};
  EXPECT_FALSE(judge_check(jane, record, 0.0).done) << "the wrong person";
  run("find_person", {6.2, 2.5, 0.0}).results = {{"person_id", "jane"}};
  EXPECT_TRUE(judge_check(jane, record, 0.0).done);
}

TEST_F(Fixture, SpokenChecksNeedTheTrueContentSaidToThePersonMeant) {
  auto count_to_me = check(CheckKind::said_to);
  count_to_me.phrases = {"there are 2"};
  count_to_me.person.id = "operator";
  EXPECT_FALSE(judge_check(count_to_me, record, 0.0).done) << "nothing said";
  say("There are 3 drinks on the table.", "operator");
  EXPECT_FALSE(judge_check(count_to_me, record, 0.0).done) << "the wrong count";
  say("There are 2 drinks on the table.", "");
  EXPECT_FALSE(judge_check(count_to_me, record, 0.0).done) << "said to nobody";
  say("There are 2 drinks on the table.", "jane");
  EXPECT_FALSE(judge_check(count_to_me, record, 0.0).done) << "said to the wrong person";
  say("There are 2 drinks on the table.", "operator");
  EXPECT_TRUE(judge_check(count_to_me, record, 0.0).done);
  EXPECT_FALSE(judge_check(count_to_me, record, 60.0).done) << "said before the frames it follows";
  auto time_to_jane = check(CheckKind::said_to);
  time_to_jane.person.id = "jane";
  time_to_jane.phrases_at = [](double time) {
    return std::vector<std::string>{time < 60.0 ? "10 00" : "10 01"};
  };
  say("It is 10:00.", "jane", 70.0);
  EXPECT_FALSE(judge_check(time_to_jane, record, 0.0).done) << "a time that was not true when it was said";
  say("It is 10:01.", "jane", 75.0);
  EXPECT_TRUE(judge_check(time_to_jane, record, 0.0).done);
}

// "What is on the table?": every thing there named, nothing from elsewhere, to the one who asked.
TEST_F(Fixture, AListSaidNeedsEveryThingThereAndNothingElse) {
  auto contents = check(CheckKind::said_to);
  contents.all_phrases = {"coke", "milk"};
  contents.wrong_phrases = {"sponge"};
  contents.person.id = "operator";
  say("On the table I see a coke.", "operator", 10.0);
  EXPECT_FALSE(judge_check(contents, record, 0.0).done) << "the milk left out";
  say("On the table I see a coke, a milk and a sponge.", "operator", 20.0);
  auto extra = judge_check(contents, record, 0.0);
  EXPECT_FALSE(extra.done) << "the sponge is in the living room";
  EXPECT_NE(extra.failure.find("sponge"), std::string::npos) << extra.failure;
  say("On the table I see a coke and a milk.", "jane", 30.0);
  EXPECT_FALSE(judge_check(contents, record, 0.0).done) << "told the wrong person";
  say("On the table I see a milk and a coke.", "operator", 40.0);
  EXPECT_TRUE(judge_check(contents, record, 0.0).done);
}

TEST_F(Fixture, GuideNeedsThePersonAtTheDestinationWithTheRobot) {
  auto bob_to_kitchen = check(CheckKind::person_taken_to);
  bob_to_kitchen.person.id = "bob";
  bob_to_kitchen.place_id = "kitchen";
  run("guide", {2.5, 2.0, 0.0});
  EXPECT_FALSE(judge_check(bob_to_kitchen, record, 0.0).done) << "Bob stayed in the bedroom";
  (void)after.apply(world::UpdateRequest().move_person("bob", {3.0, 2.0, 0.0}));
  run("guide", {8.0, 2.0, 0.0});
  EXPECT_FALSE(judge_check(bob_to_kitchen, record, 0.0).done) << "the robot left him";
  run("guide", {2.5, 2.0, 0.0});
  EXPECT_TRUE(judge_check(bob_to_kitchen, record, 0.0).done);
  auto bob_to_living_room = bob_to_kitchen;
  bob_to_living_room.place_id = "living_room";
  EXPECT_FALSE(judge_check(bob_to_living_room, record, 0.0).done) << "the wrong place";
}

TEST_F(Fixture, HearAndRecognizeNeedWhatWasReallySaidAndWhoWasReallyThere) {
  auto next_task = check(CheckKind::heard);
  next_task.heard_text = "next task";
  run("hear", record.final_pose).results = {{"heard", "next"}};
  EXPECT_FALSE(judge_check(next_task, record, 0.0).done) << "misheard";
  run("hear", record.final_pose).results = {{"heard", "next task"}};
  EXPECT_TRUE(judge_check(next_task, record, 0.0).done);
  auto recognize_jane = check(CheckKind::recognized);
  recognize_jane.person.id = "jane";
  run("recognize", record.final_pose).results = {{"person_id", "bob"}};
  EXPECT_FALSE(judge_check(recognize_jane, record, 0.0).done) << "the wrong person";
  run("recognize", record.final_pose).results = {{"person_id", "jane"}};
  EXPECT_TRUE(judge_check(recognize_jane, record, 0.0).done);
}

// A GPSR test gives three commands at once and the robot may interleave them: each command's
// checks hold in its own order, but the second command may be done before the first.
TEST_F(Fixture, CommandsGivenAtOnceAreEachJudgedInTheirOwnOrder) {
  Scenario scenario;
  auto to_cabinet = check(CheckKind::reached_place);
  to_cabinet.place_id = "cabinet";
  to_cabinet.frame = 0;
  auto to_bedroom = check(CheckKind::reached_place);
  to_bedroom.place_id = "bedroom";
  to_bedroom.frame = 1;
  scenario.checks = {to_cabinet, to_bedroom};
  std::vector<language::Frame> frames(2);
  frames[0].task = frames[1].task = "navigate";
  run("navigate", {3.0, 6.0, 0.0});  // the bedroom first
  run("navigate", {8.5, 1.5, 0.0});  // then the cabinet
  auto as_one_command = judge(scenario, frames, frames, record);
  EXPECT_FALSE(as_one_command.solved) << "one command: the bedroom had to come after the cabinet";
  auto as_two_commands = judge(scenario, frames, frames, record, {}, {0, 1});
  EXPECT_TRUE(as_two_commands.solved) << as_two_commands.reason;
  EXPECT_DOUBLE_EQ(as_two_commands.share_done(), 1.0);
}

// A failure is blamed on a closed door only while the door stayed shut: one the robot opened
// (or had opened) explains nothing, and the next cause is named.
TEST_F(Fixture, AClosedDoorIsBlamedOnlyWhenItStayedShut) {
  Scenario scenario;
  auto to_cabinet = check(CheckKind::reached_place);
  to_cabinet.place_id = "cabinet";
  scenario.checks = {to_cabinet};
  std::vector<language::Frame> frames(1);
  frames[0].task = "navigate";
  run("navigate", {3.0, 6.0, 0.0});  // the bedroom: the wrong place
  record.faults = {{1.0, "door_in_the_way", "door_kl"}};
  auto shut = judge(scenario, frames, frames, record);
  EXPECT_FALSE(shut.solved);
  EXPECT_EQ(shut.cause, "fault: door_in_the_way");
  record.faults.push_back({9.0, "door_opened", "door_kl"});
  auto opened = judge(scenario, frames, frames, record);
  EXPECT_FALSE(opened.solved);
  EXPECT_EQ(opened.cause, "check: navigate") << "the door was opened: the robot went to the wrong place";
  record.faults = {{1.0, "door_in_the_way", "door_kl"}, {9.0, "door_opened", "door_kb"}};
  EXPECT_EQ(judge(scenario, frames, frames, record).cause, "fault: door_in_the_way") << "another door was opened";
  record.faults = {{1.0, "door_in_the_way", "door_kl"}, {40.0, "door_closed", "door_kl"}};
  EXPECT_EQ(judge(scenario, frames, frames, record).cause, "fault: door_closed") << "locked, and nobody came";
}

// "The heaviest drink on the table, but not the milk": on the table stand a coke (0.35 kg) and
// milk (1.05 kg).
TEST_F(Fixture, APickOrAnExceptionNeedsTheRightOneOfThoseThere) {
  auto heaviest = check(CheckKind::object_taken);
  heaviest.object_category = "drink";
  heaviest.place_id = "table";
  heaviest.pick = "heaviest";
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(heaviest, record, 0.0).done) << "a drink, but not the heaviest";
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_TRUE(judge_check(heaviest, record, 0.0).done);
  auto not_milk = heaviest;
  not_milk.pick.clear();
  not_milk.except = "milk";
  record.skills.clear();
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_FALSE(judge_check(not_milk, record, 0.0).done) << "the one it was told to leave";
  auto heaviest_but_milk = not_milk;
  heaviest_but_milk.pick = "heaviest";
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_TRUE(judge_check(heaviest_but_milk, record, 0.0).done) << "the heaviest of what may be taken";
}

// "Find the heaviest drink on the table, but not the milk": the same choice when only looking.
TEST_F(Fixture, AFindWithAPickOrAnExceptionNeedsTheRightOneReported) {
  auto heaviest = check(CheckKind::object_found);
  heaviest.object_category = "drink";
  heaviest.place_id = "table";
  heaviest.pick = "heaviest";
  run("find_object", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(heaviest, record, 0.0).done) << "a drink, but not the heaviest";
  run("find_object", {1.5, 2.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_TRUE(judge_check(heaviest, record, 0.0).done);
  auto not_milk = heaviest;
  not_milk.pick.clear();
  not_milk.except = "milk";
  record.skills.clear();
  run("find_object", {1.5, 2.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_FALSE(judge_check(not_milk, record, 0.0).done) << "the one to leave out";
  run("find_object", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_TRUE(judge_check(not_milk, record, 0.0).done);
}

TEST_F(Fixture, AWaitNeedsTheTimeThePlaceAndThePersonWhoCame) {
  auto two_minutes = check(CheckKind::waited);
  two_minutes.seconds = 120;
  two_minutes.place_id = "kitchen";
  auto& short_wait = run("wait", {2.0, 2.5, 0.0});
  short_wait.ended = short_wait.started + 30;
  EXPECT_FALSE(judge_check(two_minutes, record, 0.0).done) << "too short";
  auto& elsewhere = run("wait", {3.0, 6.0, 0.0});
  elsewhere.ended = elsewhere.started + 125;
  EXPECT_FALSE(judge_check(two_minutes, record, 0.0).done) << "in the bedroom, not the kitchen";
  auto& right = run("wait", {2.0, 2.5, 0.0});
  right.ended = right.started + 121;
  EXPECT_TRUE(judge_check(two_minutes, record, 0.0).done);

  auto for_jane = check(CheckKind::waited);
  for_jane.person.id = "jane";
  record.skills.clear();
  run("wait", {2.0, 2.5, 0.0});  // Jane is still at (7, 2.5)
  EXPECT_FALSE(judge_check(for_jane, record, 0.0).done) << "she never came";
  auto& came = run("wait", {6.5, 2.5, 0.0});
  came.people = {{"jane", {7.0, 2.5, 0.0}}};
  EXPECT_TRUE(judge_check(for_jane, record, 0.0).done);
}

// "Two apples": one taken or handed over is not two.
TEST_F(Fixture, ACountNeedsAsManyDifferentObjects) {
  auto two_drinks = check(CheckKind::object_taken);
  two_drinks.object_category = "drink";
  two_drinks.place_id = "table";
  two_drinks.count = 2;
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(two_drinks, record, 0.0).done) << "one of two";
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(two_drinks, record, 0.0).done) << "the same one twice";
  run("grab", {1.5, 2.5, 0.0}).results = {{"object_id", "milk"}};
  EXPECT_TRUE(judge_check(two_drinks, record, 0.0).done);

  auto handed = check(CheckKind::object_with_person);
  handed.object_category = "drink";
  handed.person.id = "jane";
  handed.count = 2;
  holders["coke"] = "jane";
  EXPECT_FALSE(judge_check(handed, record, 0.0).done) << "one of two handed over";
  holders["milk"] = "jane";
  EXPECT_TRUE(judge_check(handed, record, 0.0).done);
}

// A check reads the runs of the skills whose type shows what it asks (the evidence each type's
// set-up declares): a search that saw the coke did not take it, a count of one coke is no
// search for it, a follow is no guide, and a skill of no known type shows nothing.
TEST_F(Fixture, OnlyARunOfTheRightKindIsEvidence) {
  auto coke_taken = check(CheckKind::object_taken);
  coke_taken.object_name = "coke";
  coke_taken.place_id = "table";
  run("find_object", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  run("polish", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(coke_taken, record, 0.0).done) << "seen, not taken";
  run("grab", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_TRUE(judge_check(coke_taken, record, 0.0).done);

  record.skills.clear();
  auto coke_found = check(CheckKind::object_found);
  coke_found.object_name = "coke";
  coke_found.place_id = "table";
  run("count", {2.5, 1.5, 0.0}).results = {{"count", "1"}, {"id", "coke"}, {"object_id", "coke"}};
  run("polish", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(coke_found, record, 0.0).done) << "a count is no search for one thing";
  run("grab", {2.5, 1.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_TRUE(judge_check(coke_found, record, 0.0).done) << "a grab reports what it took";

  record.skills.clear();
  auto two_drinks_found = check(CheckKind::object_found);
  two_drinks_found.object_category = "drink";
  two_drinks_found.place_id = "table";
  two_drinks_found.count = 2;
  run("polish", {2.5, 1.5, 0.0}).results = {{"id", "coke"}, {"id", "milk"}};
  EXPECT_FALSE(judge_check(two_drinks_found, record, 0.0).done) << "no count";
  run("count", {2.5, 1.5, 0.0}).results = {{"count", "2"}, {"id", "coke"}, {"id", "milk"}};
  EXPECT_TRUE(judge_check(two_drinks_found, record, 0.0).done) << "a count reports every one it counted";
}

TEST_F(Fixture, WhatHoldsBeforeTheRunIsFound) {
  auto coke_on_table = check(CheckKind::object_on_place);
  coke_on_table.object_id = "coke";
  coke_on_table.place_id = "table";
  EXPECT_TRUE(holds_before_the_run(coke_on_table, before, {3.5, 2.5, 0.0}, 1.2));
  coke_on_table.place_id = "cabinet";
  EXPECT_FALSE(holds_before_the_run(coke_on_table, before, {3.5, 2.5, 0.0}, 1.2));
  auto kitchen = check(CheckKind::reached_place);
  kitchen.place_id = "kitchen";
  EXPECT_TRUE(holds_before_the_run(kitchen, before, {3.5, 2.5, 0.0}, 1.2));
  EXPECT_FALSE(holds_before_the_run(kitchen, before, {7.5, 2.5, 0.0}, 1.2));
}

TEST_F(Fixture, FindingSeveralNeedsThatManyDifferentOnesReallyThere) {
  auto drinks = check(CheckKind::object_found);
  drinks.object_category = "drink";
  drinks.place_id = "table";
  drinks.count = 2;
  run("count", {3.5, 2.5, 0.0}).results = {{"count", "1"}, {"id", "coke"}};
  EXPECT_FALSE(judge_check(drinks, record, 0.0).done) << "one of two";
  run("find_object", {3.5, 2.5, 0.0}).results = {{"object_id", "coke"}};
  EXPECT_FALSE(judge_check(drinks, record, 0.0).done) << "the same one again";
  run("count", {3.5, 2.5, 0.0}).results = {{"count", "2"}, {"id", "sponge"}, {"id", "ghost"}};
  EXPECT_FALSE(judge_check(drinks, record, 0.0).done) << "no drink, and nothing that is there";
  run("count", {3.5, 2.5, 0.0}).results = {{"count", "2"}, {"id", "coke"}, {"id", "milk"}};
  EXPECT_TRUE(judge_check(drinks, record, 0.0).done);
  EXPECT_FALSE(judge_check(drinks, record, 100.0).done) << "before the frame's turn";
}

}  // namespace
}  // namespace errand::referee
