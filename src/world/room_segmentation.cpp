// Room proposals: contour-based decomposition of a map's free space (see room_segmentation.hpp).
#include "errand/world/room_segmentation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace errand::world {

namespace {

using Mask = std::vector<std::uint8_t>;
constexpr std::int32_t none = -1;

// The cells of the grid as a plain w x h raster (index y * w + x, row 0 at the bottom).
struct Raster {
  std::size_t w = 0;
  std::size_t h = 0;
  [[nodiscard]] std::size_t size() const { return w * h; }
  [[nodiscard]] std::size_t at(std::size_t x, std::size_t y) const { return y * w + x; }
};

// Connected components of the set cells; 4- or 8-connected. Returns a label per cell (none
// elsewhere) and the size of each component.
std::vector<std::int32_t> components(const Mask& mask, Raster r, bool eight,
                                     std::vector<std::size_t>& sizes) {
  std::vector<std::int32_t> labels(r.size(), none);
  std::vector<std::size_t> queue;
  sizes.clear();
  for (std::size_t start = 0; start < r.size(); ++start) {
    if (!mask[start] || labels[start] != none) continue;
    auto label = static_cast<std::int32_t>(sizes.size());
    sizes.push_back(0);
    queue.assign(1, start);
    labels[start] = label;
    while (!queue.empty()) {
      std::size_t cell = queue.back();
      queue.pop_back();
      ++sizes.back();
      std::size_t x = cell % r.w;
      std::size_t y = cell / r.w;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          if ((dx < 0 && x == 0) || (dy < 0 && y == 0) || (dx > 0 && x + 1 == r.w) ||
              (dy > 0 && y + 1 == r.h))
            continue;
          std::size_t next = (y + static_cast<std::size_t>(static_cast<std::ptrdiff_t>(dy))) * r.w + x +
                             static_cast<std::size_t>(static_cast<std::ptrdiff_t>(dx));
          if (mask[next] && labels[next] == none) {
            labels[next] = label;
            queue.push_back(next);
          }
        }
      }
    }
  }
  return labels;
}

// Summed-area table of a mask weighted by `weight(x, y)`, (w+1) x (h+1).
template <typename Weight>
std::vector<std::int64_t> summed_area(const Mask& mask, Raster r, Weight weight) {
  std::vector<std::int64_t> table((r.w + 1) * (r.h + 1), 0);
  for (std::size_t y = 0; y < r.h; ++y) {
    std::int64_t row = 0;
    for (std::size_t x = 0; x < r.w; ++x) {
      row += mask[r.at(x, y)] ? weight(x, y) : 0;
      table[(y + 1) * (r.w + 1) + x + 1] = table[y * (r.w + 1) + x + 1] + row;
    }
  }
  return table;
}

std::int64_t window_sum(const std::vector<std::int64_t>& table, Raster r, std::size_t x0, std::size_t y0,
                        std::size_t x1, std::size_t y1) {  // inclusive-exclusive [x0, x1) x [y0, y1)
  std::size_t stride = r.w + 1;
  return table[y1 * stride + x1] - table[y0 * stride + x1] - table[y1 * stride + x0] +
         table[y0 * stride + x0];
}

// A corner of the walls: where a cut may start, and the direction it looks in (cells).
struct Corner {
  std::size_t x = 0;
  std::size_t y = 0;
  double dx = 0.0;
  double dy = 0.0;
  double score = 0.0;
};

// Obstacle cells beside the floor where the walls end or turn outwards: the floor fills most of
// the square around them, and the wall's cells lie to one side (a thin wall's middle has floor on
// two sides too, but its cells lie around it evenly).
std::vector<Corner> find_corners(const Mask& floor, Raster r, std::size_t half) {
  auto count = summed_area(floor, r, [](std::size_t, std::size_t) { return 1; });
  Mask wall(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) wall[i] = floor[i] ? 0 : 1;
  auto wall_count = summed_area(wall, r, [](std::size_t, std::size_t) { return 1; });
  auto wall_x = summed_area(wall, r, [](std::size_t x, std::size_t) { return static_cast<std::int64_t>(x); });
  auto wall_y = summed_area(wall, r, [](std::size_t, std::size_t y) { return static_cast<std::int64_t>(y); });
  const double window = static_cast<double>((2 * half + 1) * (2 * half + 1));
  std::vector<double> score(r.size(), 0.0);
  std::vector<std::array<double, 2>> away(r.size());
  Mask candidate(r.size(), 0);
  for (std::size_t y = 0; y < r.h; ++y) {
    for (std::size_t x = 0; x < r.w; ++x) {
      std::size_t i = r.at(x, y);
      if (floor[i]) continue;
      bool edge = (x > 0 && floor[i - 1]) || (x + 1 < r.w && floor[i + 1]) || (y > 0 && floor[i - r.w]) ||
                  (y + 1 < r.h && floor[i + r.w]);
      if (!edge) continue;
      std::size_t x0 = x >= half ? x - half : 0;
      std::size_t y0 = y >= half ? y - half : 0;
      std::size_t x1 = std::min(r.w, x + half + 1);
      std::size_t y1 = std::min(r.h, y + half + 1);
      // Cells beyond the grid count as wall, centred on the cell: they do not shift the centroid
      // sideways much, and keep the floor fraction honest at the border.
      double floor_fraction = static_cast<double>(window_sum(count, r, x0, y0, x1, y1)) / window;
      if (floor_fraction < 0.6) continue;
      auto walls = static_cast<double>(window_sum(wall_count, r, x0, y0, x1, y1));
      double cx = static_cast<double>(window_sum(wall_x, r, x0, y0, x1, y1)) / walls - static_cast<double>(x);
      double cy = static_cast<double>(window_sum(wall_y, r, x0, y0, x1, y1)) / walls - static_cast<double>(y);
      double shift = std::hypot(cx, cy);
      if (shift < 0.35 * static_cast<double>(half)) continue;
      candidate[i] = 1;
      score[i] = shift * floor_fraction;
      away[i] = {-cx / shift, -cy / shift};
    }
  }
  // One corner per cluster of neighbouring candidates: the strongest.
  std::vector<std::size_t> sizes;
  auto clusters = components(candidate, r, true, sizes);
  std::vector<std::size_t> best(sizes.size(), r.size());
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (clusters[i] == none) continue;
    auto& b = best[static_cast<std::size_t>(clusters[i])];
    if (b == r.size() || score[i] > score[b]) b = i;
  }
  std::vector<Corner> corners;
  for (std::size_t i : best) {
    corners.push_back({i % r.w, i / r.w, away[i][0], away[i][1], score[i]});
  }
  return corners;
}

