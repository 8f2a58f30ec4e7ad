// The planner's rules for wait: "wait for me at the entrance" (for a person; the robot is then
// with them), "wait here for two minutes" (for a time). The robot first goes where it is to wait.
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "wait";

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (!frame.at.empty() && !same_name(frame.at, "here") && !planning.go_to(frame.at, "the wait is at the " + frame.at, type))
    return;
  tasks::TaskInfo info;
  info.type = type;
  if (frame.wait_for) {
    info.person = to_person_description(*frame.wait_for);
    info.person.at.clear();
  } else if (frame.seconds > 0) {
    tasks::set_parameter(info.parameters, "seconds", std::to_string(frame.seconds));
  } else {
    planning.refuse(type, "no_wait", "I was not told whom or how long to wait for");
    return;
  }
  planning.add_step(std::move(info));
  if (frame.wait_for) planning.set_person_at_hand(to_person_description(*frame.wait_for));
}

std::string describe_frame(const language::Frame& frame) {
  return (frame.wait_for ? "wait for " + person_in_frame(frame.wait_for) : "wait " + std::to_string(frame.seconds) + " s") +
         place_phrase("at", frame.at);
}

std::string describe(const tasks::TaskInfo& info) {
  if (info.person.empty()) return "wait " + tasks::parameter_or(info.parameters, "seconds") + " s";
  return "wait for " + (info.person.me ? std::string("you") : describe_person(info.person));
}

}  // namespace

TaskRules wait_rules() { return {type, plan, describe_frame, describe, nullptr}; }

}  // namespace errand::planner::rules
