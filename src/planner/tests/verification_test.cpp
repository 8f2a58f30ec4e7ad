// Verifying and completing frames into plans (thesis 3.2.7), against a fake map.

#include <gtest/gtest.h>

#include "errand/planner/plan.hpp"
#include "planner_testing.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using language::PersonRef;
using testing::context_in;
using testing::FakeMap;
using testing::types_of;

TEST(Verification, InsertsNavigationBeforeAGrabAndADeliveryToMe) {
  FakeMap map;
  Frame grab{.task = "grab", .object = "plate", .from = "tv stand"};
  Frame deliver{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}};
  auto plan = build_plan({grab, deliver}, map, context_in("kitchen"));
  EXPECT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "grab", "navigate", "deliver"}));
  EXPECT_EQ(plan.steps[0].info.location, "tv stand");
  EXPECT_EQ(plan.steps[0].origin, StepOrigin::inserted);
  EXPECT_EQ(plan.steps[1].info.location, "tv stand");
  EXPECT_EQ(plan.steps[2].info.location, "me");  // the skill side knows where the operator waits
  EXPECT_TRUE(plan.steps[3].info.person.me);
}

// Descriptions that contradict each other nowhere are not one person unless they say something
// alike: "Jules" is not "the person pointing right" just because neither says otherwise.
TEST(Verification, SamePersonNeedsSomethingSaidAlike) {
  tasks::PersonDescription jules, pointing, jules_waving, pointing_sitting, sitting_jane;
  jules.name = "jules";
  pointing.gesture = "pointing right";
  jules_waving.name = "Jules";
  jules_waving.gesture = "waving";
  pointing_sitting.gesture = "pointing right";
  pointing_sitting.pose = "sitting";
  sitting_jane.name = "jane";
  sitting_jane.pose = "sitting";
  EXPECT_FALSE(same_person(jules, pointing));
  EXPECT_FALSE(same_person(pointing, jules));
  EXPECT_TRUE(same_person(jules, jules_waving));
  EXPECT_TRUE(same_person(pointing, pointing_sitting));
  EXPECT_FALSE(same_person(jules_waving, pointing_sitting)) << "waving is not pointing";
  EXPECT_FALSE(same_person(sitting_jane, jules));
  EXPECT_FALSE(same_person(jules, tasks::PersonDescription{})) << "nobody in particular";
}

// The person at hand (found for another frame) is not taken for a person named otherwise in the
// same room: the robot looks for Robin before it hands the cola over.
TEST(Verification, ThePersonAtHandIsNotTakenForSomeoneNamed) {
  FakeMap map;
  Frame find{.task = "find_person", .person = PersonRef{.gesture = "pointing right", .at = "kitchen"}};
  Frame grab{.task = "grab", .object = "cola", .from = "cabinet"};
  Frame deliver{.task = "deliver", .object = "cola", .to_person = PersonRef{.name = "robin", .at = "kitchen"}};
  auto plan = build_plan({find, grab, deliver}, map, context_in("kitchen"));
  ASSERT_GE(plan.steps.size(), 2U);
  const auto& before_delivery = plan.steps[plan.steps.size() - 2];
  EXPECT_EQ(before_delivery.info.type, "find_person") << "look for Robin first";
  EXPECT_EQ(before_delivery.info.person.name, "robin");
  EXPECT_EQ(plan.steps.back().info.person.name, "robin");
}

TEST(Verification, NoNavigationWhenTheRobotIsAlreadyInTheRoom) {
  FakeMap map;
  Frame find{.task = "find_person", .person = PersonRef{.name = "robin", .at = "bedroom"}};
  auto plan = build_plan({find}, map, context_in("bedroom"));
  EXPECT_EQ(types_of(plan), (std::vector<std::string>{"find_person"}));
  auto elsewhere = build_plan({find}, map, context_in("kitchen"));
  EXPECT_EQ(types_of(elsewhere), (std::vector<std::string>{"navigate", "find_person"}));
}

