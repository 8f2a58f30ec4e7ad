// The planner's rules for greet and answer: with the person named (found first), else the one the
// robot is with, else the operator. answer carries the kind said (question or quiz).
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

void plan_with_person(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  info.type = frame.task;
  auto with = planning.person_of(frame, "");
  info.person = with ? *with : planning.meet(operator_person(), frame.task, "");
  if (!frame.kind.empty()) tasks::set_parameter(info.parameters, "kind", frame.kind);
  planning.add_step(std::move(info));
}

std::string greet_frame(const language::Frame& frame) { return "greet " + person_in_frame(frame.person); }
std::string answer_frame(const language::Frame& frame) {
  return "answer " + (frame.kind.empty() ? std::string("a question") : "a " + frame.kind) +
         (frame.person ? " of " + person_in_frame(frame.person) : std::string());
}

std::string greet_step(const tasks::TaskInfo& info) { return "greet " + describe_person(info.person); }
std::string answer_step(const tasks::TaskInfo& info) {
  const auto kind = tasks::parameter_or(info.parameters, "kind");
  return "answer " + (kind.empty() ? std::string("a question") : "a " + kind) + " of " + describe_person(info.person);
}

}  // namespace

TaskRules greet_rules() {
  return {.type = "greet", .plan = plan_with_person, .describe_frame = greet_frame, .describe = greet_step, .with_person = true};
}
TaskRules answer_rules() {
  return {.type = "answer", .plan = plan_with_person, .describe_frame = answer_frame, .describe = answer_step, .with_person = true};
}

}  // namespace errand::planner::rules
