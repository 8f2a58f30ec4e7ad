// The referee's set-up for count: the things or people to count are placed, and the robot must
// tell the number the truth holds.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_count(const Frame& frame) {
  auto place = frame.at.empty() ? current_place_ : frame.at;
  auto id = place_id(place);
  if (id.empty()) return "no place '" + place + "' to count at";
  close_place(id);
  std::size_t count = 0;
  if (frame.what == "persons") {
    PersonRef description = frame.person.value_or(PersonRef{});
    description.at = place;
    // At least one person fits; a second one sometimes, so counts are not always 1.
    std::size_t wanted_people = 1 + random_() % 2;
    for (std::size_t i = 0; i < wanted_people; ++i) {
      auto copy = description;
      copy.name = "";
      people_.clear();  // each counted person is another one
      ensure_person(copy);
    }
    for (const auto& person : truth().semantic().people) {
      if (person.id == "operator") continue;
      const auto* room = truth().room_at(person.position.position());
      bool here = person.location == id || (room != nullptr && room->id == id);
      if (!truth().location(id) && !(room != nullptr && room->id == id)) here = false;
      bool counted =
          here && (!frame.person ||
                   ((frame.person->pose.empty() || same_name(frame.person->pose, person.pose)) &&
                    (frame.person->gesture.empty() || same_name(frame.person->gesture, person.gesture)) &&
                    (!frame.person->clothing || wears(person, *frame.person->clothing))));
      count += counted ? 1 : 0;
      if (counted) name_person(person.id);
    }
  } else {
    if (ensure_object(frame.object, frame.category, place, false).empty())
      return "nothing to count can be put on the " + place;
    for (const auto& object : truth().semantic().objects) {
      if (object_matches(object, frame.object, frame.category) && at_place(object, place)) {
        ++count;
        name_object(object.id);
      }
    }
  }
  auto& check =
      add_check(CheckKind::said_to, frame, "the true count (" + std::to_string(count) + ") to the operator");
  check.phrases = {count == 1 ? "there is 1" : "there are " + std::to_string(count)};
  check.person.id = "operator";
  return {};
}

SetUpRules count_set_up() {
  return {
      .type = "count", .set_up = &ScenarioBuilder::set_up_count, .evidence = objects_counted, .looks = true};
}

}  // namespace errand::referee::setup
