// The planner's rules for count and describe: look at the place said (the robot goes there), then
// tell the operator what was seen ("There are 3 drinks on the counter").
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

void plan_observation(const language::Frame& frame, FramePlanning& planning) {
  if (!frame.at.empty() && !planning.go_to(frame.at, "the " + frame.task + " looks at the " + frame.at, frame.task)) return;
  const auto& belief = planning.belief();
  tasks::TaskInfo info;
  info.type = frame.task;
  info.category = frame.category;
  info.location = frame.at.empty() ? (belief.location.empty() ? belief.room : belief.location) : frame.at;
  if (frame.person) info.person = to_person_description(*frame.person);
  if (!frame.what.empty()) tasks::set_parameter(info.parameters, "what", frame.what);
  if (!frame.property.empty()) tasks::set_parameter(info.parameters, "property", frame.property);
  planning.add_step(std::move(info));
  planning.report_to(operator_person(), frame.task, "");
}

std::string count_frame(const language::Frame& frame) {
  std::string what = frame.what == "persons"
                         ? (frame.person ? describe_person(to_person_description(*frame.person)) + "s" : std::string("people"))
                         : (frame.category.empty() ? std::string("objects") : frame.category + "s");
  return "count the " + what + place_phrase("at", frame.at);
}
std::string describe_frame_words(const language::Frame& frame) {
  return "tell the " + frame.property + " " + (frame.category.empty() ? std::string("object") : frame.category) +
         place_phrase("on", frame.at);
}

std::string count_step(const tasks::TaskInfo& info) {
  const auto what_param = tasks::parameter_or(info.parameters, "what");
  std::string what = !info.category.empty() ? info.category + "s"
                     : !info.object.empty() ? info.object + "s"
                                            : (what_param == "persons" ? std::string("people") : std::string("objects"));
  if (what_param == "persons") what = info.person.empty() ? std::string("people") : describe_person(info.person) + "s";
  return "count the " + what + place_phrase("at", info.location);
}
std::string describe_step_words(const tasks::TaskInfo& info) {
  return "find the " + tasks::parameter_or(info.parameters, "property") + " " +
         (info.category.empty() ? std::string("object") : info.category) + place_phrase("on", info.location);
}

}  // namespace

TaskRules count_rules() { return {"count", plan_observation, count_frame, count_step, nullptr}; }
TaskRules describe_rules() { return {"describe", plan_observation, describe_frame_words, describe_step_words, nullptr}; }

}  // namespace errand::planner::rules
