// The planner's rules for find_person: the search the planner inserts for any task with a person
// (FramePlanning::meet: where said, where the command sent the robot, where the map last saw
// them, then room by room), here as the task itself. A new place, or someone else, is a new
// search even for the person the robot is already with.
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "find_person";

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

TaskRules find_person_rules() { return {type, plan, describe_frame, describe, nullptr}; }

}  // namespace errand::planner::rules
