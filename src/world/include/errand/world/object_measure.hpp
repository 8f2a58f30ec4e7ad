#pragma once
// The measure behind a property superlative ("the heaviest drink", "the thinnest book"): weight
// for heaviest and lightest, volume for biggest, largest and smallest, thickness for thinnest,
// from the world's sizes and weights. Shared by the simulated robot, which chooses by it, and the
// referee, which checks the choice.

#include <optional>
#include <string_view>

#include "errand/world/entities.hpp"

namespace errand::world {

// Whether errand knows the property ("heaviest", ...).
[[nodiscard]] inline bool is_measured_property(std::string_view property) {
  return property == "heaviest" || property == "lightest" || property == "biggest" || property == "largest" ||
         property == "smallest" || property == "thinnest";
}

// The object's measure for the property, or nothing when the world does not give it (no size,
// no weight) or the property is unknown.
[[nodiscard]] inline std::optional<double> measure_for(std::string_view property, const Object& object) {
  if (property == "heaviest" || property == "lightest") return object.weight;
  if (!object.size) return std::nullopt;
  if (property == "biggest" || property == "largest" || property == "smallest") return object.size->volume();
  if (property == "thinnest") return object.size->thickness();
  return std::nullopt;
}

// Whether the largest measure wins ("heaviest") or the smallest ("lightest").
[[nodiscard]] inline bool largest_wins(std::string_view property) {
  return property == "biggest" || property == "largest" || property == "heaviest";
}

}  // namespace errand::world
