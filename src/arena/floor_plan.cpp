#include "errand/arena/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace errand::arena {

using world::Box2;
using world::Point2;
using world::Polygon;

double WallSegment::length() const { return world::distance(from, to); }
Point2 WallSegment::midpoint() const { return {(from.x + to.x) / 2, (from.y + to.y) / 2}; }

std::size_t FloorPlan::owner(GridCell cell) const {
  if (cell.column >= columns() || cell.row >= rows()) return no_room;
  return owners[cell.row * columns() + cell.column];
}

Box2 FloorPlan::bounds() const {
  Box2 box{{0, 0}, {0, 0}};
  bool first = true;
  for (const auto& room : rooms) {
    Box2 room_box = world::bounding_box(room.outline);
    if (first) {
      box = room_box;
      first = false;
      continue;
    }
    box.min.x = std::min(box.min.x, room_box.min.x);
    box.min.y = std::min(box.min.y, room_box.min.y);
    box.max.x = std::max(box.max.x, room_box.max.x);
    box.max.y = std::max(box.max.y, room_box.max.y);
  }
  return box;
}

namespace {

struct Vertex {
  std::size_t column = 0;
  std::size_t row = 0;
  auto operator<=>(const Vertex&) const = default;
};

// The outline of a set of grid cells that forms one simply connected shape without pinch
// points (rectangles and Ls): the cell sides that no other cell of the set shares, chained
// counter-clockwise, with collinear sides merged.
Polygon outline_of(const std::vector<GridCell>& cells, const std::vector<double>& xs, const std::vector<double>& ys) {
  std::map<std::pair<Vertex, Vertex>, int> edges;
  for (const auto& cell : cells) {
    Vertex corners[4] = {{cell.column, cell.row},
                         {cell.column + 1, cell.row},
                         {cell.column + 1, cell.row + 1},
                         {cell.column, cell.row + 1}};
    for (int i = 0; i < 4; ++i) {
      auto edge = std::pair{corners[i], corners[(i + 1) % 4]};
      auto reverse = std::pair{edge.second, edge.first};
      if (edges.erase(reverse) == 0) edges.emplace(edge, 0);
    }
  }
  std::map<Vertex, Vertex> next;
  for (const auto& [edge, unused] : edges) next[edge.first] = edge.second;
  std::vector<Vertex> loop;
  Vertex start = next.begin()->first;
  Vertex at = start;
  do {
    loop.push_back(at);
    at = next.at(at);
  } while (!(at == start) && loop.size() <= next.size());
  // Keep only the corners where the direction turns.
  Polygon outline;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vertex& prev = loop[(i + loop.size() - 1) % loop.size()];
    const Vertex& here = loop[i];
    const Vertex& after = loop[(i + 1) % loop.size()];
    bool straight = (prev.column == here.column && here.column == after.column) ||
                    (prev.row == here.row && here.row == after.row);
    if (!straight) outline.push_back({xs[here.column], ys[here.row]});
  }
  return outline;
}

std::vector<double> edges_of(const std::vector<double>& sizes) {
  std::vector<double> edges{0.0};
  for (double size : sizes) edges.push_back(edges.back() + size);
  return edges;
}

// The cell shapes a room may take from an anchor cell (its lowest row, leftmost of that row's
// cells), as offsets; rows above are not yet filled, so shapes reach right and up.
struct Offset {
  int column = 0;
  int row = 0;
};
const std::vector<std::vector<Offset>> two_cell_shapes = {{{0, 0}, {1, 0}}, {{0, 0}, {0, 1}}};
const std::vector<std::vector<Offset>> l_shapes = {{{0, 0}, {1, 0}, {0, 1}},
                                                   {{0, 0}, {1, 0}, {1, 1}},
                                                   {{0, 0}, {0, 1}, {1, 1}},
                                                   {{0, 0}, {0, 1}, {-1, 1}}};

}  // namespace

