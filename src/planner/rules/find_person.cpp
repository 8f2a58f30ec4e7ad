// The planner's rules for find_person: the search the planner inserts for any task with a person
// (FramePlanning::meet: where said, where the command sent the robot, where the map last saw
// them, then room by room), here as the task itself. A new place, or someone else, is a new
// search even for the person the robot is already with.
#include <algorithm>

#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {

constexpr const char* type = "find_person";

// The search step's origin: the task itself, or inserted for another task's person.
StepOrigin origin_for(const std::string& for_task) {
  return for_task == type ? StepOrigin::command : StepOrigin::inserted;
}

}  // namespace

std::optional<tasks::PersonDescription> FramePlanning::person_of(const language::Frame& frame, const std::string& from) {
  if (frame.person && !frame.person->empty()) return meet(*frame.person, frame.task, from);
  return person_at_hand();
}

// Drives to where the person should be and looks for them, unless they are the one the robot is
// with already.
tasks::PersonDescription FramePlanning::meet(const language::PersonRef& ref, const std::string& for_task,
                                             const std::string& from) {
  auto person = to_person_description(ref);
  if (person.me) {
    go_to("me", "the " + readable(for_task) + " is for the operator", for_task);
    return person;
  }
  auto& with = state().person_at_hand;
  const auto& robot = belief();
  if (same_name(person.at, "here") && from.empty()) {
    // "the person in front of you": no drive and no search; the robot looks where it stands.
    tasks::TaskInfo info;
    info.type = type;
    info.person = person;
    add_step(std::move(info), origin_for(for_task), "the person in front of me");
    with = person;
    return person;
  }
  std::string where = !from.empty() ? from : person.at;
  bool with_them = with && same_person(*with, person) &&
                   (where.empty() || same_name(where, with->at) ||
                    (!robot.location.empty() && same_name(where, robot.location)) ||
                    (!robot.room.empty() && same_name(where, robot.room)));
  if (with_them) return *with;
  std::string note;
  std::string last_seen;
  if (where.empty() && !person.name.empty()) {
    if (auto seen = map().person_place(person.name)) last_seen = *seen;
  }
  if (where.empty() && state().moved_by_command && !same_name(robot.location, "me") &&
      (!robot.room.empty() || !robot.location.empty())) {
    // "go to the living room then meet Paris": the command sent the robot where Paris is
    // expected, which beats where the map last saw them; that place is searched next. A door
    // of the home ("go to the entrance then meet Simone") stands in no room: look around it.
    where = !robot.room.empty() ? robot.room : robot.location;
    note = "looking where I was sent first";
  } else if (!last_seen.empty()) {
    where = last_seen;
    note = person.name + " was last seen at the " + where;
    last_seen.clear();
  }
  if (!where.empty() && !go_to(where, "looking for " + describe_person(person) + " at the " + where, for_task)) {
    return person;
  }
  tasks::TaskInfo info;
  info.type = type;
  info.person = person;
  info.person.at = where.empty() ? robot.location : where;
  info.location = where.empty() ? (robot.location.empty() ? robot.room : robot.location) : where;
  auto& step = add_step(std::move(info), origin_for(for_task),
                        note.empty() ? "the " + readable(for_task) + " needs " + describe_person(person) : note);
  auto start_room = robot.room;
  bool looked_over_start_room = true;
  if (auto place = map().place(step.info.location)) {
    start_room = place->room;
    // A look at a location ("last seen at the trash bin") does not see the whole room around it.
    looked_over_start_room = place->kind == PlaceKind::room;
  }
  if (!looked_over_start_room && !start_room.empty()) step.search_rooms.push_back(start_room);
  if (auto seen = last_seen.empty() ? std::nullopt : map().place(last_seen);
      seen && !seen->room.empty() && !same_name(seen->room, start_room)) {
    step.search_rooms.push_back(seen->room);
  }
  for (auto& room : map().rooms_nearest_first(start_room)) {
    if (std::find_if(step.search_rooms.begin(), step.search_rooms.end(),
                     [&](const std::string& known) { return same_name(known, room); }) != step.search_rooms.end()) {
      continue;
    }
    if (same_name(room, start_room) && !start_room.empty()) continue;
    if (step.search_rooms.size() >= static_cast<std::size_t>(config().max_search_rooms)) break;
    step.search_rooms.push_back(std::move(room));
  }
  with = step.info.person;
  return step.info.person;
}

namespace rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (!frame.person || frame.person->empty()) {
    planning.refuse(type, "no_person", "I was not told whom to look for");
    return;
  }
  // "meet Simone at the fridge then locate them in the kitchen": a new place means a new search.
  const auto& with = planning.person_at_hand();
  if (with && (!frame.person->at.empty() || same_person(*with, to_person_description(*frame.person))))
    planning.set_person_at_hand(std::nullopt);
  (void)planning.meet(*frame.person, type, "");
}

std::string describe_frame(const language::Frame& frame) { return "find " + person_in_frame(frame.person); }

std::string describe(const tasks::TaskInfo& info) {
  return "look for " + (info.person.me ? std::string("you") : describe_person(info.person)) + place_phrase("at", info.location);
}

}  // namespace

TaskRules find_person_rules() {
  return {.type = type, .plan = plan, .describe_frame = describe_frame, .describe = describe, .looks_for = Looks::for_person};
}

}  // namespace rules

}  // namespace errand::planner
