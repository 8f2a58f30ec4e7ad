// The referee's set-up for describe: the objects to compare are placed, and the robot must name
// the one with the property asked for.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_describe(const Frame& frame) {
  auto place = frame.at.empty() ? current_place_ : frame.at;
  auto location = placeable_location_at(place);
  if (location.empty()) return "no place '" + place + "' to look at";
  close_place(place_id(place));
  if (ensure_object(frame.object, frame.category, place, false).empty())
    return "nothing to compare can be put on the " + place;
  auto property = normalize_name(frame.property);
  bool largest = property == "biggest" || property == "largest" || property == "heaviest";
  auto measure = [&](const Object& object) -> std::optional<double> {
    if (property == "heaviest" || property == "lightest") return object.weight;
    if (!object.size) return std::nullopt;
    if (property == "thinnest") return object.size->thickness();
    return object.size->volume();
  };
  const Object* best = nullptr;
  double best_value = 0.0;
  for (const auto& object : truth().semantic().objects) {
    if (!at_place(object, place) || !object_matches(object, "", frame.category)) continue;
    name_object(object.id);
    auto value = measure(object);
    if (!value) continue;
    if (!best || (largest ? *value > best_value : *value < best_value)) {
      best = &object;
      best_value = *value;
    }
  }
  if (best == nullptr) return "nothing measurable on the " + place;
  auto& check = add_check(CheckKind::said_to, frame,
                          "the " + frame.property + " is the " + best->name + ", to the operator");
  check.phrases = {"is the " + best->name};
  check.person.id = "operator";
  return {};
}

SetUpRules describe_set_up() {
  return {.type = "describe", .set_up = &ScenarioBuilder::set_up_describe, .looks = true};
}

}  // namespace errand::referee::setup
