#include "errand/sim/grid_planner.hpp"

#include <gtest/gtest.h>

#include "test_home.hpp"

namespace errand::sim {
namespace {

double length(const std::vector<world::Point2>& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += world::distance(path[i - 1], path[i]);
  return total;
}

world::OccupancyGrid open_grid() { return world::OccupancyGrid(100, 100, 0.1, {}, world::free_cell); }

TEST(GridPlanner, StraightLineInOpenSpace) {
  GridPlanner planner(open_grid(), 0.2);
  auto path = planner.plan({1.05, 1.05}, {8.05, 1.05});
  ASSERT_TRUE(path);
  EXPECT_NEAR(length(*path), 7.0, 0.05);
  EXPECT_EQ(path->front(), (world::Point2{1.05, 1.05}));
  EXPECT_EQ(path->back(), (world::Point2{8.05, 1.05}));
}

TEST(GridPlanner, DiagonalMovesAreUsed) {
  GridPlanner planner(open_grid(), 0.2);
  auto path = planner.plan({1.05, 1.05}, {6.05, 6.05});
  ASSERT_TRUE(path);
  EXPECT_NEAR(length(*path), 5.0 * std::sqrt(2.0), 0.05);
}

TEST(GridPlanner, GoesThroughTheGapInAWall) {
  auto grid = open_grid();
  sim::testing::fill(grid, 5, 0, 5.1, 4, world::occupied_cell);
  sim::testing::fill(grid, 5, 5, 5.1, 10, world::occupied_cell);  // gap y 4..5
  GridPlanner planner(grid, 0.2);
  auto path = planner.plan({1, 1}, {9, 1});
  ASSERT_TRUE(path);
  bool through_gap = false;
  for (auto p : *path) {
    EXPECT_TRUE(planner.traversable(p) || p == path->front());
    if (p.x > 4.9 && p.x < 5.2) through_gap = through_gap || (p.y > 4.0 && p.y < 5.0);
  }
  EXPECT_TRUE(through_gap);
  EXPECT_GT(length(*path), 10.0);  // had to climb to the gap and back down (8 m straight)
}

TEST(GridPlanner, InflationClosesGapsNarrowerThanTheRobot) {
  auto grid = open_grid();
  sim::testing::fill(grid, 5, 0, 5.1, 4.7, world::occupied_cell);
  sim::testing::fill(grid, 5, 5.1, 5.1, 10, world::occupied_cell);  // a 0.4 m gap
  EXPECT_TRUE(GridPlanner(grid, 0.1).plan({1, 1}, {9, 1}));
  EXPECT_FALSE(GridPlanner(grid, 0.3).plan({1, 1}, {9, 1}));
}

TEST(GridPlanner, BlockedSegmentClosesTheGap) {
  auto grid = open_grid();
  sim::testing::fill(grid, 5, 0, 5.1, 4, world::occupied_cell);
  sim::testing::fill(grid, 5, 5, 5.1, 10, world::occupied_cell);
  GridPlanner planner(grid, 0.2);
  planner.block_segment({5.05, 4.0}, {5.05, 5.0});
  EXPECT_FALSE(planner.plan({1, 1}, {9, 1}));
}

TEST(GridPlanner, UnknownCellsAndOutsideTheGridAreNotTraversable) {
  world::OccupancyGrid grid(50, 50, 0.1, {}, world::unknown_cell);
  GridPlanner planner(grid, 0.0);
  EXPECT_FALSE(planner.traversable({1, 1}));
  EXPECT_FALSE(planner.traversable({-1, 1}));
  EXPECT_FALSE(planner.plan({1, 1}, {2, 2}));
  EXPECT_FALSE(GridPlanner(open_grid(), 0.2).plan({1, 1}, {50, 50}));
}

TEST(GridPlanner, StartInsideTheInflationCanStillLeave) {
  auto grid = open_grid();
  sim::testing::fill(grid, 0, 0, 10, 1, world::occupied_cell);
  GridPlanner planner(grid, 0.3);
  EXPECT_FALSE(planner.traversable({5, 1.15}));
  EXPECT_TRUE(planner.plan({5, 1.15}, {5, 5}));
}

TEST(GridPlanner, NearestTraversableSearchesOutward) {
  auto grid = open_grid();
  sim::testing::fill(grid, 4, 4, 6, 6, world::occupied_cell);
  GridPlanner planner(grid, 0.2);
  auto near = planner.nearest_traversable({5, 5}, 3.0);
  ASSERT_TRUE(near);
  EXPECT_TRUE(planner.traversable(*near));
  EXPECT_LT(world::distance(*near, {5, 5}), 1.5);
  EXPECT_FALSE(planner.nearest_traversable({5, 5}, 0.5));
}

}  // namespace
}  // namespace errand::sim
