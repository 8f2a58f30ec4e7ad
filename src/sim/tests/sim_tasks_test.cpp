// Every sim task's success path and its failure paths with their reason codes.

#include <gtest/gtest.h>

#include "harness.hpp"

namespace errand::sim::testing {
namespace {

using tasks::Status;

bool said(const SimulatedRobot& robot, std::string_view words) {
  for (const auto& line : robot.speech_log()) {
    if (line.text.find(words) != std::string::npos) return true;
  }
  return false;
}

TEST(SimulatedRobot, ServesEveryTaskOfTheFramesSpec) {
  Harness h;
  for (const char* type : {"navigate", "find_object", "grab", "place", "deliver", "find_person", "greet", "follow",
                           "guide", "talk", "answer", "count", "describe", "tell_info", "learn", "recognize", "hear"}) {
    EXPECT_TRUE(h.robot.server().serves(type)) << type;
  }
}

TEST(Navigate, DrivesToARoomAlongTheGridAtTheSetSpeed) {
  Harness h;
  auto info = task("navigate");
  info.location = "living room";
  h.start(info);
  h.run_for(1.0);
  EXPECT_TRUE(h.robot.base_moving());
  EXPECT_NEAR(world::distance(h.robot.robot_pose().position(), {3.5, 2.5}), 0.5, 0.06);  // 0.5 m/s
  auto status = h.finish("navigate");
  EXPECT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.room(), "living_room");
  EXPECT_EQ(result(status, "room"), "living_room");
  EXPECT_FALSE(h.robot.base_moving());
  EXPECT_EQ(status.robot_pose.x, h.robot.robot_pose().x);
}

TEST(Navigate, ToALocationStopsInFrontOfItsFootprint) {
  Harness h;
  h.go("cabinet");
  const auto* cabinet = h.robot.ground_truth().location("cabinet");
  double gap = world::distance_to_area(cabinet->footprint, h.robot.robot_pose().position());
  EXPECT_GT(gap, 0.0);
  EXPECT_LE(gap, h.robot.body().config().approach_distance);
  EXPECT_EQ(h.room(), "living_room");
}

TEST(Navigate, ToAPersonAndToAPose) {
  Harness h;
  auto info = task("navigate");
  info.person.name = "Jane";
  auto status = h.run(info);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_LE(world::distance(h.robot.robot_pose().position(), {7.0, 2.5}), h.robot.body().config().reach);
  auto pose = with(with(task("navigate"), "x", "2.5"), "y", "6.0");
  status = h.run(pose);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_NEAR(h.robot.robot_pose().x, 2.5, 0.01);
  EXPECT_NEAR(h.robot.robot_pose().y, 6.0, 0.01);
}

TEST(Navigate, AlreadyInTheRoomOrAtTheLocationIsThereAtOnce) {
  Harness h;
  const auto start = h.robot.robot_pose();
  auto info = task("navigate");
  info.location = "kitchen";
  auto status = h.run(info);
  EXPECT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(h.robot.robot_pose(), start);
  h.go("table");
  const auto at_table = h.robot.robot_pose();
  info.location = "table";
  EXPECT_EQ(h.run(info).status, Status::SUCCESS);
  EXPECT_EQ(h.robot.robot_pose(), at_table);
}

TEST(Navigate, ToAnObjectGoesWhereItStands) {
  Harness h;
  auto info = task("navigate");
  info.location = "sponge";
  ASSERT_EQ(h.run(info).status, Status::SUCCESS);
  EXPECT_TRUE(h.robot.body().can_inspect("cabinet"));
}

TEST(Navigate, UnknownPlaceIsNotFoundAndMissingTargetIsABadRequest) {
  Harness h;
  auto info = task("navigate");
  info.location = "garage";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::not_found);
  EXPECT_EQ(h.run(task("navigate")).reason, tasks::Reason::bad_request);
}

TEST(Navigate, ClosedDoorMakesThePathGoAnotherWay) {
  Harness open_doors;
  auto info = task("navigate");
  info.location = "living room";
  ASSERT_EQ(open_doors.run(info).status, Status::SUCCESS);
  const double direct = open_doors.robot.body().path_length();

  Harness closed;
  world::UpdateRequest close;
  close.set_door_open("door_kl", false);
  ASSERT_TRUE(closed.robot.ground_truth().apply(close).applied);
  auto status = closed.run(info);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(closed.room(), "living_room");
  EXPECT_GT(closed.robot.body().path_length(), direct + 3.0);  // round through the bedroom
}

