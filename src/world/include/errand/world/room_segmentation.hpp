#pragma once
// Room proposals for a recorded map: splits the free space of an occupancy grid into rooms, with
// doors where two rooms meet. `errand world new --segment` and `errand world segment` use it.
//
// The method is the contour-based decomposition of Fermin-Leon, Neira and Castellanos ("Incremental
// contour-based topological segmentation for robot exploration", ICRA 2017, the DuDe method):
// the free space is cut at the concave corners of its contour, each cut running from a wall's end
// or corner to the nearest wall it faces, and pieces too small to be rooms are merged back. The
// morphological and Voronoi methods compared by Bormann et al. (ICRA 2016) split only where the
// free space narrows; a wing that opens onto a hall through an opening wider than itself (the
// AWS small house's east wing: a 6.3 m opening onto a 4.5 m wide wing) never narrows, so they keep
// it in the hall. Walls' ends and corners say where a person sees the room change. Before cutting,
// furniture is taken out of the map: obstacles that stand free of the walls and are smaller than
// `max_furniture_area` count as floor, as Bormann et al. do for their furnished maps.
//
// Runs in time linear in the cells plus (corners x cut length), bounded on any input: noise has no
// free region big enough and yields no room, with the reason.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/world/entities.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::world {

struct SegmentationOptions {
  double min_room_area = 3.0;       // m2; smaller pieces merge into the neighbour they share most wall with
  double min_region_area = 1.0;     // m2; free areas apart from the rest and smaller than this are ignored
  double max_furniture_area = 6.0;  // m2; obstacles standing free of the walls up to this size are furniture
  double corner_window = 0.4;       // m; half the side of the square that tells a corner from a wall
  double max_cut_length = 8.0;      // m; the widest opening still read as the boundary of two rooms
  double min_room_width = 0.6;      // m; free strips nowhere this wide (between double walls) are no rooms
  // Called as each of the `segmentation_stages` begins ("floor", "furniture", "cuts", ...), so a
  // command can show progress on a large map; may be empty.
  std::function<void(std::string_view stage)> on_stage;
};

inline constexpr std::size_t segmentation_stages = 7;

struct Segmentation {
  std::vector<Room> rooms;              // room_1, room_2 ... with category "room"
  std::vector<Door> doors;              // door_1 ... where two rooms meet
  std::vector<std::int32_t> labels;     // per cell (as OccupancyGrid::cells()): room index, -1 none
  std::size_t free_cells = 0;           // the grid's free cells
  std::size_t free_cells_in_rooms = 0;  // of which inside a room's outline
  std::string reason;                   // why there is no or only one room; empty otherwise
};

[[nodiscard]] Segmentation segment_rooms(const OccupancyGrid& grid, const SegmentationOptions& options = {});

// The proposals' ids (room_1, door_1, ...) give way to ids the world already uses for other
// entities (an arena's unplaced kitchen, furniture called door_1, ...): a clashing proposal
// takes the next free number, and its name ("room 5") follows its id.
void avoid_taken_ids(Segmentation& proposal, const SemanticMap& world);

// How many of the grid's free cells lie inside one of the outlines (cell centres).
[[nodiscard]] std::size_t free_cells_covered(const OccupancyGrid& grid, const std::vector<Room>& rooms);

}  // namespace errand::world