std::vector<std::size_t> cut_cells(const Corner& corner, double end_x, double end_y, const Mask& floor,
                                   Raster r);

// The shortest cut from the corner to the wall it faces, within 40 degrees of its direction.
// Returns the cells of the cut (floor cells only), empty when there is none.
std::vector<std::size_t> cut_from(const Corner& corner, const Mask& floor, Raster r, double min_cells,
                                  double max_cells) {
  constexpr int rays = 33;
  constexpr double spread = 40.0 * 3.14159265358979323846 / 180.0;
  const double base = std::atan2(corner.dy, corner.dx);
  double best_length = max_cells + 1.0;
  std::array<double, 2> best_end{};
  const double sx = static_cast<double>(corner.x) + 0.5;
  const double sy = static_cast<double>(corner.y) + 0.5;
  for (int k = 0; k < rays; ++k) {
    double angle = base - spread + 2.0 * spread * k / (rays - 1);
    double dx = std::cos(angle);
    double dy = std::sin(angle);
    bool left_wall = false;
    for (double t = 0.5; t <= std::min(max_cells, best_length); t += 0.5) {
      double px = sx + t * dx;
      double py = sy + t * dy;
      if (px < 0 || py < 0 || px >= static_cast<double>(r.w) || py >= static_cast<double>(r.h)) break;
      std::size_t i = r.at(static_cast<std::size_t>(px), static_cast<std::size_t>(py));
      if (floor[i]) {
        left_wall = true;
        continue;
      }
      if (!left_wall) {
        if (t > 3.0) break;  // running along its own wall
        continue;
      }
      if (t >= min_cells && t < best_length) {
        best_length = t;
        best_end = {px, py};
      }
      break;
    }
  }
  if (best_length > max_cells) return {};
  return cut_cells(corner, best_end[0], best_end[1], floor, r);
}

std::vector<std::size_t> cut_cells(const Corner& corner, double end_x, double end_y, const Mask& floor,
                                   Raster r) {
  // The floor cells the segment crosses, as a supercover line: a 4-connected flood cannot slip
  // through it.
  std::vector<std::size_t> cells;
  const double sx = static_cast<double>(corner.x) + 0.5;
  const double sy = static_cast<double>(corner.y) + 0.5;
  double ex = end_x - sx;
  double ey = end_y - sy;
  auto steps = static_cast<int>(std::ceil(std::max(std::abs(ex), std::abs(ey)) * 4.0));
  std::size_t last = r.size();
  for (int s = 0; s <= steps; ++s) {
    double px = sx + ex * s / std::max(steps, 1);
    double py = sy + ey * s / std::max(steps, 1);
    std::size_t i = r.at(static_cast<std::size_t>(px), static_cast<std::size_t>(py));
    if (i == last) continue;
    if (last != r.size()) {
      // Close a diagonal step with one of the two cells beside it.
      std::size_t lx = last % r.w;
      std::size_t ly = last / r.w;
      std::size_t x = i % r.w;
      std::size_t y = i / r.w;
      if (lx != x && ly != y && floor[r.at(x, ly)]) cells.push_back(r.at(x, ly));
    }
    if (floor[i]) cells.push_back(i);
    last = i;
  }
  return cells;
}