TEST(Navigate, AllDoorsClosedIsUnreachable) {
  Harness h;
  world::UpdateRequest close;
  close.set_door_open("door_kl", false).set_door_open("door_lb", false);
  ASSERT_TRUE(h.robot.ground_truth().apply(close).applied);
  auto info = task("navigate");
  info.location = "cabinet";
  auto status = h.run(info);
  EXPECT_EQ(status.status, Status::ERROR);
  EXPECT_EQ(status.reason, tasks::Reason::unreachable);
  EXPECT_EQ(h.room(), "kitchen");
}

TEST(FindObject, ReportsIdNameCategoryAndWhereItStands) {
  Harness h;
  h.go("table");
  auto info = task("find_object");
  info.category = "drink";
  info.location = "table";
  auto status = h.run(info);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "object_id"), "coke");
  EXPECT_EQ(result(status, "category"), "drink");
  EXPECT_EQ(result(status, "location"), "table");
  EXPECT_EQ(result(status, "room"), "kitchen");
}

TEST(FindObject, FailsWithNotFoundAndOutOfReach) {
  Harness h;
  auto info = task("find_object");
  info.object = "sponge";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::not_found);  // not in the kitchen
  info.location = "cabinet";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::out_of_reach);  // the cabinet is in the living room
  info.location = "attic";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::not_found);
}

TEST(FindObject, SeesTheGroundTruthNotTheMap) {
  Harness h;
  world::UpdateRequest move;
  move.move_object("sponge", {.location = "table"});
  ASSERT_TRUE(h.robot.ground_truth().apply(move).applied);
  auto info = task("find_object");
  info.object = "sponge";
  EXPECT_EQ(result(h.run(info), "location"), "table");
}

TEST(Grab, TakesTheObjectAndRefusesASecondOne) {
  Harness h;
  h.go("table");
  auto info = task("grab");
  info.object = "milk";
  info.location = "table";
  auto status = h.run(info);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.robot.held_object(), "milk");
  EXPECT_EQ(h.robot.holder_of("milk"), "robot");
  EXPECT_EQ(status.holding, "milk");
  EXPECT_EQ(h.robot.arm(), ArmState::home);  // cleanup retracted the arm
  info.object = "coke";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::hand_full);
  EXPECT_EQ(h.robot.ground_truth().object("coke")->placement.location, "table");
}

// On the table: a coke (0.35 kg) and milk (1.05 kg), both drinks.
TEST(Grab, PicksByTheWorldsWeightsAndLeavesWhatItIsToldTo) {
  auto grab_drink = [](const std::string& pick, const std::string& except) {
    Harness h;
    h.go("table");
    auto info = task("grab");
    info.category = "drink";
    info.location = "table";
    if (!pick.empty()) tasks::set_parameter(info.parameters, "pick", pick);
    if (!except.empty()) tasks::set_parameter(info.parameters, "except", except);
    auto status = h.run(info);
    return status.status == Status::SUCCESS ? h.robot.held_object() : "failed: " + status.info;
  };
  EXPECT_EQ(grab_drink("heaviest", ""), "milk");
  EXPECT_EQ(grab_drink("lightest", ""), "coke");
  EXPECT_EQ(grab_drink("", "milk"), "coke");
  EXPECT_EQ(grab_drink("", "coke"), "milk");
  EXPECT_EQ(grab_drink("heaviest", "milk"), "coke") << "the heaviest of what may be taken";
}

TEST(FindObject, ChoosesAsTheGrabDoes) {
  auto find_drink = [](const std::string& pick, const std::string& except) {
    Harness h;
    h.go("table");
    auto info = task("find_object");
    info.category = "drink";
    info.location = "table";
    if (!pick.empty()) tasks::set_parameter(info.parameters, "pick", pick);
    if (!except.empty()) tasks::set_parameter(info.parameters, "except", except);
    auto status = h.run(info);
    return status.status == Status::SUCCESS ? result(status, "object_id") : "failed: " + status.info;
  };
  EXPECT_EQ(find_drink("heaviest", ""), "milk");
  EXPECT_EQ(find_drink("lightest", ""), "coke");
  EXPECT_EQ(find_drink("", "coke"), "milk");
  EXPECT_EQ(find_drink("heaviest", "milk"), "coke");
}

