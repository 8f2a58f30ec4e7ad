#pragma once
// Floor plans of errand's imported and generated homes. A home is laid out on a grid of cells
// whose columns and rows have their own widths and heights; each room takes one cell, two cells
// (a longer rectangle) or three (an L). Rooms are numbered in the order of their first cell
// (row by row), so every room touches an earlier one and the rooms form one connected home.
// Doors join neighbouring rooms along their shared wall: a spanning tree of the room graph, so
// every room can be reached, plus some extra doors for loops.

#include <cstddef>
#include <optional>
#include <vector>

#include "errand/common/random.hpp"
#include "errand/world/geometry.hpp"

namespace errand::arena {

struct GridCell {
  std::size_t column = 0;
  std::size_t row = 0;

  friend bool operator==(const GridCell&, const GridCell&) = default;
};

// A straight piece of wall from `from` to `to`.
struct WallSegment {
  world::Point2 from;
  world::Point2 to;

  [[nodiscard]] double length() const;
  [[nodiscard]] world::Point2 midpoint() const;
};

struct PlannedRoom {
  std::vector<GridCell> cells;
  world::Polygon outline;  // counter-clockwise
};

// A door between two rooms: its passage is a piece of their shared wall.
struct PlannedDoor {
  std::size_t room_a = 0;
  std::size_t room_b = 0;
  WallSegment passage;
};

inline constexpr std::size_t no_room = static_cast<std::size_t>(-1);

struct FloorPlan {
  std::vector<double> column_edges;  // x of the column boundaries: columns + 1 values
  std::vector<double> row_edges;     // y of the row boundaries: rows + 1 values
  std::vector<std::size_t> owners;   // room of each cell, row by row; no_room outside the home
  std::vector<PlannedRoom> rooms;
  std::vector<PlannedDoor> doors;

  [[nodiscard]] std::size_t columns() const { return column_edges.empty() ? 0 : column_edges.size() - 1; }
  [[nodiscard]] std::size_t rows() const { return row_edges.empty() ? 0 : row_edges.size() - 1; }
  [[nodiscard]] std::size_t owner(GridCell cell) const;
  [[nodiscard]] world::Box2 bounds() const;
};

struct RoomShapeChances {
  double two_cells = 0.0;    // a rectangle of two cells side by side or one above the other
  double three_cell_l = 0.0; // an L of three cells
};

// Lays out `room_count` rooms on the grid of the given column widths and row heights (metres),
// filling cells row by row. Throws std::invalid_argument when the grid has too few cells.
[[nodiscard]] FloorPlan plan_rooms(const std::vector<double>& column_widths, const std::vector<double>& row_heights,
                                   std::size_t room_count, const RoomShapeChances& shapes, Random& random);

// The shared wall of two rooms as unit pieces (one per pair of touching cells).
[[nodiscard]] std::vector<WallSegment> shared_walls(const FloorPlan& plan, std::size_t room_a, std::size_t room_b);

// Pairs of rooms that share a wall, each pair once (a < b), in a stable order.
[[nodiscard]] std::vector<std::pair<std::size_t, std::size_t>> neighbouring_rooms(const FloorPlan& plan);

// Adds doors of `door_width` metres: a random spanning tree of the neighbour graph plus each other
// neighbouring pair with probability `extra_door_chance`.
void add_doors(FloorPlan& plan, double door_width, double extra_door_chance, Random& random);

// Pieces of the home's outer wall (cell sides with no room behind them), each with the room
// inside it.
struct OuterWall {
  std::size_t room = 0;
  WallSegment wall;
};
[[nodiscard]] std::vector<OuterWall> outer_walls(const FloorPlan& plan);

// A passage of `width` metres centred on a wall piece.
[[nodiscard]] WallSegment centred_passage(const WallSegment& wall, double width);

// ---------------------------------------------------------------------------------------------
// Furniture along the walls of a room.

struct FurnitureSize {
  double length = 1.0;  // along the wall
  double depth = 0.5;   // away from the wall
};

struct FurnishingOptions {
  double wall_offset = 0.1;  // gap between the room outline and the furniture's back
  double clearance = 0.5;    // free space kept between two pieces of furniture
  double step = 0.1;         // how finely positions along a wall are tried
};

// Axis-aligned box test helpers on world::Box2.
[[nodiscard]] bool boxes_overlap(const world::Box2& a, const world::Box2& b);
[[nodiscard]] world::Box2 inflated(const world::Box2& box, double margin);
[[nodiscard]] world::Polygon box_polygon(const world::Box2& box);

// Footprints (counter-clockwise rectangles) for the pieces in order, against the walls of the
// outline, inside it, clear of `keep_out` boxes (door swings) and of each other. A piece that
// does not fit anywhere gets nullopt. Pieces are spread over the walls, one wall after another.
[[nodiscard]] std::vector<std::optional<world::Polygon>> place_along_walls(
    const world::Polygon& outline, const std::vector<FurnitureSize>& pieces, const std::vector<world::Box2>& keep_out,
    const FurnishingOptions& options);

// The box that must stay free in front of and behind a passage (the door's swing and the way
// through it).
[[nodiscard]] world::Box2 passage_keep_out(const WallSegment& passage, double depth);

}  // namespace errand::arena
