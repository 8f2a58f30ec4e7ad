#pragma once
// Rules shared by validation and updates (private to errand_world).

#include <vector>

#include "errand/common/error.hpp"
#include "errand/world/world.hpp"

namespace errand::world {

// How far (metres) a door's passage may lie from the walls of the rooms it joins: semantic
// outlines are drawn by hand, often along the middle of walls that are 10-20 cm thick.
inline constexpr double door_tolerance = 0.15;

// Whether the location is a door of the home (entrance, exit): those may stand outside rooms.
[[nodiscard]] bool is_door_of_home(const World& world, const Location& location);

// unknown_reference, not_placeable and object_without_place for one object.
[[nodiscard]] std::vector<Diagnostic> object_placement_problems(const World& world, const Object& object);

}  // namespace errand::world
