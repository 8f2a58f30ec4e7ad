// The planner's rules for hear: listen for an expected answer ("hear yes"); nothing to listen for
// is refused.
#include "errand/planner/task_rules.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "hear";

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (frame.text.empty()) {
    planning.refuse(type, "no_expected_answer", "I was not told what answer to listen for");
    return;
  }
  tasks::TaskInfo info;
  info.type = type;
  info.text = frame.text;
  planning.add_step(std::move(info));
}

std::string describe_frame(const language::Frame& frame) { return "listen for '" + frame.text + "'"; }
std::string describe(const tasks::TaskInfo& info) { return "listen for '" + info.text + "'"; }

}  // namespace

TaskRules hear_rules() { return {type, plan, describe_frame, describe, nullptr}; }

}  // namespace errand::planner::rules
