// The planner's rules for learn and recognize: the person (or object) in front of the robot. A
// person learned without a name gets the configured default name (default_learn_name).
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

void plan_learn(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  info.type = "learn";
  info.object = frame.object;
  std::string note;
  if (frame.object.empty()) {
    if (frame.person) info.person = to_person_description(*frame.person);
    if (info.person.name.empty()) {
      info.person.name = planning.config().default_learn_name;
      note = "no name given: learned as '" + planning.config().default_learn_name + "'";
    }
  }
  planning.add_step(std::move(info)).note = note;
}

void plan_recognize(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  info.type = "recognize";
  info.object = frame.object;
  if (frame.person) info.person = to_person_description(*frame.person);
  planning.add_step(std::move(info));
}

std::string what_of(const language::Frame& frame) {
  return !frame.object.empty() ? "the " + frame.object : person_in_frame(frame.person);
}

std::string learn_frame(const language::Frame& frame) { return "learn " + what_of(frame); }
std::string recognize_frame(const language::Frame& frame) { return "recognize " + what_of(frame); }

std::string learn_step(const tasks::TaskInfo& info) {
  return "learn " + (!info.object.empty() ? "the " + info.object : describe_person(info.person));
}
std::string recognize_step(const tasks::TaskInfo& info) {
  if (!info.object.empty()) return "recognize the " + info.object;
  return "recognize " + (info.person.empty() ? std::string("the person in front of me") : describe_person(info.person));
}

}  // namespace

TaskRules learn_rules() { return {"learn", plan_learn, learn_frame, learn_step, nullptr}; }
TaskRules recognize_rules() { return {"recognize", plan_recognize, recognize_frame, recognize_step, nullptr}; }

}  // namespace errand::planner::rules