TEST(Wait, LastsAsLongAsToldOrUntilThePersonComes) {
  Harness h;
  auto wait = task("wait");
  tasks::set_parameter(wait.parameters, "seconds", "40");
  double started = h.now;
  auto status = h.run(wait);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_GE(h.now - started, 40.0);
  // Jane stands in the living room; waited for in the kitchen, she comes to the robot.
  auto for_jane = task("wait");
  for_jane.person.name = "Jane";
  status = h.run(for_jane);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "person_id"), "jane");
  const auto* jane = h.robot.ground_truth().person("jane");
  EXPECT_LE(world::distance(jane->position.position(), h.robot.robot_pose().position()), 1.5);
  EXPECT_EQ(h.robot.ground_truth().room_at(jane->position.position())->id, "kitchen");
  tasks::TaskInfo too_long = task("wait");
  tasks::set_parameter(too_long.parameters, "seconds", "0");
  EXPECT_EQ(h.run(too_long).reason, tasks::Reason::bad_request);
}

TEST(Grab, FailsAwayFromTheObject) {
  Harness h;
  auto info = task("grab");
  info.object = "coke";
  info.location = "table";
  h.robot.set_robot_pose({4.5, 3.5, 0});
  EXPECT_EQ(h.run(info).reason, tasks::Reason::out_of_reach);
  info.location = "";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::out_of_reach);  // seen in the room, but too far to grasp
  info.object = "sponge";
  EXPECT_EQ(h.run(info).reason, tasks::Reason::not_found);
  EXPECT_TRUE(h.robot.held_object().empty());
}

TEST(Place, PutsTheHeldObjectOnAPlaceableLocation) {
  Harness h;
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  h.go("cabinet");
  auto place = task("place");
  place.object = "coke";
  place.location = "cabinet";
  auto status = h.run(place);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_TRUE(h.robot.held_object().empty());
  const auto& placement = h.robot.ground_truth().object("coke")->placement;
  EXPECT_EQ(placement.location, "cabinet");
  EXPECT_EQ(placement.relation, world::Relation::on);
  EXPECT_EQ(h.robot.arm(), ArmState::home);
}

TEST(Place, FailureReasons) {
  Harness h;
  auto place = task("place");
  place.location = "table";
  EXPECT_EQ(h.run(place).reason, tasks::Reason::hand_empty);
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  place.object = "milk";
  EXPECT_EQ(h.run(place).reason, tasks::Reason::wrong_object);
  place.object = "coke";
  place.location = "sofa";
  EXPECT_EQ(h.run(place).reason, tasks::Reason::not_found);
  place.location = "cabinet";
  EXPECT_EQ(h.run(place).reason, tasks::Reason::out_of_reach);
  h.go("plant");
  place.location = "plant";
  EXPECT_EQ(h.run(place).reason, tasks::Reason::not_placeable);
  h.go("shelf");
  place.location = "shelf";
  EXPECT_EQ(h.run(with(place, "relation", "on")).reason, tasks::Reason::not_placeable);  // the shelf holds things in it
  EXPECT_EQ(h.run(place).status, Status::SUCCESS);
  EXPECT_EQ(h.robot.ground_truth().object("coke")->placement.relation, world::Relation::in);
}

TEST(Deliver, HandsTheObjectToAPersonWhoThenHoldsIt) {
  Harness h;
  h.go("table");
  auto grab = task("grab");
  grab.category = "drink";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  auto deliver = task("deliver");
  deliver.category = "drink";
  deliver.person.name = "Jane";
  auto status = h.run(deliver);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.robot.holder_of("coke"), "jane");
  EXPECT_TRUE(h.robot.held_object().empty());
  EXPECT_EQ(result(status, "person_id"), "jane");
}

TEST(Deliver, ToMeAndToAPlace) {
  Harness h;
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  h.go("bedroom");
  auto deliver = task("deliver");
  deliver.person.me = true;
  ASSERT_EQ(h.run(deliver).status, Status::SUCCESS);
  EXPECT_EQ(h.robot.holder_of("coke"), "operator");
  EXPECT_LE(world::distance(h.robot.robot_pose().position(), h.robot.body().operator_position()),
            h.robot.body().config().reach);

  ASSERT_EQ(h.run(grab).status, Status::ERROR);  // the operator has it now: not on the table
  grab.object = "milk";
  h.go("table");
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  deliver = task("deliver");
  deliver.location = "cabinet";
  auto status = h.run(deliver);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.robot.ground_truth().object("milk")->placement.location, "cabinet");
}