// Whether the straight line between two wall cells runs over floor only, once it has left the
// first wall and until it reaches the second.
bool clear_between(std::size_t from_x, std::size_t from_y, std::size_t to_x, std::size_t to_y,
                   const Mask& floor, Raster r) {
  double sx = static_cast<double>(from_x) + 0.5;
  double sy = static_cast<double>(from_y) + 0.5;
  double ex = static_cast<double>(to_x) + 0.5 - sx;
  double ey = static_cast<double>(to_y) + 0.5 - sy;
  double length = std::hypot(ex, ey);
  bool left_wall = false;
  for (double t = 0.5; t < length; t += 0.5) {
    std::size_t i =
        r.at(static_cast<std::size_t>(sx + ex * t / length), static_cast<std::size_t>(sy + ey * t / length));
    if (floor[i]) {
      left_wall = true;
    } else if (!left_wall ? t > 3.0 : length - t > 2.0) {
      return false;
    }
  }
  return left_wall;
}

// Corners that face each other across an opening (a door's two jambs, two walls' ends): the
// nearest such partner of each corner, or none.
std::vector<std::size_t> facing_partners(const std::vector<Corner>& corners, const Mask& floor, Raster r,
                                         double min_cells, double max_cells) {
  const double cos_limit = std::cos(40.0 * 3.14159265358979323846 / 180.0);
  std::vector<std::size_t> order(corners.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return corners[a].x < corners[b].x; });
  std::vector<std::size_t> partner(corners.size(), corners.size());
  std::vector<double> best(corners.size(), std::numeric_limits<double>::infinity());
  for (std::size_t ai = 0; ai < order.size(); ++ai) {
    const Corner& a = corners[order[ai]];
    for (std::size_t bi = ai + 1; bi < order.size(); ++bi) {
      const Corner& b = corners[order[bi]];
      if (static_cast<double>(b.x) - static_cast<double>(a.x) > max_cells) break;
      double dx = static_cast<double>(b.x) - static_cast<double>(a.x);
      double dy = static_cast<double>(b.y) - static_cast<double>(a.y);
      double d = std::hypot(dx, dy);
      if (d < min_cells || d > max_cells) continue;
      double cos_a = (a.dx * dx + a.dy * dy) / d;
      double cos_b = -(b.dx * dx + b.dy * dy) / d;
      if (cos_a < cos_limit || cos_b < cos_limit) continue;
      // Near and facing each other squarely: a door's jambs face each other exactly.
      double cost = d / (cos_a * cos_a * cos_b * cos_b);
      if (cost >= best[order[ai]] && cost >= best[order[bi]]) continue;
      if (!clear_between(a.x, a.y, b.x, b.y, floor, r)) continue;
      for (auto [self, other] : {std::pair{order[ai], order[bi]}, std::pair{order[bi], order[ai]}}) {
        if (cost < best[self]) {
          best[self] = cost;
          partner[self] = other;
        }
      }
    }
  }
  // Only pairs that choose each other: a corner whose best partner prefers another is cut to
  // the nearest wall it faces instead.
  for (std::size_t k = 0; k < partner.size(); ++k) {
    if (partner[k] < partner.size() && partner[partner[k]] != k) partner[k] = partner.size();
  }
  return partner;
}

struct UnionFind {
  std::vector<std::size_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t{0}); }
  std::size_t find(std::size_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
};

std::uint64_t vertex_key(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) | static_cast<std::uint32_t>(y);
}

// A room's cells as one 4-connected, hole-free region without cells touching only at a corner,
// so that its boundary is one simple polygon. Works on the region's bounding box (with a one-cell
// margin); `local` is that box's mask.
struct LocalMask {
  std::int64_t x0 = 0;
  std::int64_t y0 = 0;
  Raster r;
  Mask cells;
};

void keep_largest_component(LocalMask& m) {
  std::vector<std::size_t> sizes;
  auto labels = components(m.cells, m.r, false, sizes);
  if (sizes.empty()) return;
  auto largest = static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t i = 0; i < m.cells.size(); ++i) m.cells[i] = labels[i] == largest ? 1 : 0;
}

void fill_holes(LocalMask& m) {
  Mask outside(m.cells.size());
  for (std::size_t i = 0; i < m.cells.size(); ++i) outside[i] = m.cells[i] ? 0 : 1;
  std::vector<std::size_t> sizes;
  auto labels = components(outside, m.r, false, sizes);
  std::vector<bool> touches_border(sizes.size(), false);
  for (std::size_t x = 0; x < m.r.w; ++x) {
    for (std::size_t y : {std::size_t{0}, m.r.h - 1}) {
      if (labels[m.r.at(x, y)] != none) touches_border[static_cast<std::size_t>(labels[m.r.at(x, y)])] = true;
    }
  }
  for (std::size_t y = 0; y < m.r.h; ++y) {
    for (std::size_t x : {std::size_t{0}, m.r.w - 1}) {
      if (labels[m.r.at(x, y)] != none) touches_border[static_cast<std::size_t>(labels[m.r.at(x, y)])] = true;
    }
  }
  for (std::size_t i = 0; i < m.cells.size(); ++i) {
    if (labels[i] != none && !touches_border[static_cast<std::size_t>(labels[i])]) m.cells[i] = 1;
  }
}