FloorPlan plan_rooms(const std::vector<double>& column_widths, const std::vector<double>& row_heights,
                     std::size_t room_count, const RoomShapeChances& shapes, Random& random) {
  const std::size_t columns = column_widths.size();
  const std::size_t rows = row_heights.size();
  if (columns * rows < room_count) throw std::invalid_argument("the grid has fewer cells than the home has rooms");
  FloorPlan plan;
  plan.column_edges = edges_of(column_widths);
  plan.row_edges = edges_of(row_heights);
  plan.owners.assign(columns * rows, no_room);
  std::size_t free_cells = columns * rows;

  auto try_shape = [&](GridCell anchor, const std::vector<Offset>& shape, std::vector<GridCell>& cells) {
    cells.clear();
    for (const auto& offset : shape) {
      auto column = static_cast<long long>(anchor.column) + offset.column;
      auto row = static_cast<long long>(anchor.row) + offset.row;
      if (column < 0 || row < 0 || column >= static_cast<long long>(columns) || row >= static_cast<long long>(rows)) {
        return false;
      }
      GridCell cell{static_cast<std::size_t>(column), static_cast<std::size_t>(row)};
      if (plan.owner(cell) != no_room) return false;
      cells.push_back(cell);
    }
    return true;
  };
  // Try the shapes of one family starting at a random one.
  auto try_family = [&](GridCell anchor, const std::vector<std::vector<Offset>>& family, std::vector<GridCell>& cells) {
    std::size_t first = random.below(family.size());
    for (std::size_t k = 0; k < family.size(); ++k) {
      if (try_shape(anchor, family[(first + k) % family.size()], cells)) return true;
    }
    return false;
  };

  std::vector<GridCell> cells;
  for (std::size_t row = 0; row < rows && plan.rooms.size() < room_count; ++row) {
    for (std::size_t column = 0; column < columns && plan.rooms.size() < room_count; ++column) {
      GridCell anchor{column, row};
      if (plan.owner(anchor) != no_room) continue;
      std::size_t rooms_after = room_count - plan.rooms.size() - 1;
      double draw = random.unit();
      bool placed = false;
      // A bigger room may only take cells the remaining rooms can spare.
      if (draw < shapes.three_cell_l && free_cells >= 3 + rooms_after) placed = try_family(anchor, l_shapes, cells);
      if (!placed && draw < shapes.three_cell_l + shapes.two_cells && free_cells >= 2 + rooms_after) {
        placed = try_family(anchor, two_cell_shapes, cells);
      }
      if (!placed) cells = {anchor};
      PlannedRoom room;
      room.cells = cells;
      for (const auto& cell : cells) plan.owners[cell.row * columns + cell.column] = plan.rooms.size();
      free_cells -= cells.size();
      room.outline = outline_of(cells, plan.column_edges, plan.row_edges);
      plan.rooms.push_back(std::move(room));
    }
  }
  return plan;
}

namespace {

// The side of `cell` towards its neighbour in direction (dc, dr).
WallSegment cell_side(const FloorPlan& plan, GridCell cell, int dc, int dr) {
  double x0 = plan.column_edges[cell.column];
  double x1 = plan.column_edges[cell.column + 1];
  double y0 = plan.row_edges[cell.row];
  double y1 = plan.row_edges[cell.row + 1];
  if (dc == 1) return {{x1, y0}, {x1, y1}};
  if (dc == -1) return {{x0, y1}, {x0, y0}};
  if (dr == 1) return {{x1, y1}, {x0, y1}};
  return {{x0, y0}, {x1, y0}};
}

constexpr int directions[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};

std::size_t neighbour_owner(const FloorPlan& plan, GridCell cell, int dc, int dr) {
  if ((dc < 0 && cell.column == 0) || (dr < 0 && cell.row == 0)) return no_room;
  return plan.owner({cell.column + static_cast<std::size_t>(static_cast<long long>(dc)),
                     cell.row + static_cast<std::size_t>(static_cast<long long>(dr))});
}

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

std::vector<WallSegment> shared_walls(const FloorPlan& plan, std::size_t room_a, std::size_t room_b) {
  std::vector<WallSegment> walls;
  if (room_a >= plan.rooms.size()) return walls;
  for (const auto& cell : plan.rooms[room_a].cells) {
    for (const auto& direction : directions) {
      if (neighbour_owner(plan, cell, direction[0], direction[1]) == room_b) {
        walls.push_back(cell_side(plan, cell, direction[0], direction[1]));
      }
    }
  }
  return walls;
}

std::vector<std::pair<std::size_t, std::size_t>> neighbouring_rooms(const FloorPlan& plan) {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t row = 0; row < plan.rows(); ++row) {
    for (std::size_t column = 0; column < plan.columns(); ++column) {
      std::size_t here = plan.owner({column, row});
      if (here == no_room) continue;
      for (std::size_t other : {plan.owner({column + 1, row}), plan.owner({column, row + 1})}) {
        if (other != no_room && other != here) pairs.emplace(std::min(here, other), std::max(here, other));
      }
    }
  }
  return {pairs.begin(), pairs.end()};
}