TEST(Verification, ACategoryExpandsToCandidatesRankedByWhereTheyAre) {
  FakeMap map;
  Frame grab{.task = "grab", .category = "drink"};
  auto plan = build_plan({grab}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "grab"}));
  const auto& step = plan.steps[1];
  EXPECT_EQ(step.info.category, "drink");
  EXPECT_EQ(step.info.location, "cabinet");  // where the map saw the cola
  ASSERT_FALSE(step.candidates.empty());
  EXPECT_EQ(step.candidates.front().object, "juice");
  EXPECT_EQ(step.candidates.front().location, "counter");
}

TEST(Verification, AMissingLocationIsFilledFromKnowledge) {
  FakeMap map;
  map.objects_.clear();  // the map has seen no drink: go where drinks are usually kept
  Frame grab{.task = "grab", .category = "drink"};
  auto plan = build_plan({grab}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "grab"}));
  EXPECT_EQ(plan.steps[0].info.location, "counter");
  ASSERT_EQ(plan.steps[1].candidates.size(), 1u);
  EXPECT_EQ(plan.steps[1].candidates[0].location, "cabinet");
}

TEST(Verification, GrabItTakesWhatTheSearchFound) {
  FakeMap map;
  Frame find{.task = "find_object", .category = "drink", .at = "kitchen"};
  Frame grab{.task = "grab", .category = "drink"};
  auto plan = build_plan({find, grab}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_object", "grab"}));
  EXPECT_TRUE(plan.steps[2].uses_found_object);
}

TEST(Verification, TalkWithoutTextIsSkippedWithAReason) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "talk"}}, map, context_in("kitchen"));
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].skip_reason, "no_text");
  EXPECT_FALSE(plan.steps[0].skip_message.empty());
}

TEST(Verification, LearningWithoutANameGetsTheDefaultName) {
  FakeMap map;
  PlannerConfig config;
  config.default_learn_name = "guest";
  auto plan = build_plan({Frame{.task = "learn", .person = PersonRef{}}}, map, context_in("kitchen"), config);
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].info.person.name, "guest");
}

TEST(Verification, HearWithoutAnExpectedAnswerIsSkipped) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "hear"}}, map, context_in("kitchen"));
  EXPECT_EQ(plan.steps[0].skip_reason, "no_expected_answer");
}