// Removes one cell of each pair that touches only at a corner; true when it removed any.
bool remove_pinches(LocalMask& m) {
  bool changed = false;
  for (std::size_t y = 0; y + 1 < m.r.h; ++y) {
    for (std::size_t x = 0; x + 1 < m.r.w; ++x) {
      std::size_t a = m.r.at(x, y);
      std::size_t b = m.r.at(x + 1, y);
      std::size_t c = m.r.at(x, y + 1);
      std::size_t d = m.r.at(x + 1, y + 1);
      if (m.cells[a] && m.cells[d] && !m.cells[b] && !m.cells[c]) {
        m.cells[a] = 0;
        changed = true;
      } else if (m.cells[b] && m.cells[c] && !m.cells[a] && !m.cells[d]) {
        m.cells[b] = 0;
        changed = true;
      }
    }
  }
  return changed;
}

void make_simple(LocalMask& m) {
  for (int round = 0; round < 50; ++round) {
    keep_largest_component(m);
    fill_holes(m);
    if (!remove_pinches(m)) break;
  }
  keep_largest_component(m);
}

// The boundary of a simple region of cells, counter-clockwise, in cell-corner coordinates of the
// whole grid, collinear corners dropped.
std::vector<std::array<std::int64_t, 2>> trace_boundary(const LocalMask& m) {
  std::unordered_map<std::uint64_t, std::array<std::int64_t, 2>> next;
  auto set = [&](std::int64_t x, std::int64_t y) {
    return x >= 0 && y >= 0 && x < static_cast<std::int64_t>(m.r.w) && y < static_cast<std::int64_t>(m.r.h) &&
           m.cells[m.r.at(static_cast<std::size_t>(x), static_cast<std::size_t>(y))];
  };
  std::array<std::int64_t, 2> start{-1, -1};
  for (std::int64_t y = 0; y < static_cast<std::int64_t>(m.r.h); ++y) {
    for (std::int64_t x = 0; x < static_cast<std::int64_t>(m.r.w); ++x) {
      if (!set(x, y)) continue;
      if (!set(x, y - 1)) next[vertex_key(x, y)] = {x + 1, y};
      if (!set(x + 1, y)) next[vertex_key(x + 1, y)] = {x + 1, y + 1};
      if (!set(x, y + 1)) next[vertex_key(x + 1, y + 1)] = {x, y + 1};
      if (!set(x - 1, y)) next[vertex_key(x, y + 1)] = {x, y};
      if (start[0] < 0) start = {x, y};
    }
  }
  std::vector<std::array<std::int64_t, 2>> ring;
  if (start[0] < 0) return ring;
  std::array<std::int64_t, 2> at = start;
  for (std::size_t guard = 0; guard <= next.size(); ++guard) {
    ring.push_back({at[0] + m.x0, at[1] + m.y0});
    auto it = next.find(vertex_key(at[0], at[1]));
    if (it == next.end()) break;
    at = it->second;
    if (at == start) break;
  }
  // Drop corners on a straight line.
  std::vector<std::array<std::int64_t, 2>> corners;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const auto& prev = ring[(i + ring.size() - 1) % ring.size()];
    const auto& here = ring[i];
    const auto& after = ring[(i + 1) % ring.size()];
    std::int64_t cross =
        (here[0] - prev[0]) * (after[1] - here[1]) - (here[1] - prev[1]) * (after[0] - here[0]);
    if (cross != 0) corners.push_back(here);
  }
  return corners;
}

Point2 corner_point(const OccupancyGrid& grid, double gx, double gy) {
  double c = std::cos(grid.origin().yaw);
  double s = std::sin(grid.origin().yaw);
  double x = gx * grid.resolution();
  double y = gy * grid.resolution();
  // Rounded to a micrometre, so that semantic.yaml reads 4.65, not 4.6500000000000021.
  auto tidy = [](double v) { return std::round(v * 1e6) / 1e6; };
  return {tidy(grid.origin().x + c * x - s * y), tidy(grid.origin().y + s * x + c * y)};
}

std::string area_text(double square_metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f m2", square_metres);
  return text;
}

}  // namespace

std::size_t free_cells_covered(const OccupancyGrid& grid, const std::vector<Room>& rooms) {
  std::vector<Box2> boxes;
  for (const auto& room : rooms) boxes.push_back(bounding_box(room.outline));
  std::size_t covered = 0;
  for (std::size_t y = 0; y < grid.height(); ++y) {
    for (std::size_t x = 0; x < grid.width(); ++x) {
      if (grid.state({x, y}) != CellState::free) continue;
      Point2 p = grid.cell_center({x, y});
      for (std::size_t k = 0; k < rooms.size(); ++k) {
        const Box2& b = boxes[k];
        if (p.x < b.min.x || p.x > b.max.x || p.y < b.min.y || p.y > b.max.y) continue;
        if (covers(rooms[k].outline, p)) {
          ++covered;
          break;
        }
      }
    }
  }
  return covered;
}

