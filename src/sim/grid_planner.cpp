#include "errand/sim/grid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <queue>

namespace errand::sim {
namespace {

constexpr double diagonal_cost = 1.4142135623730951;

struct Neighbour {
  int dx;
  int dy;
  double cost;
};

constexpr Neighbour neighbours[] = {{1, 0, 1.0},  {-1, 0, 1.0}, {0, 1, 1.0},           {0, -1, 1.0},
                                    {1, 1, diagonal_cost}, {1, -1, diagonal_cost}, {-1, 1, diagonal_cost},
                                    {-1, -1, diagonal_cost}};

// Octile distance: the exact cost of an obstacle-free 8-connected path, so A* stays optimal.
double octile(long dx, long dy) {
  double a = static_cast<double>(std::labs(dx));
  double b = static_cast<double>(std::labs(dy));
  return std::max(a, b) + (diagonal_cost - 1.0) * std::min(a, b);
}

}  // namespace

GridPlanner::GridPlanner(const world::OccupancyGrid& grid, double robot_radius)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_(grid.resolution()),
      origin_(grid.origin().position()),
      inflation_cells_(static_cast<int>(std::ceil(std::max(0.0, robot_radius) / grid.resolution() - 1e-9))),
      blocked_(grid.width() * grid.height(), 0) {
  std::vector<std::size_t> obstacles;
  for (std::size_t y = 0; y < height_; ++y) {
    for (std::size_t x = 0; x < width_; ++x) {
      if (grid.state({x, y}) != world::CellState::free) obstacles.push_back(y * width_ + x);
    }
  }
  inflate_from(obstacles);
}

// Marks every cell within the inflation radius of an obstacle, using a disc of offsets: each
// obstacle stamps the disc. Only obstacles on the border of free space matter, which keeps this
// cheap on maps with large solid regions.
void GridPlanner::inflate_from(const std::vector<std::size_t>& obstacles) {
  std::vector<std::pair<int, int>> disc;
  for (int dy = -inflation_cells_; dy <= inflation_cells_; ++dy) {
    for (int dx = -inflation_cells_; dx <= inflation_cells_; ++dx) {
      if (dx * dx + dy * dy <= inflation_cells_ * inflation_cells_) disc.emplace_back(dx, dy);
    }
  }
  std::vector<std::uint8_t> obstacle(blocked_.size(), 0);
  for (std::size_t cell : obstacles) obstacle[cell] = 1;
  for (std::size_t cell : obstacles) {
    blocked_[cell] = 1;
    const long x = static_cast<long>(cell % width_);
    const long y = static_cast<long>(cell / width_);
    bool border = false;
    for (const auto& n : neighbours) {
      long nx = x + n.dx, ny = y + n.dy;
      if (nx < 0 || ny < 0 || nx >= static_cast<long>(width_) || ny >= static_cast<long>(height_)) continue;
      if (!obstacle[static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(nx)]) border = true;
    }
    if (!border) continue;
    for (const auto& [dx, dy] : disc) {
      long nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= static_cast<long>(width_) || ny >= static_cast<long>(height_)) continue;
      blocked_[static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(nx)] = 1;
    }
  }
}

void GridPlanner::block_segment(world::Point2 a, world::Point2 b) {
  if (empty()) return;
  const double length = world::distance(a, b);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (resolution_ * 0.5))));
  std::vector<std::size_t> cells;
  for (int i = 0; i <= steps; ++i) {
    double t = static_cast<double>(i) / steps;
    if (auto cell = cell_of({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t})) cells.push_back(*cell);
  }
  // Stamp the whole disc around each segment cell: these cells border free space by design.
  std::vector<std::pair<int, int>> disc;
  for (int dy = -inflation_cells_; dy <= inflation_cells_; ++dy) {
    for (int dx = -inflation_cells_; dx <= inflation_cells_; ++dx) {
      if (dx * dx + dy * dy <= inflation_cells_ * inflation_cells_) disc.emplace_back(dx, dy);
    }
  }
  for (std::size_t cell : cells) {
    const long x = static_cast<long>(cell % width_);
    const long y = static_cast<long>(cell / width_);
    for (const auto& [dx, dy] : disc) {
      long nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= static_cast<long>(width_) || ny >= static_cast<long>(height_)) continue;
      blocked_[static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(nx)] = 1;
    }
  }
}