TEST(Verification, APersonSearchKnowsTheRoomsNearestFirst) {
  FakeMap map;
  Frame greet{.task = "greet", .person = PersonRef{.name = "alex", .at = "kitchen"}};
  auto plan = build_plan({greet}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_person", "greet"}));
  EXPECT_EQ(plan.steps[1].search_rooms, (std::vector<std::string>{"living room", "bedroom", "office"}));
}

TEST(Verification, APersonWithoutAPlaceIsLookedForWhereTheMapSawThem) {
  FakeMap map;
  Frame greet{.task = "greet", .person = PersonRef{.name = "jane"}};
  auto plan = build_plan({greet}, map, context_in("kitchen"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_person", "greet"}));
  EXPECT_EQ(plan.steps[0].info.location, "sofa");
}

TEST(Verification, APersonMetWhereTheCommandSentTheRobotIsLookedForThereFirst) {
  FakeMap map;
  // "go to the kitchen then meet Robin": the map saw Robin in the bedroom, but the command says
  // the kitchen; the bedroom is the first place searched after it.
  Frame go{.task = "navigate", .to = "kitchen"};
  Frame meet{.task = "find_person", .person = PersonRef{.name = "robin"}};
  auto plan = build_plan({go, meet}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_person"}));
  EXPECT_EQ(plan.steps[1].info.location, "kitchen");
  ASSERT_FALSE(plan.steps[1].search_rooms.empty());
  EXPECT_EQ(plan.steps[1].search_rooms.front(), "bedroom");
}

TEST(Verification, ASearchFromALandmarkCoversItsRoom) {
  FakeMap map;
  // "go to the cabinet then find a sponge": the sponge may stand anywhere near, not only on it.
  Frame go{.task = "navigate", .to = "cabinet"};
  Frame find{.task = "find_object", .object = "sponge"};
  auto plan = build_plan({go, find}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_object"}));
  EXPECT_EQ(plan.steps[1].info.location, "kitchen");
}

TEST(Verification, PuttingDownWhatWasFoundInsertsTheGrab) {
  FakeMap map;
  // "find the plate and put it on the counter": the grab the command left out.
  Frame find{.task = "find_object", .object = "plate"};
  Frame place{.task = "place", .object = "plate", .on = "counter"};
  auto plan = build_plan({find, place}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_object", "grab", "navigate", "place"}));
  EXPECT_EQ(plan.steps[2].origin, StepOrigin::inserted);
  EXPECT_TRUE(plan.steps[2].uses_found_object);
}

TEST(Verification, FollowingThePersonJustFoundNeedsNoNewSearch) {
  FakeMap map;
  Frame find{.task = "find_person", .person = PersonRef{.gesture = "waving", .at = "bedroom"}};
  Frame follow{.task = "follow", .person = PersonRef{.gesture = "waving"}, .to = "kitchen"};
  auto plan = build_plan({find, follow}, map, context_in("kitchen"));
  EXPECT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_person", "follow"}));
}

TEST(Verification, CountingTellsTheOperatorAfterwards) {
  FakeMap map;
  Frame count{.task = "count", .category = "drink", .at = "counter", .what = "objects"};
  auto plan = build_plan({count}, map, context_in("living room"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "count", "navigate", "talk"}));
  EXPECT_TRUE(plan.steps[3].reports_observation);
  EXPECT_TRUE(plan.steps[3].info.person.me);
}

TEST(Verification, UnknownPlacesAreSkippedWithAReason) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "navigate", .to = "garage"}}, map, context_in("kitchen"));
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_EQ(plan.steps[0].skip_reason, "unknown_place");
  EXPECT_NE(plan.steps[0].skip_message.find("garage"), std::string::npos);
}

TEST(Verification, AMissingTaskTypeRefusesThePlan) {
  FakeMap map;
  auto context = context_in("kitchen");
  context.served_types = {"navigate", "grab"};
  auto plan = build_plan({Frame{.task = "greet", .person = PersonRef{.me = true}}}, map, context);
  ASSERT_TRUE(plan.refused());
  EXPECT_NE(plan.refusals[0].find("'greet'"), std::string::npos);
}

// "Bring me two plates": one hand, so two rounds of taking one and handing it over.
TEST(Verification, AQuantityBecomesAsManyRoundsAsAsked) {
  FakeMap map;
  Frame grab{.task = "grab", .object = "plate", .from = "tv stand", .quantity = 2};
  Frame deliver{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}, .quantity = 2};
  auto plan = build_plan({grab, deliver}, map, context_in("kitchen"));
  ASSERT_FALSE(plan.refused()) << plan.refusals.front();
  EXPECT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "grab", "navigate", "deliver", "navigate", "grab",
                                                      "navigate", "deliver"}));
}