WallSegment centred_passage(const WallSegment& wall, double width) {
  double length = wall.length();
  if (length <= width) return wall;
  double start = (length - width) / 2;
  Point2 direction{(wall.to.x - wall.from.x) / length, (wall.to.y - wall.from.y) / length};
  return {{wall.from.x + direction.x * start, wall.from.y + direction.y * start},
          {wall.from.x + direction.x * (start + width), wall.from.y + direction.y * (start + width)}};
}

void add_doors(FloorPlan& plan, double door_width, double extra_door_chance, Random& random) {
  auto pairs = neighbouring_rooms(plan);
  for (std::size_t i = pairs.size(); i > 1; --i) std::swap(pairs[i - 1], pairs[random.below(i)]);
  std::vector<std::size_t> parent(plan.rooms.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> joined;
  for (const auto& [a, b] : pairs) {
    std::size_t root_a = find_root(parent, a);
    std::size_t root_b = find_root(parent, b);
    bool tree_edge = root_a != root_b;
    if (tree_edge) parent[root_a] = root_b;
    if (tree_edge || random.chance(extra_door_chance)) joined.emplace_back(a, b);
  }
  std::sort(joined.begin(), joined.end());
  for (const auto& [a, b] : joined) {
    auto walls = shared_walls(plan, a, b);
    // The longest piece, and on it a random spot that keeps the door off the corners.
    std::stable_sort(walls.begin(), walls.end(),
                     [](const WallSegment& x, const WallSegment& y) { return x.length() > y.length(); });
    const WallSegment& wall = walls.front();
    double length = wall.length();
    double margin = std::min(0.6, std::max(0.0, (length - door_width) / 2));
    // Centimetres, so that the files errand writes stay readable.
    double start = std::round(random.uniform(margin, std::max(margin, length - margin - door_width)) * 100) / 100;
    Point2 direction{(wall.to.x - wall.from.x) / length, (wall.to.y - wall.from.y) / length};
    WallSegment passage{{wall.from.x + direction.x * start, wall.from.y + direction.y * start},
                        {wall.from.x + direction.x * (start + door_width), wall.from.y + direction.y * (start + door_width)}};
    plan.doors.push_back({a, b, passage});
  }
}

std::vector<OuterWall> outer_walls(const FloorPlan& plan) {
  std::vector<OuterWall> walls;
  for (std::size_t room = 0; room < plan.rooms.size(); ++room) {
    for (const auto& cell : plan.rooms[room].cells) {
      for (const auto& direction : directions) {
        if (neighbour_owner(plan, cell, direction[0], direction[1]) == no_room) {
          walls.push_back({room, cell_side(plan, cell, direction[0], direction[1])});
        }
      }
    }
  }
  return walls;
}

bool boxes_overlap(const Box2& a, const Box2& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

Box2 inflated(const Box2& box, double margin) {
  return {{box.min.x - margin, box.min.y - margin}, {box.max.x + margin, box.max.y + margin}};
}

Polygon box_polygon(const Box2& box) {
  return {{box.min.x, box.min.y}, {box.max.x, box.min.y}, {box.max.x, box.max.y}, {box.min.x, box.max.y}};
}

Box2 passage_keep_out(const WallSegment& passage, double depth) {
  Box2 box{{std::min(passage.from.x, passage.to.x), std::min(passage.from.y, passage.to.y)},
           {std::max(passage.from.x, passage.to.x), std::max(passage.from.y, passage.to.y)}};
  bool vertical = std::abs(passage.from.x - passage.to.x) < std::abs(passage.from.y - passage.to.y);
  if (vertical) return {{box.min.x - depth, box.min.y - 0.2}, {box.max.x + depth, box.max.y + 0.2}};
  return {{box.min.x - 0.2, box.min.y - depth}, {box.max.x + 0.2, box.max.y + depth}};
}

namespace {

double signed_area(const Polygon& polygon) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % polygon.size()];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum / 2;
}

bool box_inside(const Polygon& outline, const Box2& box) {
  // Enough for orthogonal rooms (rectangles and Ls): a box whose four corners are inside such a
  // room cannot reach into its notch, which lies at a corner of the room's bounding box.
  for (const auto& corner : box_polygon(box)) {
    if (!world::covers(outline, corner)) return false;
  }
  return true;
}

}  // namespace

