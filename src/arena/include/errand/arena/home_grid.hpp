#pragma once
// The occupancy grid of an imported or generated home, drawn from its semantic layers: rooms are
// free space, their outlines walls, door passages gaps in the walls, furniture footprints
// obstacles, and everything outside the home unknown, as in a map Nav2's map_saver would save.

#include <cstddef>
#include <vector>

#include "errand/arena/floor_plan.hpp"
#include "errand/world/entities.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::arena {

struct HomeGridOptions {
  double resolution = 0.05;      // metres per cell
  double wall_thickness = 0.1;   // walls are drawn centred on the room outlines
  double margin = 1.0;           // unknown border around the home
  double outer_apron = 0.8;      // free ground kept outside a door of the home
};

// The coarsest of 5 cm, 10 cm, 20 cm, 25 cm, 50 cm, 1 m ... that keeps the grid within
// `max_cells` cells on its longer side, so that huge homes keep a grid of sane size.
[[nodiscard]] double resolution_for(const world::Box2& bounds, std::size_t max_cells = 4000);

// The walls are as thick as a cell, and at least 10 cm.
[[nodiscard]] double wall_thickness_for(double resolution);

// `inner_passages` are the doors between rooms, `outer_passages` the doors of the home.
[[nodiscard]] world::OccupancyGrid draw_home_grid(const world::SemanticMap& map,
                                                  const std::vector<WallSegment>& inner_passages,
                                                  const std::vector<WallSegment>& outer_passages,
                                                  const HomeGridOptions& options);

}  // namespace errand::arena