// What the planner cannot carry out yet is refused with what it cannot do, never carried out
// without that part (one apple for "all the apples", any drink for "the heaviest drink").
TEST(Verification, PartsOfVersionTwoItCannotCarryOutAreRefusedNotDropped) {
  FakeMap map;
  auto refusal = [&](std::vector<Frame> frames) {
    auto plan = build_plan(frames, map, context_in("kitchen"));
    return plan.refused() ? plan.refusals.front() : std::string();
  };
  Frame deliver{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}};
  EXPECT_NE(refusal({Frame{.task = "grab", .object = "plate", .quantity = Frame::all}, deliver}).find("all"),
            std::string::npos);
  EXPECT_NE(refusal({Frame{.task = "count", .category = "drink", .at = "kitchen", .quantity = Frame::all}}).find("all"),
            std::string::npos)
      << "counting all of a kind twice over is not carried out";
  EXPECT_TRUE(refusal({Frame{.task = "find_object", .category = "drink", .at = "kitchen", .quantity = Frame::all}}).empty())
      << "finding all of a kind is: FindingSeveralCountsThemWhereSaid";
  EXPECT_TRUE(refusal({Frame{.task = "find_object", .category = "drink", .at = "kitchen", .pick = "heaviest"}}).empty());
  auto find_plan = build_plan({Frame{.task = "find_object", .category = "drink", .at = "kitchen", .pick = "heaviest", .except = "coke"}},
                              map, context_in("kitchen"));
  ASSERT_FALSE(find_plan.steps.empty());
  EXPECT_EQ(tasks::parameter_or(find_plan.steps.back().info.parameters, "pick"), "heaviest") << "the find chooses by itself";
  EXPECT_EQ(tasks::parameter_or(find_plan.steps.back().info.parameters, "except"), "coke");
  EXPECT_TRUE(refusal({Frame{.task = "grab", .category = "drink", .pick = "heaviest", .except = "coke"}, deliver}).empty())
      << "a grab chooses by itself";
  auto plan = build_plan({Frame{.task = "grab", .category = "drink", .from = "counter", .pick = "heaviest", .except = "cola"}},
                         map, context_in("kitchen"));
  const auto& grab = plan.steps.back();
  ASSERT_EQ(grab.info.type, "grab");
  EXPECT_EQ(tasks::parameter_or(grab.info.parameters, "pick"), "heaviest");
  EXPECT_EQ(tasks::parameter_or(grab.info.parameters, "except"), "cola");
  EXPECT_TRUE(refusal({Frame{.task = "find_object", .object = "plate", .at = "kitchen", .condition = true}}).empty())
      << "a condition is carried out";
  EXPECT_TRUE(refusal({Frame{.task = "tell_info", .info = "contents", .about_thing = language::ThingRef{.at = "counter"}}}).empty())
      << "a contents question is carried out";
  EXPECT_TRUE(refusal({Frame{.task = "wait", .seconds = 60}}).empty()) << "a wait is carried out";
  EXPECT_NE(refusal({Frame{.task = "grab", .object = "plate", .quantity = 2}}).find("one hand"), std::string::npos)
      << "two plates and nowhere to take them: one hand cannot hold both";
  EXPECT_TRUE(refusal({Frame{.task = "grab", .object = "plate"}, deliver}).empty()) << "version 1 is not refused";
}

// "Where is the plate?" is answered from the map, saying so, to the one who asked; what the map
// does not know is said not to be known, never guessed.
TEST(Verification, AWhereQuestionIsAnsweredFromTheMapToWhoAsked) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "location",
                                .about_thing = language::ThingRef{.object = "plate"}}},
                         map, context_in("living room"));
  ASSERT_FALSE(plan.refused());
  ASSERT_FALSE(plan.steps.empty());
  const auto& answer = plan.steps.back();
  EXPECT_EQ(answer.info.type, "talk");
  EXPECT_TRUE(answer.info.person.me);
  EXPECT_NE(answer.info.text.find("tv stand"), std::string::npos) << answer.info.text;
  EXPECT_NE(answer.info.text.find("map"), std::string::npos) << "it says how it knows: " << answer.info.text;
  auto unknown = build_plan({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "location",
                                   .about = PersonRef{.name = "nobody known"}}},
                            map, context_in("living room"));
  // A thing the map never saw and nobody keeps anywhere known: the robot looks, then tells.
  auto toy = build_plan({Frame{.task = "tell_info", .to_person = PersonRef{.me = true}, .info = "location",
                               .about_thing = language::ThingRef{.category = "toy"}}},
                        map, context_in("living room"));
  ASSERT_FALSE(toy.steps.empty());
  EXPECT_EQ(toy.steps.front().info.type, "find_object");
  EXPECT_TRUE(toy.steps.front().observed);
  EXPECT_TRUE(toy.steps.back().reports_observation);
  EXPECT_EQ(toy.steps.back().info.type, "talk");
  // Nobody the map placed: the robot goes and looks, sees which room they are in, and tells.
  EXPECT_EQ(types_of(unknown), (std::vector<std::string>{"find_person", "tell_info", "navigate", "talk"}));
  EXPECT_EQ(tasks::parameter_or(unknown.steps[1].info.parameters, "info"), "location");
  EXPECT_TRUE(unknown.steps.back().reports_observation);
  EXPECT_TRUE(unknown.steps.back().info.person.me);
  EXPECT_FALSE(unknown.steps.front().search_rooms.empty()) << "room by room when not there";
}

