// The planner's rules for talk: say a text or about a topic ("tell me the time"), to a person
// when one is named (the robot goes to them first). Nothing to say is refused.
// The report the planner adds after an observation (FramePlanning::report_to) and an answer the
// planner gives from what it knows (say_to) are talks too, planned here.
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {

constexpr const char* type = "talk";

}  // namespace

void FramePlanning::report_to(const language::PersonRef& recipient, const std::string& what, const std::string& info_key) {
  if (state().defer_report && recipient.me) {
    // Told when the robot is back with the operator at the end; the belief stays where the
    // observation leaves the robot, so the frames in between are planned from there.
    state().deferred_reports.push_back({frame_index(), recipient, what, info_key});
    return;
  }
  tasks::TaskInfo info;
  info.type = type;
  info.person = meet(recipient, type);
  tasks::set_parameter(info.parameters, "report", what);
  if (!info_key.empty()) tasks::set_parameter(info.parameters, "info", info_key);
  auto& step = add_step(std::move(info), StepOrigin::inserted, "tells what the " + readable(what) + " found");
  step.reports_observation = true;
}

void FramePlanning::say_to(const language::PersonRef& recipient, std::string text, std::string note) {
  tasks::TaskInfo info;
  info.type = type;
  info.person = meet(recipient, type);
  info.text = std::move(text);
  add_step(std::move(info), StepOrigin::command, std::move(note));
}

namespace rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (frame.text.empty() && frame.topic.empty()) {
    planning.refuse(type, "no_text", "I was not told what to say");
    return;
  }
  tasks::TaskInfo info;
  info.type = type;
  info.text = frame.text;
  if (!frame.topic.empty()) tasks::set_parameter(info.parameters, "topic", frame.topic);
  if (frame.to_person) info.person = planning.meet(*frame.to_person, type, "");
  planning.add_step(std::move(info));
}

std::string describe_frame(const language::Frame& frame) {
  std::string what = !frame.text.empty() ? "'" + frame.text + "'" : readable(frame.topic);
  return "tell " + what + (frame.to_person ? " to " + person_in_frame(frame.to_person) : std::string());
}

std::string describe(const tasks::TaskInfo& info) {
  const auto person = info.person.me ? std::string("you") : describe_person(info.person);
  const auto report = tasks::parameter_or(info.parameters, "report");
  if (!report.empty()) return "tell " + person + " what the " + readable(report) + " found";
  std::string what = !info.text.empty() ? "'" + info.text + "'" : readable(tasks::parameter_or(info.parameters, "topic"));
  return "say " + what + (info.person.empty() ? std::string() : " to " + person);
}

}  // namespace

TaskRules talk_rules() {
  return {.type = type, .plan = plan, .describe_frame = describe_frame, .describe = describe, .with_person = true};
}

}  // namespace rules

}  // namespace errand::planner
