#pragma once
// Path planning for the simulated robot's base: A* on the occupancy grid, 8-connected, with
// obstacles inflated by the robot's radius (unknown cells count as obstacles, as Nav2's planners
// treat them by default). Closed doors are drawn into the planning grid as walls across their
// gap, so a path goes another way or the target is unreachable.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "errand/world/geometry.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::sim {

// The cells a robot can drive to from one start: goals are chosen among these, so that "the
// free spot nearest the sofa" is not a pocket walled in by furniture.
class Reachability {
 public:
  [[nodiscard]] bool contains(world::Point2 point) const;

 private:
  friend class GridPlanner;
  std::size_t width_ = 0;
  std::size_t height_ = 0;
  double resolution_ = 0.05;
  world::Point2 origin_{};
  std::vector<std::uint8_t> cells_;
};

class GridPlanner {
 public:
  GridPlanner() = default;
  // `robot_radius` in metres: cells nearer than that to an obstacle cannot hold the robot.
  GridPlanner(const world::OccupancyGrid& grid, double robot_radius);

  // Marks the cells along a segment (a closed door's gap) as obstacles, inflated like walls.
  void block_segment(world::Point2 a, world::Point2 b);

  [[nodiscard]] bool empty() const { return width_ == 0 || height_ == 0; }
  [[nodiscard]] bool traversable(world::Point2 point) const;
  // The traversable cell centre nearest to `point` within `max_distance` metres (breadth-first
  // over cells, so ties go the same way on every run), or nullopt.
  [[nodiscard]] std::optional<world::Point2> nearest_traversable(world::Point2 point,
                                                                 double max_distance) const;
  // Like nearest_traversable, but only cells for which `accept` is true.
  template <class Accept>
  [[nodiscard]] std::optional<world::Point2> nearest_traversable_if(world::Point2 point, double max_distance,
                                                                    Accept&& accept) const;

  // The cell centres from start to goal (start and goal included as given), or nullopt when no
  // path exists. The start may lie in an inflated cell (a robot that stopped close to a wall
  // can still leave); the goal must be traversable.
  [[nodiscard]] std::optional<std::vector<world::Point2>> plan(world::Point2 start, world::Point2 goal) const;
  // Every traversable cell connected to the start (8-connected, as plan() moves).
  [[nodiscard]] Reachability reachable_from(world::Point2 start) const;

  [[nodiscard]] std::size_t width() const { return width_; }
  [[nodiscard]] std::size_t height() const { return height_; }
  [[nodiscard]] double resolution() const { return resolution_; }

 private:
  [[nodiscard]] std::optional<std::size_t> cell_of(world::Point2 point) const;
  [[nodiscard]] world::Point2 center_of(std::size_t cell) const;
  [[nodiscard]] std::vector<std::size_t> breadth_first(std::size_t from, double max_distance) const;
  template <class Visit>
  void for_each_step(std::size_t cell, Visit&& visit) const;
  void inflate_from(const std::vector<std::size_t>& obstacles);

  std::size_t width_ = 0;
  std::size_t height_ = 0;
  double resolution_ = 0.05;
  world::Point2 origin_{};
  int inflation_cells_ = 0;
  std::vector<std::uint8_t> blocked_;  // 1: obstacle or inside the robot radius of one
};

template <class Accept>
std::optional<world::Point2> GridPlanner::nearest_traversable_if(world::Point2 point, double max_distance,
                                                                 Accept&& accept) const {
  auto start = cell_of(point);
  if (!start) return std::nullopt;
  for (std::size_t cell : breadth_first(*start, max_distance)) {
    if (!blocked_[cell] && accept(center_of(cell))) return center_of(cell);
  }
  return std::nullopt;
}

}  // namespace errand::sim