TEST(Verification, StepsAreNumberedInPlanOrder) {
  FakeMap map;
  Frame grab{.task = "grab", .object = "plate", .from = "tv stand"};
  auto plan = build_plan({grab}, map, context_in("kitchen"));
  for (std::size_t i = 0; i < plan.steps.size(); ++i) EXPECT_EQ(plan.steps[i].id, static_cast<int>(i));
}

// "Put the cola on the cabinet" while the map saw it there: a cola that is not on it is meant.
TEST(Verification, AGrabNeverTakesFromWhereTheThingIsToGo) {
  FakeMap map;
  Frame grab{.task = "grab", .object = "cola"};
  Frame place{.task = "place", .object = "cola", .on = "cabinet"};
  auto plan = build_plan({grab, place}, map, context_in("living room"));
  const PlanStep* taking = nullptr;
  for (const auto& step : plan.steps)
    if (step.info.type == "grab" && taking == nullptr) taking = &step;
  ASSERT_NE(taking, nullptr);
  EXPECT_NE(taking->info.location, "cabinet");
  EXPECT_EQ(tasks::parameter_or(taking->info.parameters, "not_at"), "cabinet");
  for (const auto& candidate : taking->candidates) EXPECT_NE(candidate.location, "cabinet");
  // Taken to a person, any cola will do.
  Frame to_me{.task = "deliver", .object = "cola", .to_person = PersonRef{.me = true}};
  auto handed = build_plan({grab, to_me}, map, context_in("living room"));
  EXPECT_EQ(handed.steps[1].info.location, "cabinet");
  EXPECT_TRUE(tasks::parameter_or(handed.steps[1].info.parameters, "not_at").empty());
}

// "Find two drinks in the kitchen and bring them to me": counted there, then each taken from there.
TEST(Verification, FindingSeveralCountsThemWhereSaid) {
  FakeMap map;
  Frame find{.task = "find_object", .category = "drink", .at = "kitchen", .quantity = 2};
  auto plan = build_plan({find}, map, context_in("living room"));
  ASSERT_FALSE(plan.refused()) << plan.refusals.front();
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "count"}));
  EXPECT_EQ(plan.steps[1].needs_at_least, 2);
  EXPECT_EQ(plan.steps[1].info.location, "kitchen");
  Frame every = find;
  every.quantity = Frame::all;
  auto all = build_plan({every}, map, context_in("living room"));
  ASSERT_EQ(types_of(all), (std::vector<std::string>{"navigate", "count"}));
  EXPECT_EQ(all.steps[1].needs_at_least, 1);
  every.at.clear();
  auto nowhere = build_plan({every}, map, context_in("living room"));
  ASSERT_EQ(nowhere.steps.size(), 1u);
  EXPECT_EQ(nowhere.steps[0].skip_reason, "no_place");
  // The grabs that follow look where they were counted, not where the map saw a drink.
  Frame grab{.task = "grab", .category = "drink", .quantity = 2};
  Frame deliver{.task = "deliver", .category = "drink", .to_person = PersonRef{.me = true}, .quantity = 2};
  auto fetch = build_plan({find, grab, deliver}, map, context_in("living room"));
  ASSERT_FALSE(fetch.refused()) << fetch.refusals.front();
  int grabs = 0;
  for (const auto& step : fetch.steps) {
    if (step.info.type == "find_object" || (step.info.type == "grab" && !step.uses_found_object)) {
      EXPECT_EQ(step.info.location, "kitchen") << step.info.type;
    }
    grabs += step.info.type == "grab" ? 1 : 0;
  }
  EXPECT_EQ(grabs, 2);
}

// A person last seen at a location is looked for over that room before the others.
TEST(Verification, APersonNotAtTheirLocationIsLookedForInItsRoomFirst) {
  FakeMap map;
  auto plan = build_plan({Frame{.task = "find_person", .person = PersonRef{.name = "jane"}}}, map, context_in("kitchen"));
  ASSERT_EQ(types_of(plan), (std::vector<std::string>{"navigate", "find_person"}));
  EXPECT_EQ(plan.steps[1].info.location, "sofa");
  ASSERT_FALSE(plan.steps[1].search_rooms.empty());
  EXPECT_EQ(plan.steps[1].search_rooms.front(), "living room");
}

}  // namespace
}  // namespace errand::planner