Segmentation segment_rooms(const OccupancyGrid& grid, const SegmentationOptions& options) {
  Segmentation result;
  const Raster r{grid.width(), grid.height()};
  result.labels.assign(r.size(), none);
  if (r.size() == 0) {
    result.reason = "the map has no cells";
    return result;
  }
  auto stage = [&options](std::string_view name) {
    if (options.on_stage) options.on_stage(name);
  };
  const double cell_area = grid.resolution() * grid.resolution();
  auto cells_of = [&](double square_metres) {
    return static_cast<std::size_t>(std::ceil(square_metres / cell_area));
  };

  stage("floor");
  // 1. The free cells, and the free areas big enough to be part of a home.
  Mask free(r.size(), 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    free[i] = grid.state({i % r.w, i / r.w}) == CellState::free ? 1 : 0;
    result.free_cells += free[i];
  }
  if (result.free_cells == 0) {
    result.reason = "the map has no free cells: nothing was seen as floor";
    return result;
  }
  std::vector<std::size_t> free_sizes;
  auto free_labels = components(free, r, false, free_sizes);
  const std::size_t min_region = std::max<std::size_t>(cells_of(options.min_region_area), 1);
  Mask kept(r.size(), 0);
  std::size_t largest = *std::max_element(free_sizes.begin(), free_sizes.end());
  for (std::size_t i = 0; i < r.size(); ++i) {
    kept[i] =
        free_labels[i] != none && free_sizes[static_cast<std::size_t>(free_labels[i])] >= min_region ? 1 : 0;
  }
  if (largest < min_region) {
    result.reason = "no free area of at least " + area_text(options.min_region_area) + " (the largest of " +
                    std::to_string(free_sizes.size()) + " is " +
                    area_text(static_cast<double>(largest) * cell_area) +
                    "): the map looks like noise, not a home";
    return result;
  }

  stage("furniture");
  // 2. Furniture: obstacles that stand free of the walls, surrounded by kept floor, count as floor.
  Mask floor = kept;
  {
    Mask solid(r.size());
    for (std::size_t i = 0; i < r.size(); ++i) solid[i] = kept[i] ? 0 : 1;
    std::vector<std::size_t> sizes;
    auto labels = components(solid, r, true, sizes);
    std::vector<bool> furniture(sizes.size(), true);
    const std::size_t max_furniture = cells_of(options.max_furniture_area);
    for (std::size_t k = 0; k < sizes.size(); ++k) furniture[k] = sizes[k] <= max_furniture;
    for (std::size_t y = 0; y < r.h; ++y) {
      for (std::size_t x = 0; x < r.w; ++x) {
        std::int32_t label = labels[r.at(x, y)];
        if (label == none) continue;
        bool border = x == 0 || y == 0 || x + 1 == r.w || y + 1 == r.h;
        if (border) furniture[static_cast<std::size_t>(label)] = false;
      }
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (labels[i] != none && furniture[static_cast<std::size_t>(labels[i])]) floor[i] = 1;
    }
  }

  stage("cuts");
  // 3. Cuts from the walls' ends and corners.
  const auto half =
      static_cast<std::size_t>(std::max(2.0, std::round(options.corner_window / grid.resolution())));
  auto corners = find_corners(floor, r, half);
  Mask cut(r.size(), 0);
  const double min_cut = std::max(2.0, 0.5 / grid.resolution());
  const double max_cut = options.max_cut_length / grid.resolution();
  // A corner facing another across an opening is cut to it (a door's jambs, the ends of two
  // walls); any other to the nearest wall it faces.
  auto partners = facing_partners(corners, floor, r, min_cut, max_cut);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Corner& corner = corners[k];
    std::vector<std::size_t> cells;
    if (partners[k] < corners.size()) {
      const Corner& other = corners[partners[k]];
      cells =
          cut_cells(corner, static_cast<double>(other.x) + 0.5, static_cast<double>(other.y) + 0.5, floor, r);
    } else {
      cells = cut_from(corner, floor, r, min_cut, max_cut);
    }
    for (std::size_t i : cells) cut[i] = 1;
  }
  Mask pieces(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) pieces[i] = floor[i] && !cut[i] ? 1 : 0;
  std::vector<std::size_t> piece_sizes;
  auto piece_labels = components(pieces, r, false, piece_sizes);
  const std::size_t n = piece_sizes.size();

  stage("pieces");
  // 4. Pieces join back where a cut did not part two rooms: a piece too small to be a room joins
  //    the neighbour it shares the most cut with; two pieces whose cut is long for the smaller of
  //    them (longer than `cut_ratio` times the side of a square of its area) were parted in the
  //    open, not at a narrowing or a wall's end, and join, the worst such pair first.
  struct Shared {
    std::size_t cells = 0;
    std::array<std::size_t, 4> box{0, 0, 0, 0};  // min x, min y, max x, max y of the cut's cells
  };
  // Cut cells take the piece of a neighbour (breadth first), so that pieces meet along their cuts
  // however many cuts lie side by side.
  {
    std::vector<std::size_t> frontier;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (piece_labels[i] != none) frontier.push_back(i);
    }
    while (!frontier.empty()) {
      std::vector<std::size_t> next;
      for (std::size_t i : frontier) {
        std::size_t x = i % r.w;
        std::size_t y = i / r.w;
        for (std::size_t j :
             {x > 0 ? i - 1 : i, x + 1 < r.w ? i + 1 : i, y > 0 ? i - r.w : i, y + 1 < r.h ? i + r.w : i}) {
          if (j != i && cut[j] && piece_labels[j] == none) {
            piece_labels[j] = piece_labels[i];
            next.push_back(j);
          }
        }
      }
      frontier = std::move(next);
    }
  }
  std::map<std::pair<std::size_t, std::size_t>, Shared> shared;
  auto meet = [&](std::size_t i, std::size_t j) {
    std::int32_t a = piece_labels[i];
    std::int32_t b = piece_labels[j];
    if (a == none || b == none || a == b || (!cut[i] && !cut[j])) return;
    std::size_t x = i % r.w;
    std::size_t y = i / r.w;
    Shared& meeting =
        shared[{static_cast<std::size_t>(std::min(a, b)), static_cast<std::size_t>(std::max(a, b))}];
    meeting.box = meeting.cells == 0
                      ? std::array<std::size_t, 4>{x, y, x, y}
                      : std::array<std::size_t, 4>{std::min(meeting.box[0], x), std::min(meeting.box[1], y),
                                                   std::max(meeting.box[2], x), std::max(meeting.box[3], y)};
    ++meeting.cells;
  };
  for (std::size_t y = 0; y < r.h; ++y) {
    for (std::size_t x = 0; x < r.w; ++x) {
      if (x + 1 < r.w) meet(r.at(x, y), r.at(x + 1, y));
      if (y + 1 < r.h) meet(r.at(x, y), r.at(x, y + 1));
    }
  }
  UnionFind groups(n);
  std::vector<std::size_t> group_size = piece_sizes;
  const std::size_t min_room = cells_of(options.min_room_area);
  constexpr double cut_ratio = 1.5;
  while (true) {
    struct Between {
      std::size_t cells = 0;
      double length = 0.0;  // cells; the longest cut between the two groups
    };
    std::map<std::pair<std::size_t, std::size_t>, Between> between;
    for (const auto& [pair, meeting] : shared) {
      std::size_t a = groups.find(pair.first);
      std::size_t b = groups.find(pair.second);
      if (a == b) continue;
      Between& link = between[{std::min(a, b), std::max(a, b)}];
      link.cells += meeting.cells;
      double length = std::hypot(static_cast<double>(meeting.box[2] - meeting.box[0] + 1),
                                 static_cast<double>(meeting.box[3] - meeting.box[1] + 1));
      link.length = std::max(link.length, length);
    }
    if (between.empty()) break;
    // The smallest group below the size of a room, into its neighbour with the most cut.
    std::size_t from = n;
    std::size_t into = n;
    for (const auto& [pair, link] : between) {
      for (auto [small, other] : {pair, std::pair{pair.second, pair.first}}) {
        if (group_size[small] >= min_room) continue;
        bool smaller = from == n || group_size[small] < group_size[from];
        bool same_more_cut =
            small == from && link.cells > between[{std::min(from, into), std::max(from, into)}].cells;
        if (smaller || same_more_cut) {
          from = small;
          into = other;
        }
      }
    }
    if (from == n) {
      double worst = cut_ratio;
      for (const auto& [pair, link] : between) {
        double side =
            std::sqrt(static_cast<double>(std::min(group_size[pair.first], group_size[pair.second])));
        double ratio = link.length / side;
        if (ratio > worst) {
          worst = ratio;
          from = group_size[pair.first] < group_size[pair.second] ? pair.first : pair.second;
          into = from == pair.first ? pair.second : pair.first;
        }
      }
    }
    if (from == n) break;
    groups.parent[from] = into;
    group_size[into] += group_size[from];
  }

  stage("rooms");
  // 5. Rooms in reading order (top to bottom, left to right): each group at least a region in
  //    size and wide enough somewhere for a person (a strip between a double wall is no room).
  std::vector<std::size_t> depth(r.size(), 0);  // chessboard distance to the nearest non-floor cell
  for (std::size_t y = 0; y < r.h; ++y) {
    for (std::size_t x = 0; x < r.w; ++x) {
      std::size_t i = r.at(x, y);
      if (!floor[i]) continue;
      std::size_t d = std::min(x, y) + 1;
      if (x > 0) d = std::min(d, depth[i - 1] + 1);
      if (y > 0) d = std::min(d, depth[i - r.w] + 1);
      if (x > 0 && y > 0) d = std::min(d, depth[i - r.w - 1] + 1);
      if (x + 1 < r.w && y > 0) d = std::min(d, depth[i - r.w + 1] + 1);
      depth[i] = d;
    }
  }
  for (std::size_t y = r.h; y-- > 0;) {
    for (std::size_t x = r.w; x-- > 0;) {
      std::size_t i = r.at(x, y);
      if (!floor[i]) continue;
      std::size_t d = std::min({depth[i], r.w - x, r.h - y});
      if (x + 1 < r.w) d = std::min(d, depth[i + 1] + 1);
      if (y + 1 < r.h) d = std::min(d, depth[i + r.w] + 1);
      if (x + 1 < r.w && y + 1 < r.h) d = std::min(d, depth[i + r.w + 1] + 1);
      if (x > 0 && y + 1 < r.h) d = std::min(d, depth[i + r.w - 1] + 1);
      depth[i] = d;
    }
  }
  std::vector<std::size_t> group_depth(n, 0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (piece_labels[i] == none) continue;
    std::size_t group = groups.find(static_cast<std::size_t>(piece_labels[i]));
    group_depth[group] = std::max(group_depth[group], depth[i]);
  }
  const auto min_depth =
      static_cast<std::size_t>(std::max(1.0, std::round(options.min_room_width / 2.0 / grid.resolution())));
  std::vector<std::int32_t> room_of_group(n, none);
  std::int32_t rooms = 0;
  for (std::size_t y = r.h; y-- > 0;) {
    for (std::size_t x = 0; x < r.w; ++x) {
      std::int32_t piece = piece_labels[r.at(x, y)];
      if (piece == none) continue;
      std::size_t group = groups.find(static_cast<std::size_t>(piece));
      if (room_of_group[group] == none && group_size[group] >= std::min(min_room, min_region) &&
          group_depth[group] >= min_depth) {
        room_of_group[group] = rooms++;
      }
    }
  }
  auto& labels = result.labels;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (piece_labels[i] != none)
      labels[i] = room_of_group[groups.find(static_cast<std::size_t>(piece_labels[i]))];
  }
  if (rooms == 0) {
    result.reason = "no free area of at least " + area_text(options.min_room_area);
    return result;
  }

  stage("outlines");
  // 6. Outlines.
  std::vector<std::array<std::size_t, 4>> boxes(static_cast<std::size_t>(rooms), {r.w, r.h, 0, 0});
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (labels[i] == none) continue;
    auto& b = boxes[static_cast<std::size_t>(labels[i])];
    std::size_t x = i % r.w;
    std::size_t y = i / r.w;
    b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x), std::max(b[3], y)};
  }
  std::vector<std::int32_t> final_labels(r.size(), none);
  std::vector<Polygon> outlines(static_cast<std::size_t>(rooms));
  for (std::int32_t room = 0; room < rooms; ++room) {
    const auto& b = boxes[static_cast<std::size_t>(room)];
    LocalMask m;
    m.x0 = static_cast<std::int64_t>(b[0]) - 1;
    m.y0 = static_cast<std::int64_t>(b[1]) - 1;
    m.r = {b[2] - b[0] + 3, b[3] - b[1] + 3};
    m.cells.assign(m.r.size(), 0);
    for (std::size_t y = b[1]; y <= b[3]; ++y) {
      for (std::size_t x = b[0]; x <= b[2]; ++x) {
        if (labels[r.at(x, y)] == room) m.cells[m.r.at(x - b[0] + 1, y - b[1] + 1)] = 1;
      }
    }
    make_simple(m);
    // A hole may have been another room: such a room stays out of this one.
    for (std::size_t y = 0; y < m.r.h; ++y) {
      for (std::size_t x = 0; x < m.r.w; ++x) {
        if (!m.cells[m.r.at(x, y)]) continue;
        std::int64_t gx = static_cast<std::int64_t>(x) + m.x0;
        std::int64_t gy = static_cast<std::int64_t>(y) + m.y0;
        std::size_t i = r.at(static_cast<std::size_t>(gx), static_cast<std::size_t>(gy));
        if (labels[i] != none && labels[i] != room) m.cells[m.r.at(x, y)] = 0;
      }
    }
    make_simple(m);
    for (std::size_t y = 0; y < m.r.h; ++y) {
      for (std::size_t x = 0; x < m.r.w; ++x) {
        if (!m.cells[m.r.at(x, y)]) continue;
        std::size_t i = r.at(static_cast<std::size_t>(static_cast<std::int64_t>(x) + m.x0),
                             static_cast<std::size_t>(static_cast<std::int64_t>(y) + m.y0));
        final_labels[i] = room;
        if (free[i]) ++result.free_cells_in_rooms;
      }
    }
    for (const auto& corner : trace_boundary(m)) {
      outlines[static_cast<std::size_t>(room)].push_back(
          corner_point(grid, static_cast<double>(corner[0]), static_cast<double>(corner[1])));
    }
  }
  labels = final_labels;
  for (std::int32_t room = 0; room < rooms; ++room) {
    Room proposal;
    proposal.id = "room_" + std::to_string(room + 1);
    proposal.name = "room " + std::to_string(room + 1);
    proposal.category = "room";
    proposal.proposed = true;
    proposal.outline = std::move(outlines[static_cast<std::size_t>(room)]);
    result.rooms.push_back(std::move(proposal));
  }

  stage("doors");
  // 7. Doors: each run of cell edges where two rooms meet.
  struct Edge {
    std::array<std::int64_t, 4> ends;  // x0 y0 x1 y1 in cell corners
  };
  std::map<std::pair<std::int32_t, std::int32_t>, std::vector<Edge>> meetings;
  for (std::size_t y = 0; y < r.h; ++y) {
    for (std::size_t x = 0; x < r.w; ++x) {
      std::int32_t a = labels[r.at(x, y)];
      if (a == none) continue;
      auto gx = static_cast<std::int64_t>(x);
      auto gy = static_cast<std::int64_t>(y);
      if (x + 1 < r.w) {
        std::int32_t b = labels[r.at(x + 1, y)];
        if (b != none && b != a)
          meetings[{std::min(a, b), std::max(a, b)}].push_back({{gx + 1, gy, gx + 1, gy + 1}});
      }
      if (y + 1 < r.h) {
        std::int32_t b = labels[r.at(x, y + 1)];
        if (b != none && b != a)
          meetings[{std::min(a, b), std::max(a, b)}].push_back({{gx, gy + 1, gx + 1, gy + 1}});
      }
    }
  }
  const double min_passage = 0.3 / grid.resolution();
  // Plain references, not structured bindings: clang 14 (the sanitizer build) cannot capture
  // those in the lambdas below.
  for (const auto& meeting : meetings) {
    const auto& pair = meeting.first;
    const auto& edges = meeting.second;
    // Runs: edges that share a corner.
    UnionFind runs(edges.size());
    std::unordered_map<std::uint64_t, std::size_t> first_at;
    for (std::size_t e = 0; e < edges.size(); ++e) {
      for (int end = 0; end < 2; ++end) {
        auto key = vertex_key(edges[e].ends[2 * end], edges[e].ends[2 * end + 1]);
        auto [it, fresh] = first_at.emplace(key, e);
        if (!fresh) runs.parent[runs.find(e)] = runs.find(it->second);
      }
    }
    std::map<std::size_t, std::vector<std::size_t>> by_run;
    for (std::size_t e = 0; e < edges.size(); ++e) by_run[runs.find(e)].push_back(e);
    for (const auto& by : by_run) {
      const auto& members = by.second;
      if (static_cast<double>(members.size()) < min_passage) continue;
      // The passage: the two ends of the run farthest apart.
      auto point = [&](std::size_t e, int end) {
        return std::array<double, 2>{static_cast<double>(edges[e].ends[2 * end]),
                                     static_cast<double>(edges[e].ends[2 * end + 1])};
      };
      auto farthest = [&](std::array<double, 2> from) {
        std::array<double, 2> best = from;
        double distance = -1.0;
        for (std::size_t e : members) {
          for (int end = 0; end < 2; ++end) {
            auto p = point(e, end);
            double d = std::hypot(p[0] - from[0], p[1] - from[1]);
            if (d > distance) {
              distance = d;
              best = p;
            }
          }
        }
        return best;
      };
      auto a = farthest(point(members.front(), 0));
      auto b = farthest(a);
      Door door;
      door.id = "door_" + std::to_string(result.doors.size() + 1);
      door.name = "door " + std::to_string(result.doors.size() + 1);
      door.room_a = result.rooms[static_cast<std::size_t>(pair.first)].id;
      door.room_b = result.rooms[static_cast<std::size_t>(pair.second)].id;
      door.passage = {corner_point(grid, a[0], a[1]), corner_point(grid, b[0], b[1])};
      // Where the run zigzags too far from the straight line, the door is the run's middle edge.
      const auto& outline_a = result.rooms[static_cast<std::size_t>(pair.first)].outline;
      const auto& outline_b = result.rooms[static_cast<std::size_t>(pair.second)].outline;
      auto on_both = [&](Point2 p) {
        return distance_to_boundary(outline_a, p) <= 0.1 && distance_to_boundary(outline_b, p) <= 0.1;
      };
      if (!on_both(door.passage[0]) || !on_both(door.passage[1]) || !on_both(door.midpoint())) {
        const Edge& middle = edges[members[members.size() / 2]];
        door.passage = {corner_point(
            grid, (static_cast<double>(middle.ends[0]) + static_cast<double>(middle.ends[2])) / 2.0,
            (static_cast<double>(middle.ends[1]) + static_cast<double>(middle.ends[3])) / 2.0)};
        if (!on_both(door.passage[0])) continue;
      }
      result.doors.push_back(std::move(door));
    }
  }
  if (result.rooms.size() == 1) {
    result.reason = "the free space has no wall ends or corners that part it into rooms of at least " +
                    area_text(options.min_room_area);
  }
  return result;
}