TEST(Deliver, FailureReasons) {
  Harness h;
  auto deliver = task("deliver");
  deliver.person.name = "Jane";
  EXPECT_EQ(h.run(deliver).reason, tasks::Reason::hand_empty);
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  deliver.person.name = "Zoe";
  EXPECT_EQ(h.run(deliver).reason, tasks::Reason::not_found);
}

// "bring it to the plant": carried there, and with nothing to put it on, kept in the hand.
TEST(Deliver, ToAPlaceThatHoldsNothingKeepsTheObjectInTheHand) {
  Harness h;
  h.go("table");
  auto grab = task("grab");
  grab.object = "coke";
  ASSERT_EQ(h.run(grab).status, Status::SUCCESS);
  auto deliver = task("deliver");
  deliver.location = "plant";
  auto status = h.run(deliver);
  EXPECT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_NE(status.info.find("keep it in my hand"), std::string::npos) << status.info;
  EXPECT_EQ(h.robot.held_object(), "coke");
}

TEST(FindPerson, ByGestureInTheRoom) {
  Harness h;
  auto find = task("find_person");
  find.person.gesture = "waving";
  find.person.at = "living room";
  EXPECT_EQ(h.run(find).reason, tasks::Reason::out_of_reach);  // the robot is in the kitchen
  h.go("living room");
  auto status = h.run(find);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "person_id"), "jane");
  EXPECT_EQ(result(status, "gesture"), "waving");
  EXPECT_EQ(result(status, "name"), "");  // the robot has not asked her name
  find.person = {};
  find.person.clothing_color = "white";
  find.person.clothing_garment = "shirt";
  EXPECT_EQ(result(h.run(find), "person_id"), "jane");
  find.person.clothing_color = "black";
  EXPECT_EQ(h.run(find).reason, tasks::Reason::not_found);
}

TEST(Greet, SaysHelloToThePerson) {
  Harness h;
  h.go("living room");
  auto greet = task("greet");
  greet.person.name = "Jane";
  auto status = h.run(greet);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_TRUE(said(h.robot, "Hello Jane"));
  greet.person.name = "Bob";
  EXPECT_EQ(h.run(greet).reason, tasks::Reason::not_found);
}

TEST(Follow, FollowsThePersonToTheirDestination) {
  Harness h;
  h.go("living room");
  auto follow = with(task("follow"), "to", "bedroom");
  follow.person.name = "Jane";
  auto status = h.run(follow);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.robot.ground_truth().room_of("jane")->id, "bedroom");
  EXPECT_EQ(h.room(), "bedroom");
  EXPECT_FALSE(h.robot.base_moving());
}

TEST(Follow, WithoutDestinationRunsUntilStopped) {
  Harness h;
  h.go("living room");
  auto follow = task("follow");
  follow.person.name = "Jane";
  h.start(follow);
  h.run_for(120.0);
  auto status = h.robot.server().status_of("follow");
  EXPECT_EQ(status.status, Status::RUNNING);
  EXPECT_NE(h.robot.ground_truth().room_of("jane")->id, "living_room");
  h.robot.server().handle(tasks::StopTask{0, "follow"}, h.now);
  h.step();
  status = h.robot.server().status_of("follow");
  EXPECT_EQ(status.reason, tasks::Reason::stopped);
  EXPECT_EQ(status.state, tasks::State::READY);
  EXPECT_FALSE(h.robot.base_moving());
  EXPECT_FALSE(h.robot.body().person_walking("jane"));
}

TEST(Follow, FollowMeFollowsTheOperator) {
  Harness h;
  auto follow = with(task("follow"), "to", "bedroom");
  follow.person.me = true;
  auto status = h.run(follow);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.robot.ground_truth().room_of("operator")->id, "bedroom");
  EXPECT_EQ(h.room(), "bedroom");
}

TEST(Follow, NobodyToFollow) {
  Harness h;
  auto follow = task("follow");
  follow.person.name = "Jane";
  EXPECT_EQ(h.run(follow).reason, tasks::Reason::not_found);
}

TEST(Guide, ThePersonArrivesWithTheRobot) {
  Harness h;
  h.go("living room");
  auto guide = task("guide");
  guide.person.name = "Jane";
  guide.location = "kitchen";
  auto status = h.run(guide);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(h.room(), "kitchen");
  EXPECT_EQ(h.robot.ground_truth().room_of("jane")->id, "kitchen");
  const auto* jane = h.robot.ground_truth().person("jane");
  EXPECT_LE(world::distance(jane->position.position(), h.robot.robot_pose().position()), 1.1);
  guide.location = "garage";
  EXPECT_EQ(h.run(guide).reason, tasks::Reason::not_found);
}

