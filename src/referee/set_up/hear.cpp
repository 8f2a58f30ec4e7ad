// The referee's set-up for hear: the robot must listen to the operator.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_hear(const Frame& frame) {
  if (frame.text.empty()) {
    scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) + " (hear): no words expected");
    return {};
  }
  // "hear next task": the operator says it when the robot listens.
  scenario_.heard.push_back(frame.text);
  add_check(CheckKind::heard, frame, "\"" + frame.text + "\"").heard_text = frame.text;
  return {};
}

SetUpRules hear_set_up() {
  return {.type = "hear", .set_up = &ScenarioBuilder::set_up_hear, .evidence = words_heard};
}

}  // namespace errand::referee::setup
