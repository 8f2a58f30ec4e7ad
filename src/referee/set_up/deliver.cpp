// The referee's set-up for deliver: the thing must end with the person said (who is put
// somewhere the robot must find them), or on the place said.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_deliver(const Frame& frame) {
  if (holding_.empty()) {
    scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) +
                                  " (deliver): nothing was taken to deliver");
    return {};
  }
  const std::string name = truth().name_of(holding_);
  if (frame.to_person && frame.to_person->me) {
    auto& check = add_check(CheckKind::object_with_person, frame, "the " + name + " handed to the operator");
    set_object(check, holding_frame_);
    check.count = std::max(1, holding_frame_.quantity);
    check.object_id = holding_;
    check.person.id = "operator";
  } else if (frame.to_person) {
    auto id = ensure_person(*frame.to_person);
    if (id.empty()) return "nobody like " + describe(*frame.to_person) + " can be placed";
    auto& check = add_check(CheckKind::object_with_person, frame,
                            "the " + name + " handed to " + describe(*frame.to_person));
    set_object(check, holding_frame_);
    check.count = std::max(1, holding_frame_.quantity);
    check.object_id = holding_;
    check.person = someone(id, *frame.to_person);
  } else {
    auto id = place_id(frame.to);
    if (id.empty()) return "unknown place '" + frame.to + "'";
    const auto* location = truth().location(id);
    bool in_hand = location != nullptr && !location->placeable;
    // "bring it to the exit": nothing to put it on there, so it stays in the robot's hand.
    auto& check = add_check(in_hand ? CheckKind::object_in_hand : CheckKind::object_on_place, frame,
                            "the " + name + (in_hand ? " carried to the " : " at the ") + frame.to);
    set_object(check, holding_frame_);
    check.count = std::max(1, holding_frame_.quantity);
    check.object_id = holding_;
    check.place_id = id;
    current_place_ = frame.to;
    if (in_hand) return {};
  }
  holding_.clear();
  return {};
}

SetUpRules deliver_set_up() {
  return {.type = "deliver",
          .set_up = &ScenarioBuilder::set_up_deliver,
          .checks_quantities = true,
          .undone = Undone::thing_handled,
          .puts_down = PutsDown::hands_over};
}

}  // namespace errand::referee::setup