std::optional<std::size_t> GridPlanner::cell_of(world::Point2 point) const {
  if (empty() || !std::isfinite(point.x) || !std::isfinite(point.y)) return std::nullopt;
  const double fx = (point.x - origin_.x) / resolution_;
  const double fy = (point.y - origin_.y) / resolution_;
  if (fx < 0.0 || fy < 0.0 || fx >= static_cast<double>(width_) || fy >= static_cast<double>(height_)) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(fy) * width_ + static_cast<std::size_t>(fx);
}

world::Point2 GridPlanner::center_of(std::size_t cell) const {
  return {origin_.x + (static_cast<double>(cell % width_) + 0.5) * resolution_,
          origin_.y + (static_cast<double>(cell / width_) + 0.5) * resolution_};
}

bool GridPlanner::traversable(world::Point2 point) const {
  auto cell = cell_of(point);
  return cell && !blocked_[*cell];
}

std::vector<std::size_t> GridPlanner::breadth_first(std::size_t from, double max_distance) const {
  const long limit = static_cast<long>(std::ceil(max_distance / resolution_));
  const long fx = static_cast<long>(from % width_);
  const long fy = static_cast<long>(from / width_);
  std::vector<std::size_t> order;
  std::vector<std::uint8_t> seen(blocked_.size(), 0);
  std::deque<std::size_t> queue{from};
  seen[from] = 1;
  while (!queue.empty()) {
    std::size_t cell = queue.front();
    queue.pop_front();
    order.push_back(cell);
    const long x = static_cast<long>(cell % width_);
    const long y = static_cast<long>(cell / width_);
    for (int i = 0; i < 4; ++i) {
      long nx = x + neighbours[i].dx, ny = y + neighbours[i].dy;
      if (nx < 0 || ny < 0 || nx >= static_cast<long>(width_) || ny >= static_cast<long>(height_)) continue;
      if ((nx - fx) * (nx - fx) + (ny - fy) * (ny - fy) > limit * limit) continue;
      std::size_t next = static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(nx);
      if (seen[next]) continue;
      seen[next] = 1;
      queue.push_back(next);
    }
  }
  return order;
}

std::optional<world::Point2> GridPlanner::nearest_traversable(world::Point2 point, double max_distance) const {
  return nearest_traversable_if(point, max_distance, [](world::Point2) { return true; });
}

// Every move from `cell` the base can make: the 8 neighbours inside the grid and not blocked,
// and no cutting corners (both cells beside a diagonal step must be free too). A* and the
// reachability search walk the same graph.
template <class Visit>
void GridPlanner::for_each_step(std::size_t cell, Visit&& visit) const {
  const long x = static_cast<long>(cell % width_);
  const long y = static_cast<long>(cell / width_);
  for (const auto& n : neighbours) {
    const long nx = x + n.dx;
    const long ny = y + n.dy;
    if (nx < 0 || ny < 0 || nx >= static_cast<long>(width_) || ny >= static_cast<long>(height_)) continue;
    const std::size_t next = static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(nx);
    if (blocked_[next]) continue;
    if (n.dx != 0 && n.dy != 0) {
      const std::size_t side_a = static_cast<std::size_t>(y) * width_ + static_cast<std::size_t>(nx);
      const std::size_t side_b = static_cast<std::size_t>(ny) * width_ + static_cast<std::size_t>(x);
      if (blocked_[side_a] || blocked_[side_b]) continue;
    }
    visit(next, n.cost);
  }
}

