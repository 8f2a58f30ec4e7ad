// Running plans against a scripted skill side: monitoring, every recovery, alternatives, reports.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "errand/planner/task_planner.hpp"
#include "planner_testing.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using language::PersonRef;
using namespace testing;

Frame bring_plate_to_me_1() { return Frame{.task = "grab", .object = "plate", .from = "tv stand"}; }
Frame bring_plate_to_me_2() { return Frame{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}}; }

TEST(Execution, CarriesOutACommandAndReportsIt) {
  Fixture f;
  const auto& report = f.run_frames({bring_plate_to_me_1(), bring_plate_to_me_2()});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(f.skills.started_types(), (std::vector<std::string>{"navigate", "grab", "navigate", "deliver"}));
  EXPECT_TRUE(f.skills.holding.empty());
  EXPECT_NE(report.to_text().find("I did everything you asked"), std::string::npos);
  EXPECT_NE(report.to_json().find("\"carried_out\":true"), std::string::npos);
}

TEST(Execution, LogsEveryKindOfEvent) {
  Fixture f;
  f.run_frames({bring_plate_to_me_1()});
  std::set<EventKind> kinds;
  for (const auto& event : f.planner->events()) kinds.insert(event.kind);
  EXPECT_TRUE(kinds.count(EventKind::plan));
  EXPECT_TRUE(kinds.count(EventKind::step_started));
  EXPECT_TRUE(kinds.count(EventKind::step_done));
  EXPECT_TRUE(kinds.count(EventKind::report));
  EXPECT_EQ(f.planner->events().back().kind, EventKind::report);
  for (const auto& event : f.planner->events()) {
    if (event.kind == EventKind::decision) {
      EXPECT_FALSE(event.reason.empty()) << event.message;
    }
  }
}

TEST(Execution, AStepThatDoesNotFitItsTypesDeclaredParametersIsNeverSent) {
  Fixture f;
  f.skills.declarations = {{"talk", {{"volume", tasks::ParameterType::integer, "", "how loud", true}}}};
  const auto& report = f.run_frames({Frame{.task = "talk", .text = "hello"}});
  ASSERT_EQ(report.frames.size(), 1u);
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[0].reason, "bad_request");
  EXPECT_NE(report.frames[0].message.find("needs parameter 'volume'"), std::string::npos) << report.frames[0].message;
  const auto types = f.skills.started_types();
  EXPECT_EQ(std::count(types.begin(), types.end(), "talk"), 0) << "no StartTask the skill would refuse";
}

TEST(Execution, AStepThatFitsItsTypesDeclaredParametersIsSent) {
  Fixture f;
  f.skills.declarations = {{"talk", {{"volume", tasks::ParameterType::integer, "5", "how loud", false}}}};
  const auto& report = f.run_frames({Frame{.task = "talk", .text = "hello"}});
  ASSERT_EQ(report.frames.size(), 1u);
  EXPECT_EQ(report.frames[0].outcome, Outcome::done);
}

TEST(Execution, SkipsNavigationWhenAlreadyInTheRoom) {
  Fixture f;
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "kitchen"}});
  EXPECT_TRUE(report.carried_out);
  EXPECT_TRUE(f.skills.starts().empty());
  EXPECT_TRUE(f.has_decision("already_there"));
}

TEST(Execution, RetriesATimeoutUpToTheConfiguredCountThenGoesOn) {
  Fixture f;
  f.skills.script("navigate", {fail("timeout"), fail("timeout"), fail("timeout")});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}, Frame{.task = "talk", .text = "hello"}});
  EXPECT_FALSE(report.carried_out);
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 2);
  ASSERT_EQ(report.frames.size(), 2u);
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[0].reason, "timeout");
  EXPECT_EQ(report.frames[1].outcome, Outcome::done);  // the robot goes on with the rest
}

TEST(Execution, ARetryThatSucceedsCarriesTheCommandOut) {
  Fixture f;
  f.skills.script("navigate", {fail("unreachable"), succeed()});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 1);
}

