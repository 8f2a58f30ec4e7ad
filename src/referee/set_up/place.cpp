// The referee's set-up for place: the thing the robot holds must end on the place said.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_place(const Frame& frame) {
  auto id = place_id(frame.on);
  if (id.empty()) return "unknown place '" + frame.on + "'";
  if (!holding_.empty()) {
    auto& check = add_check(CheckKind::object_on_place, frame,
                            "the " + truth().name_of(holding_) + " on the " + frame.on);
    set_object(check, holding_frame_);
    check.count = std::max(1, holding_frame_.quantity);
    check.object_id = holding_;
    check.place_id = id;
  } else {
    scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) +
                                  " (place): nothing was taken to put down");
  }
  holding_.clear();
  current_place_ = frame.on;
  return {};
}

SetUpRules place_set_up() {
  return {.type = "place",
          .set_up = &ScenarioBuilder::set_up_place,
          .checks_quantities = true,
          .undone = Undone::thing_handled,
          .puts_down = PutsDown::on_place};
}

}  // namespace errand::referee::setup