std::vector<std::optional<Polygon>> place_along_walls(const Polygon& room_outline,
                                                      const std::vector<FurnitureSize>& pieces,
                                                      const std::vector<Box2>& keep_out,
                                                      const FurnishingOptions& options) {
  Polygon outline = room_outline;
  if (signed_area(outline) < 0) std::reverse(outline.begin(), outline.end());
  std::vector<std::optional<Polygon>> placed(pieces.size());
  std::vector<Box2> taken;
  const std::size_t walls = outline.size();
  if (walls < 3) return placed;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const FurnitureSize& piece = pieces[i];
    for (std::size_t k = 0; k < walls && !placed[i]; ++k) {
      std::size_t wall = (i + k) % walls;
      const Point2& from = outline[wall];
      const Point2& to = outline[(wall + 1) % walls];
      double length = world::distance(from, to);
      if (length <= 0) continue;
      Point2 along{(to.x - from.x) / length, (to.y - from.y) / length};
      Point2 inward{-along.y, along.x};  // left of the wall: the inside of a counter-clockwise room
      for (double t = options.wall_offset; t + piece.length <= length - options.wall_offset + 1e-9;
           t += options.step) {
        Point2 corners[4];
        for (int c = 0; c < 4; ++c) {
          double s = t + (c == 1 || c == 2 ? piece.length : 0.0);
          double d = options.wall_offset + (c >= 2 ? piece.depth : 0.0);
          corners[c] = {from.x + along.x * s + inward.x * d, from.y + along.y * s + inward.y * d};
        }
        Box2 box{{corners[0].x, corners[0].y}, {corners[0].x, corners[0].y}};
        for (const auto& corner : corners) {
          box.min.x = std::min(box.min.x, corner.x);
          box.min.y = std::min(box.min.y, corner.y);
          box.max.x = std::max(box.max.x, corner.x);
          box.max.y = std::max(box.max.y, corner.y);
        }
        if (!box_inside(outline, box)) continue;
        bool blocked = std::any_of(keep_out.begin(), keep_out.end(), [&](const Box2& k) { return boxes_overlap(k, box); }) ||
                       std::any_of(taken.begin(), taken.end(),
                                   [&](const Box2& other) { return boxes_overlap(inflated(other, options.clearance), box); });
        if (blocked) continue;
        taken.push_back(box);
        auto millimetres = [](double v) { return std::round(v * 1000) / 1000; };
        placed[i] = box_polygon({{millimetres(box.min.x), millimetres(box.min.y)}, {millimetres(box.max.x), millimetres(box.max.y)}});
        break;
      }
    }
  }
  return placed;
}

}  // namespace errand::arena