// The robot speaks to whom it faces and who stands near: someone a step behind the person it
// turned to, a little more in line with its heading, is not the one addressed.
TEST(Talk, IsSaidToThePersonInFrontNotToSomeoneBehindThem) {
  Harness h;
  h.robot.body().set_pose({6.0, 2.5, 0.0});
  h.robot.body().move_person("jane", {7.0, 2.7});  // 1 m away, 11 degrees off
  h.robot.body().move_person("bob", {8.3, 2.5});   // 2.3 m away, straight ahead
  auto talk = task("talk");
  talk.text = "Hello there.";
  ASSERT_EQ(h.run(talk).status, Status::SUCCESS);
  EXPECT_EQ(h.robot.body().speech_log().back().addressee, "jane");
  h.robot.body().move_person("jane", {6.2, 3.9});  // beside the robot, 80 degrees off: not faced
  ASSERT_EQ(h.run(talk).status, Status::SUCCESS);
  EXPECT_EQ(h.robot.body().speech_log().back().addressee, "bob") << "the one in front, though further";
}

TEST(Talk, SaysTextAndTopics) {
  Harness h;
  auto talk = task("talk");
  talk.text = "hello my name is errand";
  auto status = h.run(talk);
  ASSERT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(result(status, "said"), "hello my name is errand");
  EXPECT_TRUE(said(h.robot, "hello my name is errand"));
  status = h.run(with(task("talk"), "topic", "time"));
  EXPECT_EQ(result(status, "said"), "It is 10:00.");
  status = h.run(with(task("talk"), "topic", "date_tomorrow"));
  EXPECT_EQ(result(status, "said"), "Tomorrow is July 2, 2026.");
  status = h.run(with(task("talk"), "topic", "weekday"));
  EXPECT_EQ(result(status, "said"), "Today is Wednesday.");
  EXPECT_EQ(h.run(with(task("talk"), "topic", "weather")).reason, tasks::Reason::bad_request);
  EXPECT_EQ(h.run(task("talk")).reason, tasks::Reason::bad_request);
}

TEST(Answer, AnswersTheQuestionAskedFromTheAnswerSet) {
  Harness h;
  h.robot.script_answers({"What is the capital of Korea?"});
  auto answer = with(task("answer"), "kind", "question");
  auto status = h.run(answer);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "answer"), "Seoul");
  EXPECT_TRUE(said(h.robot, "Seoul"));
  h.robot.script_answers({"What is the meaning of life?"});
  EXPECT_EQ(h.run(answer).reason, tasks::Reason::no_answer);
  answer.person.name = "Jane";
  EXPECT_EQ(h.run(answer).reason, tasks::Reason::not_found);  // Jane is in the living room
}

TEST(Count, CountsWhatPerceptionSeesAndSaysIt) {
  Harness h;
  h.go("table");
  auto count = with(task("count"), "what", "objects");
  count.category = "drink";
  count.location = "table";
  auto status = h.run(count);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "count"), "2");
  EXPECT_EQ(tasks::all_parameters(status.results, "id").size(), 2u);
  EXPECT_TRUE(said(h.robot, "I counted 2"));
  count.category = "cleaning supply";
  EXPECT_EQ(result(h.run(count), "count"), "0");
  h.go("living room");
  auto people = with(task("count"), "what", "persons");
  people.person.pose = "standing";
  EXPECT_EQ(result(h.run(people), "count"), "1");
  EXPECT_EQ(h.run(with(task("count"), "what", "cars")).reason, tasks::Reason::bad_request);
}

TEST(Describe, FindsTheExtremeFromSizesAndWeights) {
  Harness h;
  h.go("table");
  auto describe = with(task("describe"), "property", "heaviest");
  describe.category = "drink";
  describe.location = "table";
  auto status = h.run(describe);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "object_id"), "milk");
  EXPECT_TRUE(said(h.robot, "heaviest drink at the table is the milk"));
  EXPECT_EQ(result(h.run(with(task("describe"), "property", "smallest")), "object_id"), "coke");
  EXPECT_EQ(h.run(with(task("describe"), "property", "prettiest")).reason, tasks::Reason::bad_request);
  describe.category = "cleaning supply";
  EXPECT_EQ(h.run(describe).reason, tasks::Reason::not_found);
}

