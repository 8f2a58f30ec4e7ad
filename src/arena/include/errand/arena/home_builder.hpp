#pragma once
// Turns a recipe of a home (rooms with their furniture, doors of the home, objects, people) into
// a world errand can load: a floor plan of rooms side by side with doors between neighbours,
// furniture along the walls inside its room, each object on a placeable location where its
// category is usually found, people spread over the rooms at free spots with deterministic
// poses, gestures and clothing, and the occupancy grid drawn from all of it. The RoboCup importer
// and the procedural generator both build their homes with it; the same recipe and seed always
// give the same home.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "errand/arena/floor_plan.hpp"
#include "errand/arena/property_table.hpp"
#include "errand/common/error.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/entities.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::arena {

struct FurnitureRecipe {
  std::string name;      // display name, unique in the home ("sink 2")
  std::string kind;      // what category_places and usual places refer to ("sink"); the name when empty
  std::string category;  // knowledge-base category
  bool placeable = false;
};

struct RoomRecipe {
  std::string name;
  std::string category = "room";
  std::vector<FurnitureRecipe> furniture;
};

struct ObjectRecipe {
  std::string name;
  std::string category;  // knowledge-base category
};

struct HomeRecipe {
  std::string name;
  std::vector<RoomRecipe> rooms;
  std::vector<std::string> home_doors;  // on the outer wall ("entrance", "exit")
  std::vector<ObjectRecipe> objects;
  std::vector<std::string> people;
  // Object category -> the furniture kinds its objects go on, in order of preference.
  std::map<std::string, std::vector<std::string>> category_places;
};

struct LayoutOptions {
  std::uint64_t seed = 0;
  // The grid the rooms are laid on; empty: about square, 4 m x 3.5 m cells, one cell per room.
  std::vector<double> column_widths;
  std::vector<double> row_heights;
  RoomShapeChances shapes;
  double door_width = 0.9;
  double extra_door_chance = 0.25;  // doors beyond those that connect every room
  // Importer: widen a room's column and row until all its furniture fits. Generator: furniture
  // that does not fit is left out (and reported in notes only when `report_dropped`).
  bool grow_rooms_to_fit = false;
  bool report_dropped = false;
  std::size_t max_grid_cells = 4000;  // the grid's longer side; coarser cells for bigger homes
};

struct BuiltHome {
  world::SemanticMap map;
  world::OccupancyGrid grid;
  std::vector<Diagnostic> notes;  // what was inferred or left out, as warnings
};

// `knowledge` must know every category of the recipe (the default knowledge base plus the arena's
// own categories); it decides which volumes a location has (on, in) and the sizes' fallbacks.
// Throws std::invalid_argument for a recipe without rooms.
[[nodiscard]] BuiltHome build_home(const HomeRecipe& recipe, const knowledge::KnowledgeBase& knowledge,
                                   const PropertyTable& properties, const LayoutOptions& options);

// "Living Room 2" -> "living_room_2": lower case, spaces and punctuation to '_'.
[[nodiscard]] std::string id_from_name(std::string_view name);

}  // namespace errand::arena
