// The planner's rules for stop and continue: they interrupt a running command (the task planner
// obeys them while it runs one); said inside a command, they have nothing to interrupt.
#include "errand/planner/task_rules.hpp"

namespace errand::planner::rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) {
  planning.refuse(
      frame.task, "interruption_in_command",
      "'" + frame.task + "' interrupts a running command; said inside a command it has nothing to interrupt");
}

}  // namespace

TaskRules stop_rules() { return {.type = "stop", .plan = plan, .interrupts = Interrupt::stop}; }
TaskRules continue_rules() {
  return {.type = "continue", .plan = plan, .interrupts = Interrupt::continue_task};
}

}  // namespace errand::planner::rules