TEST(Execution, AFrozenSkillTripsTheWatchdogAndNeverHangsThePlanner) {
  Fixture f;
  f.skills.script("navigate", {freeze(), freeze(), freeze()});
  const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}, Frame{.task = "talk", .text = "hi"}});
  ASSERT_TRUE(f.planner->finished());
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[0].reason, "no_status");
  EXPECT_GE(f.skills.count<tasks::StopTask>(), 1);
  EXPECT_EQ(report.frames[1].outcome, Outcome::done);
  EXPECT_LT(report.ended, 200.0);
}

TEST(Execution, ASkillThatAnswersButMakesNoProgressIsStartedAgain) {
  // A frozen driver still says PERFORMING_TASK: the watchdog never trips. Without stall
  // detection the planner waits for the step's whole timeout; with it, it starts the step again.
  auto run = [](double stall_timeout) {
    Fixture f;
    f.config.step_timeouts["navigate"] = 200.0;
    f.config.stall_timeout = stall_timeout;
    f.skills.script("navigate", {run_until_stopped(), succeed()});
    const auto& report = f.run_frames({Frame{.task = "navigate", .to = "bedroom"}});
    EXPECT_EQ(report.frames[0].outcome, Outcome::done) << report.to_text();
    return std::pair{report.ended, f.has_decision("stalled")};
  };
  auto [ended_without, stalled_without] = run(0.0);
  EXPECT_FALSE(stalled_without);
  EXPECT_GE(ended_without, 200.0) << "without stall detection the step runs to its timeout";
  auto [ended_with, stalled_with] = run(20.0);
  EXPECT_TRUE(stalled_with);
  EXPECT_LT(ended_with, 60.0);
}

TEST(Execution, APlannerSideStepTimeoutStopsASkillThatRunsForever) {
  Fixture f;
  f.config.step_timeouts["guide"] = 30.0;
  f.config.max_retries = 0;
  f.skills.script("guide", {run_until_stopped()});
  const auto& report = f.run_frames({Frame{.task = "guide", .person = PersonRef{.me = true}, .to = "bedroom"}});
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[0].reason, "timeout");
  EXPECT_TRUE(f.skills.idle());
}

TEST(Execution, TriesTheNextCandidateWhenTheObjectIsNotThere) {
  Fixture f;
  // Not there at the first look, nor at the second: the next candidate.
  f.skills.script("grab", {fail("not_found"), fail("not_found")});
  const auto& report = f.run_frames({Frame{.task = "grab", .category = "drink"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("next_candidate"));
  auto starts = f.skills.starts();
  ASSERT_GE(starts.size(), 2u);
  EXPECT_EQ(starts.back().info.type, "grab");
  EXPECT_EQ(starts.back().info.object, "juice");
  EXPECT_EQ(starts.back().info.location, "counter");
  EXPECT_EQ(f.skills.holding, "juice");
}

// Not where the map and the knowledge base put it, and no place said: it was moved, and the robot
// looks over the surfaces of the nearest rooms; said where it is, it does not.
TEST(Execution, AThingMovedFromWhereTheMapSawItIsLookedForFurther) {
  Fixture f;  // the sponge: seen on the counter, and no usual place for cleaning supplies
  f.skills.script("grab", {fail("not_found"), fail("not_found"), succeed()});
  const auto& report = f.run_frames({Frame{.task = "grab", .object = "sponge"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  std::vector<std::string> looked;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type == "grab") looked.push_back(start.info.location);
  }
  ASSERT_EQ(looked.size(), 2u) << ::testing::PrintToString(looked);  // the second look is a RestartTask
  EXPECT_EQ(looked[0], "counter");
  EXPECT_EQ(looked[1], "cabinet") << "the other surface of the room it is in";
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 1) << "a second look where the map saw it first";
  bool looked_further = false;
  for (const auto& event : f.planner->events()) looked_further |= event.message.find("not where I expected it") != std::string::npos;
  EXPECT_TRUE(looked_further);

  Fixture said;  // said where it is: the robot does not look elsewhere
  said.skills.script("grab", {fail("not_found"), fail("not_found"), fail("not_found"), fail("not_found")});
  const auto& refused = said.run_frames({Frame{.task = "grab", .object = "sponge", .from = "counter"}});
  EXPECT_FALSE(refused.carried_out);
  for (const auto& start : said.skills.starts()) {
    if (start.info.type == "grab") {
      EXPECT_EQ(start.info.location, "counter");
    }
  }
}

// "Put both toys on the sofa", toys the map has never seen: the second is looked for first in
// the room where the first one was found.
TEST(Execution, TheSecondOfAKindIsLookedForWhereTheFirstWasFound) {
  Fixture f;
  f.skills.script("find_object", {succeed(1.0, {{"object_name", "teddy"}, {"category", "toy"}, {"location", "bed"}}),
                                  succeed(1.0, {{"object_name", "ball"}, {"category", "toy"}, {"location", "bed"}})});
  Frame grab{.task = "grab", .category = "toy"};
  Frame place{.task = "place", .category = "toy", .on = "sofa"};
  const auto& report = f.run_frames({grab, place, grab, place});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("look_where_found_before"));
  std::vector<std::string> searched;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type == "find_object") searched.push_back(start.info.location);
  }
  ASSERT_EQ(searched.size(), 2u) << ::testing::PrintToString(searched);
  EXPECT_EQ(searched[0], "kitchen") << "where the robot is, knowing no place for toys";
  EXPECT_EQ(searched[1], "bedroom") << "not the living room the robot stands in after the first";
}

