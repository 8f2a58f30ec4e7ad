// The planner's rules for deliver: "bring it to Mike" (the robot meets Mike first), "bring it to
// the kitchen" (a place), else to the person the robot is with, else to the operator. What a
// search just found is taken first.
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "deliver";

void plan(const language::Frame& frame, FramePlanning& planning) {
  planning.take_what_was_found(frame, type);
  tasks::TaskInfo info;
  info.type = type;
  info.object = frame.object;
  info.category = frame.category;
  if (frame.to_person) {
    info.person = planning.meet(*frame.to_person, type);
  } else if (!frame.to.empty()) {
    if (!planning.go_to(frame.to, "the delivery goes to the " + frame.to, type)) return;
    info.location = frame.to;
  } else if (planning.person_at_hand()) {
    info.person = *planning.person_at_hand();
  } else {
    info.person = planning.meet(operator_person(), type);
  }
  planning.add_step(std::move(info));
  planning.belief().holding.clear();
}

std::string describe_frame(const language::Frame& frame) {
  const auto thing = thing_of(frame.object, frame.category);
  if (frame.to_person) return "bring " + thing + " to " + person_in_frame(frame.to_person);
  return "bring " + thing + place_phrase("to", frame.to);
}

std::string describe(const tasks::TaskInfo& info) {
  const auto thing = thing_of(info.object, info.category);
  if (!info.location.empty()) return "deliver " + thing + place_phrase("to", info.location);
  return "hand " + thing + " to " + (info.person.me ? std::string("you") : describe_person(info.person));
}

// A delivery to a place puts the thing there; one to a person (or "me") hands it over.
std::string puts_at(const language::Frame& frame) {
  return frame.to_person || same_name(frame.to, "me") ? std::string() : frame.to;
}

}  // namespace

TaskRules deliver_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .hand = Hand::puts_down,
          .puts_at = puts_at,
          .carries_quantities = true,
          .with_person = true,
          .doing = "handing"};
}

}  // namespace errand::planner::rules
