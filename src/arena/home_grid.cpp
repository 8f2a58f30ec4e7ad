#include "errand/arena/home_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace errand::arena {

using world::Box2;
using world::Point2;

double resolution_for(const Box2& bounds, std::size_t max_cells) {
  double extent = std::max(bounds.max.x - bounds.min.x, bounds.max.y - bounds.min.y) + 2.0;
  for (double resolution : {0.05, 0.1, 0.2, 0.25, 0.5, 1.0}) {
    if (extent / resolution <= static_cast<double>(max_cells)) return resolution;
  }
  return std::ceil(extent / static_cast<double>(max_cells));
}

double wall_thickness_for(double resolution) { return std::max(0.1, resolution); }

namespace {

// A plain raster the drawing works on; copied into the OccupancyGrid at the end.
class Raster {
 public:
  Raster(const Box2& bounds, const HomeGridOptions& options)
      : resolution_(options.resolution),
        origin_{bounds.min.x - options.margin, bounds.min.y - options.margin},
        width_(static_cast<std::size_t>(std::ceil((bounds.max.x - bounds.min.x + 2 * options.margin) / resolution_))),
        height_(static_cast<std::size_t>(std::ceil((bounds.max.y - bounds.min.y + 2 * options.margin) / resolution_))),
        cells_(width_ * height_, world::unknown_cell) {}

  Point2 center(std::size_t x, std::size_t y) const {
    return {origin_.x + (static_cast<double>(x) + 0.5) * resolution_, origin_.y + (static_cast<double>(y) + 0.5) * resolution_};
  }

  // Calls paint(x, y, centre) for every cell whose centre may lie in the box.
  template <typename Paint>
  void for_cells_in(const Box2& box, Paint paint) {
    auto clamp_index = [](double value, std::size_t size) {
      if (value < 0) return std::size_t{0};
      return std::min(size, static_cast<std::size_t>(value));
    };
    std::size_t x0 = clamp_index(std::floor((box.min.x - origin_.x) / resolution_), width_);
    std::size_t x1 = clamp_index(std::ceil((box.max.x - origin_.x) / resolution_) + 1, width_);
    std::size_t y0 = clamp_index(std::floor((box.min.y - origin_.y) / resolution_), height_);
    std::size_t y1 = clamp_index(std::ceil((box.max.y - origin_.y) / resolution_) + 1, height_);
    for (std::size_t y = y0; y < y1; ++y) {
      for (std::size_t x = x0; x < x1; ++x) paint(cells_[y * width_ + x], center(x, y));
    }
  }

  void mark_cell_at(Point2 point, std::int8_t value) {
    double fx = std::floor((point.x - origin_.x) / resolution_);
    double fy = std::floor((point.y - origin_.y) / resolution_);
    if (fx < 0 || fy < 0) return;
    auto x = static_cast<std::size_t>(fx);
    auto y = static_cast<std::size_t>(fy);
    if (x < width_ && y < height_) cells_[y * width_ + x] = value;
  }

  world::OccupancyGrid to_grid() const {
    world::OccupancyGrid grid(width_, height_, resolution_, world::Pose2D{origin_.x, origin_.y, 0.0});
    for (std::size_t y = 0; y < height_; ++y) {
      for (std::size_t x = 0; x < width_; ++x) {
        std::int8_t value = cells_[y * width_ + x];
        if (value != world::unknown_cell) grid.set_value({x, y}, value);
      }
    }
    return grid;
  }

 private:
  double resolution_;
  Point2 origin_;
  std::size_t width_;
  std::size_t height_;
  std::vector<std::int8_t> cells_;
};

// Distance from p to the segment, and where along it (0..1) p projects.
double segment_distance(Point2 p, const WallSegment& segment, double& along) {
  double dx = segment.to.x - segment.from.x;
  double dy = segment.to.y - segment.from.y;
  double length_squared = dx * dx + dy * dy;
  along = length_squared > 0 ? ((p.x - segment.from.x) * dx + (p.y - segment.from.y) * dy) / length_squared : 0.0;
  double t = std::clamp(along, 0.0, 1.0);
  return std::hypot(p.x - (segment.from.x + t * dx), p.y - (segment.from.y + t * dy));
}

Box2 segment_box(const WallSegment& segment, double margin) {
  return {{std::min(segment.from.x, segment.to.x) - margin, std::min(segment.from.y, segment.to.y) - margin},
          {std::max(segment.from.x, segment.to.x) + margin, std::max(segment.from.y, segment.to.y) + margin}};
}

void clear_passage(Raster& raster, const WallSegment& passage, double depth, bool clear_unknown) {
  raster.for_cells_in(segment_box(passage, depth), [&](std::int8_t& cell, Point2 centre) {
    double along = 0;
    double distance = segment_distance(centre, passage, along);
    if (along < 0 || along > 1 || distance > depth) return;
    if (cell == world::occupied_cell || (clear_unknown && cell == world::unknown_cell)) cell = world::free_cell;
  });
}

}  // namespace

world::OccupancyGrid draw_home_grid(const world::SemanticMap& map, const std::vector<WallSegment>& inner_passages,
                                    const std::vector<WallSegment>& outer_passages, const HomeGridOptions& options) {
  if (map.rooms.empty()) return {};
  Box2 bounds = world::bounding_box(map.rooms.front().outline);
  for (const auto& room : map.rooms) {
    Box2 box = world::bounding_box(room.outline);
    bounds.min.x = std::min(bounds.min.x, box.min.x);
    bounds.min.y = std::min(bounds.min.y, box.min.y);
    bounds.max.x = std::max(bounds.max.x, box.max.x);
    bounds.max.y = std::max(bounds.max.y, box.max.y);
  }
  Raster raster(bounds, options);
  for (const auto& room : map.rooms) {
    raster.for_cells_in(world::bounding_box(room.outline), [&](std::int8_t& cell, Point2 centre) {
      if (world::covers(room.outline, centre)) cell = world::free_cell;
    });
  }
  const double half_wall = options.wall_thickness / 2;
  for (const auto& room : map.rooms) {
    for (std::size_t i = 0; i < room.outline.size(); ++i) {
      WallSegment wall{room.outline[i], room.outline[(i + 1) % room.outline.size()]};
      raster.for_cells_in(segment_box(wall, half_wall), [&](std::int8_t& cell, Point2 centre) {
        double along = 0;
        if (segment_distance(centre, wall, along) <= half_wall + 1e-9) cell = world::occupied_cell;
      });
    }
  }
  for (const auto& passage : inner_passages) clear_passage(raster, passage, half_wall + options.resolution, false);
  for (const auto& passage : outer_passages) clear_passage(raster, passage, options.outer_apron, true);
  for (const auto& location : map.locations) {
    if (location.room.empty() || location.footprint.size() < 3) continue;  // doors of the home
    raster.for_cells_in(world::bounding_box(location.footprint), [&](std::int8_t& cell, Point2 centre) {
      if (world::covers(location.footprint, centre)) cell = world::occupied_cell;
    });
    raster.mark_cell_at(world::centroid(location.footprint), world::occupied_cell);
  }
  return raster.to_grid();
}

}  // namespace errand::arena
