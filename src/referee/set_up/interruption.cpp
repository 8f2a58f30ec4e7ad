// The referee's set-up for stop and continue said inside a command: nothing to check (the task
// planner obeys them while it runs; said inside a command they interrupt nothing).
#include "scenario_builder.hpp"

namespace errand::referee::setup {

SetUpRules stop_set_up() {
  return {.type = "stop", .set_up = &ScenarioBuilder::set_up_nothing, .interrupts = true};
}
SetUpRules continue_set_up() {
  return {.type = "continue", .set_up = &ScenarioBuilder::set_up_nothing, .interrupts = true};
}

}  // namespace errand::referee::setup