std::optional<std::vector<world::Point2>> GridPlanner::plan(world::Point2 start, world::Point2 goal) const {
  auto start_cell = cell_of(start);
  auto goal_cell = cell_of(goal);
  if (!start_cell || !goal_cell || blocked_[*goal_cell]) return std::nullopt;
  if (blocked_[*start_cell]) {
    // A robot that stopped inside the inflation (close to a wall) first backs out to the
    // nearest cell that can hold it, within one robot radius and a bit.
    const double escape = (inflation_cells_ + 2) * resolution_;
    auto way_out = nearest_traversable(start, escape);
    if (!way_out) return std::nullopt;
    auto rest = plan(*way_out, goal);
    if (!rest) return std::nullopt;
    rest->front() = *way_out;
    rest->insert(rest->begin(), start);
    return rest;
  }
  const long gx = static_cast<long>(*goal_cell % width_);
  const long gy = static_cast<long>(*goal_cell / width_);
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> cost(blocked_.size(), infinity);
  std::vector<std::size_t> parent(blocked_.size(), std::numeric_limits<std::size_t>::max());
  std::vector<std::uint8_t> closed(blocked_.size(), 0);
  // (estimate, tie-breaking sequence number, cell): equal estimates pop in insertion order.
  using Entry = std::tuple<double, std::uint64_t, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::uint64_t sequence = 0;
  cost[*start_cell] = 0.0;
  open.emplace(0.0, sequence++, *start_cell);
  while (!open.empty()) {
    auto [estimate, order, cell] = open.top();
    open.pop();
    if (closed[cell]) continue;
    closed[cell] = 1;
    if (cell == *goal_cell) break;
    const std::size_t from = cell;  // clang 14 cannot capture a structured binding in a lambda
    for_each_step(from, [&](std::size_t next, double step_cost) {
      if (closed[next]) return;
      double next_cost = cost[from] + step_cost;
      if (next_cost < cost[next]) {
        cost[next] = next_cost;
        parent[next] = from;
        const long nx = static_cast<long>(next % width_);
        const long ny = static_cast<long>(next / width_);
        open.emplace(next_cost + octile(gx - nx, gy - ny), sequence++, next);
      }
    });
  }
  if (!closed[*goal_cell]) return std::nullopt;
  std::vector<world::Point2> path;
  for (std::size_t cell = *goal_cell; cell != *start_cell; cell = parent[cell]) path.push_back(center_of(cell));
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  if (path.size() >= 2) path.back() = goal;
  else path.push_back(goal);
  return path;
}

bool Reachability::contains(world::Point2 point) const {
  if (cells_.empty()) return false;
  const double fx = (point.x - origin_.x) / resolution_;
  const double fy = (point.y - origin_.y) / resolution_;
  if (!(fx >= 0.0) || !(fy >= 0.0) || fx >= static_cast<double>(width_) || fy >= static_cast<double>(height_)) {
    return false;
  }
  return cells_[static_cast<std::size_t>(fy) * width_ + static_cast<std::size_t>(fx)] != 0;
}

Reachability GridPlanner::reachable_from(world::Point2 start) const {
  Reachability reach;
  reach.width_ = width_;
  reach.height_ = height_;
  reach.resolution_ = resolution_;
  reach.origin_ = origin_;
  reach.cells_.assign(blocked_.size(), 0);
  auto start_cell = cell_of(start);
  if (start_cell && blocked_[*start_cell]) {
    auto way_out = nearest_traversable(start, (inflation_cells_ + 2) * resolution_);
    start_cell = way_out ? cell_of(*way_out) : std::nullopt;
  }
  if (!start_cell) return reach;
  std::deque<std::size_t> queue{*start_cell};
  reach.cells_[*start_cell] = 1;
  while (!queue.empty()) {
    std::size_t cell = queue.front();
    queue.pop_front();
    for_each_step(cell, [&](std::size_t next, double) {
      if (reach.cells_[next]) return;
      reach.cells_[next] = 1;
      queue.push_back(next);
    });
  }
  return reach;
}

}  // namespace errand::sim