void avoid_taken_ids(Segmentation& proposal, const SemanticMap& world) {
  std::set<std::string> others;  // ids the proposal must not take
  auto note = [&](const auto& entities) {
    for (const auto& e : entities) others.insert(e.id);
  };
  note(world.locations);
  note(world.objects);
  note(world.people);
  note(world.unplaced.rooms);
  note(world.unplaced.locations);
  note(world.unplaced.objects);
  std::set<std::string> taken = others;
  for (const auto& r : proposal.rooms) taken.insert(r.id);
  for (const auto& d : proposal.doors) taken.insert(d.id);
  auto next_free = [&](const char* prefix) {
    for (std::size_t n = 1;; ++n) {
      std::string id = prefix + std::to_string(n);
      if (taken.insert(id).second) return std::make_pair(id, std::string(prefix).substr(0, std::strlen(prefix) - 1) + " " + std::to_string(n));
    }
  };
  for (Room& room : proposal.rooms) {
    if (others.count(room.id) == 0) continue;
    auto [id, name] = next_free("room_");
    for (Door& door : proposal.doors) {
      if (door.room_a == room.id) door.room_a = id;
      if (door.room_b == room.id) door.room_b = id;
    }
    room.id = id;
    room.name = name;
  }
  for (Door& door : proposal.doors) {
    if (others.count(door.id) == 0) continue;
    auto [id, name] = next_free("door_");
    door.id = id;
    door.name = name;
  }
}

}  // namespace errand::world