TEST(Execution, FewerFoundThanAskedForIsNotFound) {
  Fixture f;
  f.skills.add_type("count");
  f.skills.script("count", {succeed(1.0, {{"count", "1"}}), succeed(1.0, {{"count", "2"}})});
  const auto& report = f.run_frames({Frame{.task = "find_object", .category = "drink", .at = "kitchen", .quantity = 2}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 1) << "one count saw only one: counted again";

  Fixture short_of;
  short_of.skills.add_type("count");
  short_of.skills.script("count", {succeed(1.0, {{"count", "1"}}), succeed(1.0, {{"count", "1"}}), succeed(1.0, {{"count", "1"}}),
                                   succeed(1.0, {{"count", "1"}})});
  const auto& failed = short_of.run_frames({Frame{.task = "find_object", .category = "drink", .at = "kitchen", .quantity = 2}});
  EXPECT_FALSE(failed.carried_out);
  EXPECT_NE(failed.to_text().find("1 of the 2"), std::string::npos) << failed.to_text();
}

TEST(Execution, WhereIsAThingNeverSeenIsAnsweredFromTheSearch) {
  Fixture f;
  f.skills.script("find_object", {succeed(1.0, {{"object_name", "teddy"}, {"category", "toy"}, {"location", "bed"}})});
  const auto& report = f.run_frames({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "location",
                                           .about_thing = language::ThingRef{.category = "toy"}}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  auto starts = f.skills.starts();
  ASSERT_FALSE(starts.empty());
  EXPECT_EQ(starts.back().info.type, "talk");
  EXPECT_EQ(starts.back().info.text, "The teddy is on the bed");
  EXPECT_TRUE(starts.back().info.person.me);
}

TEST(Execution, AWrongObjectAlsoMovesToTheNextCandidate) {
  Fixture f;
  f.skills.script("grab", {fail("wrong_object")});
  const auto& report = f.run_frames({Frame{.task = "grab", .category = "drink"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("next_candidate"));
}

// Where find_person looked, in order: each start, and each restart again where it started.
std::vector<std::string> person_looks(const Fixture& f) {
  std::vector<std::string> looks;
  for (const auto& request : f.skills.requests) {
    if (const auto* start = std::get_if<tasks::StartTask>(&request); start && start->info.type == "find_person") {
      looks.push_back(start->info.location);
    } else if (const auto* restart = std::get_if<tasks::RestartTask>(&request);
               restart && restart->type == "find_person" && !looks.empty()) {
      looks.push_back(looks.back());
    }
  }
  return looks;
}

TEST(Execution, SearchesAPersonRoomByRoomNearestFirst) {
  Fixture f;
  f.skills.script("find_person", {fail("not_found"), fail("not_found"), fail("not_found")});
  const auto& report = f.run_frames({Frame{.task = "greet", .person = PersonRef{.name = "alex", .at = "kitchen"}}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  auto searched = person_looks(f);
  // Two looks where the command said, then the other rooms nearest first.
  EXPECT_EQ(searched, (std::vector<std::string>{"kitchen", "kitchen", "living room", "bedroom"}));
  EXPECT_TRUE(f.has_decision("search_elsewhere"));
}

TEST(Execution, LooksOnceMoreWhereThePersonShouldBeBeforeSearchingElsewhere) {
  Fixture f;
  f.skills.script("find_person", {fail("not_found")});
  const auto& report = f.run_frames({Frame{.task = "greet", .person = PersonRef{.name = "alex", .at = "kitchen"}}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(person_looks(f), (std::vector<std::string>{"kitchen", "kitchen"}));
  EXPECT_FALSE(f.has_decision("search_elsewhere"));
}

TEST(Execution, APersonNotFoundAnywhereFailsWithAClearReport) {
  Fixture f;
  f.skills.script("find_person", std::vector<Behaviour>(20, fail("not_found")));
  const auto& report = f.run_frames({Frame{.task = "greet", .person = PersonRef{.name = "alex", .at = "kitchen"}},
                                     Frame{.task = "follow", .person = PersonRef{.name = "alex"}}});
  EXPECT_FALSE(report.carried_out);
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[1].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[1].reason, "not_found");
  // The follow does not search every room a second time.
  int searches = 0;
  for (const auto& type : f.skills.started_types()) searches += type == "find_person";
  EXPECT_LE(searches, 4 + f.config.max_retries + 2);  // rooms, a second look at the first, retries at the last
  EXPECT_NE(report.to_text().find("failed"), std::string::npos);
}

TEST(Execution, PutsBackAWrongObjectTheGrabTookAndGrabsAgain) {
  Fixture f;
  // The first grab takes the sponge for a drink; the second takes the juice.
  f.skills.script("grab", {succeed(1.0, {{"object_name", "sponge"}, {"category", "cleaning supply"}, {"location", "counter"}}),
                           succeed(1.0, {{"object_name", "juice"}, {"category", "drink"}, {"location", "counter"}})});
  const auto& report = f.run_frames({Frame{.task = "grab", .category = "drink", .from = "counter"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("wrong_object"));
  std::vector<std::string> types;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type != "navigate") types.push_back(start.info.type);
  }
  EXPECT_EQ(types, (std::vector<std::string>{"grab", "place", "grab"}));
  auto starts = f.skills.starts();
  auto put_back = std::find_if(starts.begin(), starts.end(), [](const auto& s) { return s.info.type == "place"; });
  ASSERT_NE(put_back, starts.end());
  EXPECT_EQ(put_back->info.location, "counter");
}

TEST(Execution, ASearchThatFoundSomethingElseLooksOnForWhatWasAsked) {
  Fixture f;
  // The search took the sponge for a drink; looked at again, it is not one: the next try finds
  // the juice.
  f.skills.script("find_object", {succeed(1.0, {{"object_name", "sponge"}, {"category", "cleaning supply"}}),
                                  succeed(1.0, {{"object_name", "juice"}, {"category", "drink"}})});
  const auto& report = f.run_frames({Frame{.task = "find_object", .category = "drink", .at = "kitchen"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  int searches = f.skills.count<tasks::RestartTask>();
  for (const auto& start : f.skills.starts()) searches += start.info.type == "find_object" ? 1 : 0;
  EXPECT_EQ(searches, 2);
  EXPECT_NE(report.to_text().find("done"), std::string::npos);
}

TEST(Execution, AGrabThatTakesWhatWasAskedIsNotQuestioned) {
  Fixture f;
  f.skills.script("grab", {succeed(1.0, {{"object_name", "cola"}, {"category", "drink"}})});
  const auto& report = f.run_frames({Frame{.task = "grab", .category = "drink"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_FALSE(f.has_decision("wrong_object"));
}

TEST(Execution, AFailedGrabStillDrivesButSkipsTheArmMotion) {
  Fixture f;
  f.skills.script("grab", std::vector<Behaviour>(10, fail("grasp_failed")));
  const auto& report = f.run_frames({bring_plate_to_me_1(), bring_plate_to_me_2()});
  EXPECT_FALSE(report.carried_out);
  auto types = f.skills.started_types();
  EXPECT_EQ(std::count(types.begin(), types.end(), "deliver"), 0);
  EXPECT_EQ(types.back(), "navigate");  // still drove to the operator
  EXPECT_EQ(report.frames[1].reason, "hand_empty");
}

TEST(Execution, RefusesASecondGrabWithAFullHand) {
  Fixture f;
  const auto& report = f.run_frames({Frame{.task = "grab", .object = "plate", .from = "tv stand"},
                                     Frame{.task = "grab", .object = "cola", .from = "cabinet"}});
  EXPECT_EQ(report.frames[0].outcome, Outcome::done);
  EXPECT_EQ(report.frames[1].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[1].reason, "hand_full");
  EXPECT_EQ(f.skills.holding, "plate");
}

TEST(Execution, UnknownTaskIsNotRetried) {
  Fixture f;
  f.skills.script("learn", {fail("unknown_task")});
  const auto& report = f.run_frames({Frame{.task = "learn", .person = PersonRef{.name = "sam"}}});
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 0);
}

TEST(Execution, RefusesAPlanThatNeedsAMissingTaskType) {
  Fixture f;
  f.skills.remove_type("guide");
  const auto& report = f.run_frames({Frame{.task = "guide", .person = PersonRef{.me = true}, .to = "bedroom"}});
  EXPECT_TRUE(report.refused);
  EXPECT_FALSE(report.carried_out);
  EXPECT_TRUE(f.skills.starts().empty());
  EXPECT_NE(report.to_text().find("guide"), std::string::npos);
}

TEST(Execution, RunsTheAlternativeWhenAStepFails) {
  Fixture f;
  f.skills.script("find_object", std::vector<Behaviour>(10, fail("not_found")));
  Frame find_cup{.task = "find_object", .object = "plate", .at = "tv stand"};
  find_cup.otherwise = {Frame{.task = "talk", .text = "I could not find the plate"}};
  const auto& report = f.run_frames({find_cup});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_EQ(report.frames[0].outcome, Outcome::done_otherwise);
  EXPECT_TRUE(f.has_decision("alternative"));
  EXPECT_EQ(f.skills.started_types().back(), "talk");
}

TEST(Execution, ReportsCountsInWords) {
  Fixture f;
  f.skills.script("count", {succeed(1.0, {{"count", "3"}})});
  const auto& report = f.run_frames({Frame{.task = "count", .category = "drink", .at = "counter", .what = "objects"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  auto starts = f.skills.starts();
  EXPECT_EQ(starts.back().info.type, "talk");
  EXPECT_EQ(starts.back().info.text, "There are 3 drinks on the counter");
}

// An interleaved GPSR schedule tells two counts when the robot is back with the operator at the
// end: each report tells its own count, not the latest one, and the robot goes on from where it
// counted instead of driving to the operator in between.
TEST(Execution, ReportsWaitingUntilTheEndTellEachTheirOwnObservation) {
  Fixture f;
  f.skills.script("count", {succeed(1.0, {{"count", "3"}}), succeed(1.0, {{"count", "1"}})});
  const auto& report = f.run_frames({Frame{.task = "count", .category = "drink", .at = "counter", .what = "objects"},
                                     Frame{.task = "count", .category = "dish", .at = "bed", .what = "objects"}},
                                    {0, 1});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  std::vector<std::string> said, driven;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type == "talk") said.push_back(start.info.text);
    if (start.info.type == "navigate") driven.push_back(start.info.location);
  }
  EXPECT_EQ(said, (std::vector<std::string>{"There are 3 drinks on the counter", "There is 1 dish on the bed"}));
  EXPECT_EQ(driven, (std::vector<std::string>{"counter", "bed", "me"})) << "no trip to the operator in between";
}

// A deferred report whose observation failed is not told (its frame failed), and the next
// report still drives to the operator itself.
TEST(Execution, AReportWaitingUntilTheEndIsDroppedWithItsFailedObservation) {
  Fixture f;
  f.skills.script("count", {fail("not_found"), fail("not_found"), fail("not_found"), succeed(1.0, {{"count", "2"}})});
  const auto& report = f.run_frames({Frame{.task = "count", .category = "drink", .at = "counter", .what = "objects"},
                                     Frame{.task = "count", .category = "cup", .at = "bed", .what = "objects"}},
                                    {0, 1});
  ASSERT_EQ(report.frames.size(), 2u);
  EXPECT_EQ(report.frames[0].outcome, Outcome::failed);
  EXPECT_EQ(report.frames[1].outcome, Outcome::done) << report.to_text();
  std::vector<std::string> said;
  bool drove_to_operator = false;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type == "talk") said.push_back(start.info.text);
    drove_to_operator = drove_to_operator || (start.info.type == "navigate" && start.info.location == "me");
  }
  EXPECT_EQ(said, (std::vector<std::string>{"There are 2 cups on the bed"}));
  EXPECT_TRUE(drove_to_operator);
}

// "Is there a plate on the counter?": the robot goes and counts; none seen is the answer "no",
// not a failure, and the answer goes to whoever asked.
TEST(Execution, APresenceQuestionIsAnsweredYesOrNoFromWhatTheRobotSaw) {
  auto answer = [](const std::string& count) {
    Fixture f;
    f.skills.script("count", {succeed(1.0, {{"count", count}}), succeed(1.0, {{"count", "0"}})});
    const auto& report = f.run_frames({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "presence",
                                             .about_thing = language::ThingRef{.object = "plate", .at = "counter"}}});
    EXPECT_TRUE(report.carried_out) << report.to_text();
    auto starts = f.skills.starts();
    EXPECT_EQ(starts.front().info.location, "counter") << "it goes to look first";
    EXPECT_EQ(starts.back().info.type, "talk");
    EXPECT_TRUE(starts.back().info.person.me);
    return starts.back().info.text;
  };
  EXPECT_EQ(answer("0"), "No, I did not see any plate on the counter");
  EXPECT_EQ(answer("1"), "Yes, there is a plate on the counter");
}

// "What is on the counter?": the robot goes and looks at everything there, then names what it
// saw to whoever asked; seeing nothing is an answer too.
TEST(Execution, AContentsQuestionIsAnsweredWithWhatTheRobotSaw) {
  auto answer = [](std::vector<Parameter> seen, std::vector<Parameter> second = {{"count", "0"}}) {
    Fixture f;
    f.skills.script("count", {succeed(1.0, std::move(seen)), succeed(1.0, std::move(second))});
    const auto& report = f.run_frames({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "contents",
                                             .about_thing = language::ThingRef{.at = "counter"}}});
    EXPECT_TRUE(report.carried_out) << report.to_text();
    auto starts = f.skills.starts();
    EXPECT_EQ(starts.front().info.location, "counter") << "it goes to look first";
    auto look = std::find_if(starts.begin(), starts.end(), [](const auto& s) { return s.info.type == "count"; });
    EXPECT_TRUE(look != starts.end() && look->info.category.empty() && look->info.object.empty()) << "every object";
    EXPECT_EQ(starts.back().info.type, "talk");
    EXPECT_TRUE(starts.back().info.person.me);
    return starts.back().info.text;
  };
  EXPECT_EQ(answer({{"count", "2"}, {"name", "juice"}, {"name", "apple"}}), "On the counter I see a juice and an apple");
  EXPECT_EQ(answer({{"count", "3"}, {"name", "juice"}, {"name", "sponge"}, {"name", "orange"}}),
            "On the counter I see a juice, a sponge and an orange");
  EXPECT_EQ(answer({{"count", "0"}}), "I see nothing on the counter");
  // A second look adds what the first overlooked, and the same thing seen twice once.
  EXPECT_EQ(answer({{"count", "1"}, {"id", "juice_1"}, {"name", "juice"}},
                   {{"count", "2"}, {"id", "juice_1"}, {"id", "apple_1"}, {"name", "juice"}, {"name", "apple"}}),
            "On the counter I see a juice and an apple");
  EXPECT_EQ(answer({{"count", "0"}}, {{"count", "1"}, {"id", "apple_1"}, {"name", "apple"}}), "On the counter I see an apple");
}

// "If you find a cola at the counter, bring it to me; otherwise bring me the juice": not found
// at the counter is the answer, not a reason to search on, and the alternative replaces the rest.
TEST(Execution, AConditionThatDoesNotHoldRunsTheAlternativeInsteadOfTheRest) {
  auto run = [](bool with_alternative) {
    Fixture f;
    f.skills.script("find_object", {fail("not_found"), fail("not_found"), fail("not_found"), fail("not_found")});
    Frame test{.task = "find_object", .object = "cola", .at = "counter", .condition = true};
    if (with_alternative) {
      test.otherwise = {Frame{.task = "grab", .object = "juice"},
                        Frame{.task = "deliver", .object = "juice", .to_person = PersonRef{.me = true}}};
    }
    const auto& report = f.run_frames({test, Frame{.task = "grab", .object = "cola"},
                                       Frame{.task = "deliver", .object = "cola", .to_person = PersonRef{.me = true}}});
    EXPECT_TRUE(report.carried_out) << report.to_text();
    EXPECT_TRUE(f.has_decision("condition_not_met"));
    EXPECT_FALSE(f.has_decision("next_candidate")) << "a condition is not searched for elsewhere";
    auto types = f.skills.started_types();
    EXPECT_EQ(std::count(types.begin(), types.end(), "find_object"), 1) << "looked for where it was said";
    EXPECT_EQ(f.skills.count<tasks::RestartTask>(), 1) << "a second look, no more";
    for (const auto& start : f.skills.starts()) {
      if (start.info.type != "find_object") {
        EXPECT_NE(start.info.object, "cola") << start.info.type;
      }
    }
    return f.skills.holding.empty() ? std::vector<std::string>{} : std::vector<std::string>{f.skills.holding};
  };
  run(false);
  run(true);
  Fixture f;
  f.skills.script("find_object", {fail("not_found"), fail("not_found")});
  Frame test{.task = "find_object", .object = "cola", .at = "counter", .condition = true,
             .otherwise = {Frame{.task = "grab", .object = "juice"},
                           Frame{.task = "deliver", .object = "juice", .to_person = PersonRef{.me = true}}}};
  f.run_frames({test, Frame{.task = "grab", .object = "cola"}});
  auto starts = f.skills.starts();
  EXPECT_TRUE(std::any_of(starts.begin(), starts.end(), [](const auto& s) {
    return s.info.type == "deliver" && s.info.object == "juice";
  })) << "the alternative is carried out";
}

// "If Robin is in the bedroom give her a cola, else give her the juice": Robin is not there, and
// the alternative's search for her goes on room by room; it tests no condition.
TEST(Execution, TheAlternativeSearchesAsAnyCommandDoes) {
  Fixture f;
  f.skills.script("find_person", {fail("not_found"), fail("not_found"), fail("not_found"), fail("not_found"), succeed()});
  Frame test{.task = "find_person", .person = PersonRef{.name = "robin", .at = "bedroom"}, .condition = true,
             .otherwise = {Frame{.task = "grab", .object = "juice"},
                           Frame{.task = "deliver", .object = "juice", .to_person = PersonRef{.name = "robin"}}}};
  const auto& report = f.run_frames({test, Frame{.task = "grab", .object = "cola"},
                                     Frame{.task = "deliver", .object = "cola", .to_person = PersonRef{.name = "robin"}}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("search_elsewhere")) << "the alternative's search goes on";
  auto starts = f.skills.starts();
  EXPECT_TRUE(std::any_of(starts.begin(), starts.end(), [](const auto& s) {
    return s.info.type == "deliver" && s.info.object == "juice";
  })) << "the juice is handed over\n" << report.to_text();
}

TEST(Execution, AConditionThatHoldsRunsTheRestNotTheAlternative) {
  Fixture f;
  Frame test{.task = "find_object", .object = "cola", .at = "counter", .condition = true,
             .otherwise = {Frame{.task = "grab", .object = "juice"}}};
  const auto& report = f.run_frames({test, Frame{.task = "grab", .object = "cola"}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  for (const auto& start : f.skills.starts()) EXPECT_NE(start.info.object, "juice");
}

// "Bring me all the drinks from the counter, but not the cola": the robot counts what is there
// and then takes them one by one, as many rounds as it counted, leaving out the one excepted.
TEST(Execution, AllOfAKindIsCountedThenTakenOneByOne) {
  Fixture f;
  f.skills.script("count", {succeed(1.0, {{"count", "3"}, {"name", "juice"}, {"name", "cola"}, {"name", "tea"}})});
  const auto& report =
      f.run_frames({Frame{.task = "grab", .category = "drink", .from = "counter", .quantity = Frame::all, .except = "cola"},
                    Frame{.task = "deliver", .category = "drink", .to_person = PersonRef{.me = true}, .quantity = Frame::all}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  std::vector<std::string> handled;
  for (const auto& start : f.skills.starts()) {
    if (start.info.type == "grab" || start.info.type == "deliver") handled.push_back(start.info.type + " " + start.info.object);
  }
  EXPECT_EQ(handled, (std::vector<std::string>{"grab juice", "deliver juice", "grab tea", "deliver tea"}));
  auto types = f.skills.started_types();
  EXPECT_EQ(types.front(), "navigate");
  EXPECT_EQ(std::count(types.begin(), types.end(), "count"), 1);
}

TEST(Execution, AllOfAKindWithNoneThereTakesNothing) {
  Fixture f;
  f.skills.script("count", {succeed(1.0, {{"count", "0"}})});
  const auto& report =
      f.run_frames({Frame{.task = "grab", .category = "drink", .from = "counter", .quantity = Frame::all},
                    Frame{.task = "deliver", .category = "drink", .to_person = PersonRef{.me = true}, .quantity = Frame::all}});
  EXPECT_TRUE(report.carried_out) << report.to_text();
  EXPECT_TRUE(f.has_decision("none_found"));
  for (const auto& type : f.skills.started_types()) EXPECT_NE(type, "grab");
}

TEST(Execution, AFailedObservationHasNothingToTell) {
  Fixture f;
  f.skills.script("describe", std::vector<Behaviour>(5, fail("not_found")));
  const auto& report =
      f.run_frames({Frame{.task = "describe", .category = "drink", .at = "counter", .property = "biggest"}});
  EXPECT_FALSE(report.carried_out);
  for (const auto& type : f.skills.started_types()) EXPECT_NE(type, "talk");
}

TEST(Execution, DiscoversTheServedTypesWhenNothingWasAnnounced) {
  // A skill side that announces nothing answers CheckTaskStatus only: the planner asks, waits
  // for the watchdog at most, and plans without refusing anything.
  Fixture f;
  struct Silent final : transport::PlannerEndpoint {
    explicit Silent(FakeSkills& inner) : inner_(inner) {}
    void send(const tasks::TaskRequest& r) override { inner_.send(r); }
    std::vector<tasks::TaskStatus> receive() override { return inner_.receive(); }
    std::vector<tasks::TaskType> served_types() const override { return {}; }
    FakeSkills& inner_;
  } silent(f.skills);
  f.skills.answers_everyone = false;
  TaskPlanner planner(silent, f.map, f.config);
  PlanContext context;
  planner.start({Frame{.task = "talk", .text = "hello"}}, context, 0.0);
  EXPECT_FALSE(planner.finished());
  EXPECT_EQ(f.skills.count<tasks::CheckTaskStatus>(), 1);
  run(f.skills, planner);
  EXPECT_TRUE(planner.report().carried_out) << planner.report().to_text();
}

}  // namespace
}  // namespace errand::planner
