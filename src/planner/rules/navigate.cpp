// The planner's rules for navigate: "go to the kitchen", "come back to me". The drive every other
// type inserts when its task needs the robot somewhere (FramePlanning::go_to) is planned here too,
// with the belief of where the robot then stands. Places are passed on by name; "me" stays "me"
// (the skill side knows where the operator is, the planner only which room that is).
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {
constexpr const char* type = "navigate";
}  // namespace

tasks::TaskInfo inserted::drive_to(const std::string& place) {
  tasks::TaskInfo info;
  info.type = type;
  info.location = place;
  return info;
}

void FramePlanning::arrive(const PlaceInfo& place) {
  belief().room = place.room;
  belief().location = place.kind == PlaceKind::room ? std::string{} : place.name;
}

bool FramePlanning::go_to(const std::string& place_name, const std::string& why, const std::string& task) {
  auto& robot = belief();
  if (same_name(place_name, "me")) {
    if (same_name(robot.location, "me")) return true;
    add_step(inserted::drive_to("me"), StepOrigin::inserted, why);
    robot.location = "me";
    if (auto place = map().place(context().operator_place)) robot.room = place->room;
    return true;
  }
  if (place_name.empty()) return true;  // nowhere said, nowhere known: act where the robot is
  auto place = map().place(place_name);
  if (!place) {
    refuse(task, "unknown_place", "I do not know where the " + place_name + " is");
    return false;
  }
  if (!robot.location.empty() && same_name(robot.location, place->name)) return true;
  if (place->kind == PlaceKind::room && !robot.room.empty() && same_name(robot.room, place->name))
    return true;
  add_step(inserted::drive_to(place->name), StepOrigin::inserted, why);
  arrive(*place);
  return true;
}

void FramePlanning::go_as_told(const std::string& target) {
  if (target.empty()) {
    refuse(type, "no_destination", "I was not told where to go");
    return;
  }
  if (same_name(target, "me")) {
    add_step(inserted::drive_to("me"));
    belief().location = "me";
    if (auto place = map().place(context().operator_place)) belief().room = place->room;
    return;
  }
  auto place = map().place(target);
  if (!place) {
    refuse(type, "unknown_place", "I do not know where the " + target + " is");
    return;
  }
  add_step(inserted::drive_to(place->name));
  arrive(*place);
  state().moved_by_command = true;
}

namespace rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) { planning.go_as_told(frame.to); }

std::string describe_frame(const language::Frame& frame) {
  return "go to " + (same_name(frame.to, "me") ? std::string("you") : "the " + frame.to);
}

std::string describe(const tasks::TaskInfo& info) {
  return same_name(info.location, "me") ? std::string("come back to you") : "go to the " + info.location;
}

}  // namespace

TaskRules navigate_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .moves = Moves::to_location,
          .skipped_when_there = true};
}

}  // namespace rules

}  // namespace errand::planner