TEST(TellInfo, TellsNamePoseAndGesture) {
  Harness h;
  h.go("living room");
  auto tell = with(task("tell_info"), "info", "name");
  tell.person.at = "living room";
  auto status = h.run(tell);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "value"), "Jane");
  EXPECT_TRUE(said(h.robot, "The person's name is Jane."));
  EXPECT_EQ(result(h.run(with(task("tell_info"), "info", "gesture")), "value"), "waving");
  EXPECT_EQ(h.run(with(task("tell_info"), "info", "age")).reason, tasks::Reason::bad_request);
  auto where = h.run(with(task("tell_info"), "info", "location"));
  ASSERT_EQ(where.status, Status::SUCCESS) << where.info;
  EXPECT_EQ(result(where, "value"), h.robot.ground_truth().room("living_room")->name);
  EXPECT_TRUE(said(h.robot, "The person is in the living room."));
}

// A robot that comes to talk to someone stops where no bystander stands in between, and its line
// goes to the one it turned to.
TEST(Talk, GoesToTheOneItCameToNotToABystanderBesideThem) {
  Harness h;
  h.robot.body().move_person("bob", {6.35, 2.5});  // right beside Jane, on the kitchen side
  auto drive = task("navigate");
  drive.person.name = "Jane";
  ASSERT_EQ(h.run(drive).status, Status::SUCCESS);
  auto talk = task("talk");
  talk.text = "hello Jane";
  talk.person.name = "Jane";
  ASSERT_EQ(h.run(talk).status, Status::SUCCESS);
  ASSERT_FALSE(h.robot.speech_log().empty());
  EXPECT_EQ(h.robot.speech_log().back().addressee, "jane");
}

TEST(Grab, NeverTakesFromWhereTheThingIsToGo) {
  Harness h;
  h.go("table");
  auto info = task("grab");
  info.category = "drink";
  info.location = "table";
  tasks::set_parameter(info.parameters, "not_at", "table");
  EXPECT_EQ(h.run(info).reason, tasks::Reason::not_found) << "both drinks stand where they are to go";
  tasks::set_parameter(info.parameters, "not_at", "cabinet");
  EXPECT_EQ(h.run(info).status, Status::SUCCESS);
}

TEST(LearnRecognize, ARememberedNameIsRecognisedLater) {
  Harness h;
  h.go("living room");
  auto recognize = task("recognize");
  auto status = h.run(recognize);
  ASSERT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(result(status, "name"), "");
  auto learn = task("learn");
  learn.person.name = "Janet";
  status = h.run(learn);
  ASSERT_EQ(status.status, Status::SUCCESS) << status.info;
  EXPECT_EQ(result(status, "id"), "jane");
  status = h.run(recognize);
  EXPECT_EQ(result(status, "name"), "Janet");
  EXPECT_EQ(h.run(task("learn")).reason, tasks::Reason::bad_request);
  h.go("cabinet");
  auto object = task("recognize");
  object.category = "cleaning supply";
  EXPECT_EQ(result(h.run(object), "id"), "sponge");
}

TEST(Hear, TakesScriptedAnswersAndWaitsForTheExpectedOne) {
  Harness h;
  h.robot.script_answers({"no thanks", "yes please"});
  auto hear = task("hear");
  hear.text = "yes";
  auto status = h.run(hear);
  ASSERT_EQ(status.status, Status::SUCCESS);
  EXPECT_EQ(result(status, "heard"), "yes please");
  EXPECT_EQ(result(status, "ignored"), "no thanks");
  EXPECT_EQ(h.run(task("hear")).reason, tasks::Reason::no_answer);
}

TEST(Hear, AskedPersonAnswersFromTheirOwnAnswers) {
  Harness h;
  h.go("living room");
  EXPECT_EQ(result(h.run(task("hear")), "heard"), "milk");
}

TEST(Transport, UnknownTaskTypesAreAnsweredUnknownTask) {
  Harness h;
  transport::InProcessTransport bus;
  auto planner = bus.planner_endpoint();
  h.robot.connect(bus);
  EXPECT_EQ(planner->served_types().size(), h.robot.served_types().size());
  planner->send(tasks::StartTask{1, task("juggle")});
  h.step();
  auto statuses = planner->receive();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].reason, tasks::Reason::unknown_task);
}

}  // namespace
}  // namespace errand::sim::testing
