// The referee's set-up for wait: the robot must wait where it was told, for whom or as long as
// it was told.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

// "Wait for Jane at the entrance": Jane is somewhere else and comes; "wait here for two
// minutes": as long as said.
std::string ScenarioBuilder::set_up_wait(const Frame& frame) {
  std::string place = frame.at.empty() || same_name(frame.at, "here") ? current_place_ : frame.at;
  auto id = place.empty() ? std::string() : place_id(place);
  if (frame.wait_for && !frame.wait_for->me) {
    auto who = *frame.wait_for;
    who.at.clear();
    auto person = ensure_person(who);
    if (person.empty()) return "nobody like " + describe(who) + " can be placed";
    auto& check = add_check(CheckKind::waited, frame, describe(who));
    check.person = someone(person, who);
    check.place_id = id;
    if (!id.empty()) (void)move_person_elsewhere(person, id);
    return {};
  }
  auto& check = add_check(CheckKind::waited, frame,
                          frame.wait_for ? "the operator" : std::to_string(frame.seconds) + " s");
  if (frame.wait_for) check.person.id = "operator";
  check.seconds = frame.seconds;
  check.place_id = id;
  return {};
}

SetUpRules wait_set_up() {
  return {.type = "wait", .set_up = &ScenarioBuilder::set_up_wait, .evidence = waited_for};
}

}  // namespace errand::referee::setup
