// The referee's set-up for navigate: the robot must end at the place said (the operator, for
// "come back to me").
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_navigate(const Frame& frame) {
  if (same_name(frame.to, "me")) {
    auto& check = add_check(CheckKind::reached_place, frame, "the operator");
    check.person.id = "operator";
    return {};
  }
  auto id = place_id(frame.to);
  if (id.empty()) return "unknown place '" + frame.to + "'";
  add_check(CheckKind::reached_place, frame, "the " + frame.to).place_id = id;
  current_place_ = frame.to;
  return {};
}

SetUpRules navigate_set_up() { return {.type = "navigate", .set_up = &ScenarioBuilder::set_up_navigate}; }

}  // namespace errand::referee::setup
