#pragma once
// The occupancy grid as the picture the page draws under the semantic layers: an RGBA PNG, one
// pixel per cell, top row first (so north is up), free cells light, occupied cells dark and
// unknown cells transparent so the page's background shows through.

#include <string>

#include "errand/world/occupancy_grid.hpp"

namespace errand::studio {

// The PNG file's bytes; an empty grid gives a 1x1 transparent image.
[[nodiscard]] std::string render_map_png(const world::OccupancyGrid& grid);

}  // namespace errand::studio
