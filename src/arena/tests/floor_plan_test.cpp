// Floor plans: rooms on a grid of cells, doors between neighbours, furniture along the walls.
#include "errand/arena/floor_plan.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <set>

#include "errand/arena/home_grid.hpp"

namespace errand::arena {
namespace {
using world::Point2;

FloorPlan varied_plan(std::size_t rooms, std::uint64_t seed) {
  Random random(seed);
  std::vector<double> widths;
  std::vector<double> heights;
  for (int i = 0; i < 8; ++i) widths.push_back(random.uniform(3.0, 5.5));
  for (int i = 0; i < 8; ++i) heights.push_back(random.uniform(3.0, 5.0));
  FloorPlan plan = plan_rooms(widths, heights, rooms, {0.3, 0.2}, random);
  add_doors(plan, 0.9, 0.25, random);
  return plan;
}

TEST(FloorPlan, MakesExactlyTheRoomsAskedForWithoutOverlaps) {
  for (std::size_t rooms : {1u, 2u, 7u, 30u, 40u}) {
    FloorPlan plan = varied_plan(rooms, rooms);
    ASSERT_EQ(plan.rooms.size(), rooms);
    double cell_area = 0;
    for (std::size_t i = 0; i < plan.rooms.size(); ++i) {
      const auto& room = plan.rooms[i];
      EXPECT_TRUE(world::is_simple(room.outline)) << "room " << i;
      for (const auto& cell : room.cells) {
        EXPECT_EQ(plan.owner(cell), i);
        cell_area += (plan.column_edges[cell.column + 1] - plan.column_edges[cell.column]) *
                     (plan.row_edges[cell.row + 1] - plan.row_edges[cell.row]);
      }
      for (std::size_t j = i + 1; j < plan.rooms.size(); ++j) {
        EXPECT_FALSE(world::interiors_overlap(room.outline, plan.rooms[j].outline)) << i << " and " << j;
      }
    }
    double outline_area = 0;
    for (const auto& room : plan.rooms) outline_area += world::area(room.outline);
    EXPECT_NEAR(outline_area, cell_area, 1e-6);
  }
}

TEST(FloorPlan, SomeRoomsAreLShapedAndSomeSpanTwoCells) {
  FloorPlan plan = varied_plan(40, 11);
  std::set<std::size_t> sizes;
  bool l_shape = false;
  for (const auto& room : plan.rooms) {
    sizes.insert(room.cells.size());
    l_shape = l_shape || room.outline.size() == 6;
  }
  EXPECT_TRUE(sizes.count(1) && sizes.count(2) && sizes.count(3));
  EXPECT_TRUE(l_shape);
}

TEST(FloorPlan, DoorsConnectEveryRoomAndLieOnSharedWalls) {
  FloorPlan plan = varied_plan(40, 5);
  std::vector<std::vector<std::size_t>> links(plan.rooms.size());
  for (const auto& door : plan.doors) {
    links[door.room_a].push_back(door.room_b);
    links[door.room_b].push_back(door.room_a);
    for (auto room : {door.room_a, door.room_b}) {
      const auto& outline = plan.rooms[room].outline;
      EXPECT_NEAR(world::distance_to_boundary(outline, door.passage.from), 0.0, 1e-9);
      EXPECT_NEAR(world::distance_to_boundary(outline, door.passage.to), 0.0, 1e-9);
      EXPECT_NEAR(world::distance_to_boundary(outline, door.passage.midpoint()), 0.0, 1e-9);
    }
    EXPECT_NEAR(door.passage.length(), 0.9, 1e-9);
  }
  std::vector<bool> reached(plan.rooms.size(), false);
  std::queue<std::size_t> todo;
  todo.push(0);
  reached[0] = true;
  while (!todo.empty()) {
    auto room = todo.front();
    todo.pop();
    for (auto next : links[room]) {
      if (!reached[next]) {
        reached[next] = true;
        todo.push(next);
      }
    }
  }
  for (std::size_t i = 0; i < reached.size(); ++i) EXPECT_TRUE(reached[i]) << "room " << i << " cannot be reached";
}

TEST(FloorPlan, TheSameSeedGivesTheSamePlanAndAnotherSeedAnother) {
  auto a = varied_plan(25, 42);
  auto b = varied_plan(25, 42);
  auto c = varied_plan(25, 43);
  ASSERT_EQ(a.rooms.size(), b.rooms.size());
  for (std::size_t i = 0; i < a.rooms.size(); ++i) EXPECT_EQ(a.rooms[i].outline, b.rooms[i].outline);
  ASSERT_EQ(a.doors.size(), b.doors.size());
  for (std::size_t i = 0; i < a.doors.size(); ++i) EXPECT_EQ(a.doors[i].passage.from, b.doors[i].passage.from);
  bool differs = a.column_edges != c.column_edges || a.doors.size() != c.doors.size();
  EXPECT_TRUE(differs);
}

TEST(FloorPlan, TooFewCellsIsAnError) {
  Random random(1);
  EXPECT_THROW((void)plan_rooms({4.0}, {4.0}, 2, {}, random), std::invalid_argument);
}

TEST(FloorPlan, OuterWallsHaveNoRoomBehindThem) {
  Random random(1);
  FloorPlan plan = plan_rooms({4, 4}, {4, 4}, 4, {}, random);
  auto walls = outer_walls(plan);
  EXPECT_EQ(walls.size(), 8u);
  for (const auto& wall : walls) {
    Point2 mid = wall.wall.midpoint();
    bool on_border = mid.x == 0 || mid.x == 8 || mid.y == 0 || mid.y == 8;
    EXPECT_TRUE(on_border) << mid.x << "," << mid.y;
  }
}

TEST(Furnishing, PiecesStandInsideTheRoomApartAndClearOfDoors) {
  world::Polygon room{{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  std::vector<world::Box2> keep_out{passage_keep_out({{2, 0}, {2.9, 0}}, 1.0)};
  std::vector<FurnitureSize> pieces{{2.0, 1.4}, {1.2, 0.7}, {0.6, 0.6}, {1.0, 0.4}, {0.5, 0.5}};
  auto placed = place_along_walls(room, pieces, keep_out, {0.1, 0.5, 0.1});
  std::vector<world::Box2> boxes;
  for (std::size_t i = 0; i < placed.size(); ++i) {
    ASSERT_TRUE(placed[i].has_value()) << "piece " << i;
    for (const auto& corner : *placed[i]) EXPECT_TRUE(world::covers(room, corner));
    auto box = world::bounding_box(*placed[i]);
    EXPECT_NEAR(std::max(box.max.x - box.min.x, box.max.y - box.min.y), std::max(pieces[i].length, pieces[i].depth), 1e-9);
    EXPECT_FALSE(boxes_overlap(box, keep_out[0]));
    for (const auto& other : boxes) EXPECT_FALSE(boxes_overlap(inflated(other, 0.5 - 1e-6), box));
    boxes.push_back(box);
  }
}

TEST(Furnishing, APieceTooBigForTheRoomIsLeftOut) {
  world::Polygon room{{0, 0}, {3, 0}, {3, 3}, {0, 3}};
  auto placed = place_along_walls(room, {{4.0, 0.5}, {1.0, 0.5}}, {}, {});
  EXPECT_FALSE(placed[0].has_value());
  EXPECT_TRUE(placed[1].has_value());
}

TEST(Furnishing, LShapedRoomsKeepPiecesOutOfTheNotch) {
  world::Polygon room{{0, 0}, {6, 0}, {6, 3}, {3, 3}, {3, 6}, {0, 6}};
  std::vector<FurnitureSize> pieces(8, FurnitureSize{1.0, 0.6});
  auto placed = place_along_walls(room, pieces, {}, {0.1, 0.4, 0.1});
  std::size_t count = 0;
  for (const auto& footprint : placed) {
    if (!footprint) continue;
    ++count;
    auto box = world::bounding_box(*footprint);
    world::Point2 centre{(box.min.x + box.max.x) / 2, (box.min.y + box.max.y) / 2};
    EXPECT_TRUE(world::covers(room, centre));
    EXPECT_FALSE(box.min.x < 6 && box.max.x > 3 && box.min.y < 6 && box.max.y > 3) << "in the notch";
  }
  EXPECT_GE(count, 6u);
}

TEST(HomeGrid, HugeHomesGetCoarserCells) {
  EXPECT_DOUBLE_EQ(resolution_for({{0, 0}, {10, 12}}), 0.05);
  EXPECT_DOUBLE_EQ(resolution_for({{0, 0}, {150, 100}}, 2000), 0.1);
  EXPECT_DOUBLE_EQ(resolution_for({{0, 0}, {450, 430}}, 2000), 0.25);
  EXPECT_DOUBLE_EQ(resolution_for({{0, 0}, {450, 430}}), 0.2);
  double coarse = resolution_for({{0, 0}, {50000, 10}});
  EXPECT_LE(50002 / coarse, 4000.0);
  EXPECT_GE(wall_thickness_for(0.25), 0.25);
}

TEST(HomeGrid, WallsAreObstaclesDoorsAreGapsFurnitureIsBlocked) {
  world::SemanticMap map;
  map.rooms.push_back({.id = "a", .name = "a", .outline = {{0, 0}, {4, 0}, {4, 4}, {0, 4}}});
  map.rooms.push_back({.id = "b", .name = "b", .outline = {{4, 0}, {8, 0}, {8, 4}, {4, 4}}});
  world::Location table;
  table.id = "table";
  table.room = "a";
  table.footprint = {{0.5, 0.5}, {1.5, 0.5}, {1.5, 1.0}, {0.5, 1.0}};
  map.locations.push_back(table);
  WallSegment door{{4, 1.5}, {4, 2.4}};
  auto grid = draw_home_grid(map, {door}, {}, {0.05, 0.1, 1.0, 0.8});
  EXPECT_EQ(grid.state_at({2, 3}), world::CellState::free);
  EXPECT_EQ(grid.state_at({4, 3.2}), world::CellState::occupied);   // the wall between the rooms
  EXPECT_EQ(grid.state_at({4, 1.95}), world::CellState::free);      // the door
  EXPECT_EQ(grid.state_at({0, 2}), world::CellState::occupied);     // the outer wall
  EXPECT_EQ(grid.state_at({1.0, 0.75}), world::CellState::occupied);  // the table
  EXPECT_EQ(grid.state_at({-0.5, 2}), world::CellState::unknown);   // outside
}

}  // namespace
}  // namespace errand::arena
