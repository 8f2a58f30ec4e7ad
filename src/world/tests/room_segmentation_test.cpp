// Room proposals: the real AWS small house against its three wings drawn by hand, small maps
// built cell by cell, and the inputs that must end in no room with a reason.
#include "errand/world/room_segmentation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "errand/world/world.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path small_house =
    std::filesystem::path(ERRAND_SOURCE_DIR) / "data/maps/aws_small_house/map.yaml";

// The small house's three wings, drawn by hand along the middle of its walls (map frame, metres;
// read off map.pgm: the west wing spans cells 63-198 x rows 187-361, the middle 198-343 x
// 139-361, the east 343-437 x 186-361, at 5 cm from the origin (-12.5, -12.5)).
struct Wing {
  const char* name;
  Polygon outline;
};
std::vector<Wing> hand_drawn_wings() {
  return {{"west", {{-9.35, -5.55}, {-2.575, -5.55}, {-2.575, 3.15}, {-9.35, 3.15}}},
          {"middle", {{-2.575, -5.55}, {4.65, -5.55}, {4.65, 5.55}, {-2.575, 5.55}}},
          {"east", {{4.65, -5.55}, {9.35, -5.55}, {9.35, 3.2}, {4.65, 3.2}}}};
}

// Whether each wing is its own room: the room holding most of the wing's free cells holds at
// least `wing_share` of them, at least `room_share` of that room's free cells are in the wing, and
// no two wings choose the same room. Returns what failed, empty when every wing passes.
std::string wings_mismatch(const OccupancyGrid& grid, const std::vector<Room>& rooms,
                           const std::vector<Wing>& wings, double wing_share = 0.8, double room_share = 0.9) {
  std::vector<std::vector<std::size_t>> in(wings.size(), std::vector<std::size_t>(rooms.size(), 0));
  std::vector<std::size_t> wing_free(wings.size(), 0);
  std::vector<std::size_t> room_free(rooms.size(), 0);
  for (std::size_t y = 0; y < grid.height(); ++y) {
    for (std::size_t x = 0; x < grid.width(); ++x) {
      if (grid.state({x, y}) != CellState::free) continue;
      Point2 p = grid.cell_center({x, y});
      std::size_t room = rooms.size();
      for (std::size_t k = 0; k < rooms.size(); ++k) {
        if (covers(rooms[k].outline, p)) room = k;
      }
      if (room < rooms.size()) ++room_free[room];
      for (std::size_t w = 0; w < wings.size(); ++w) {
        if (!covers(wings[w].outline, p)) continue;
        ++wing_free[w];
        if (room < rooms.size()) ++in[w][room];
      }
    }
  }
  std::string problems;
  std::vector<std::size_t> chosen;
  for (std::size_t w = 0; w < wings.size(); ++w) {
    auto best = static_cast<std::size_t>(std::max_element(in[w].begin(), in[w].end()) - in[w].begin());
    if (rooms.empty()) return "no rooms";
    double of_wing = static_cast<double>(in[w][best]) / static_cast<double>(wing_free[w]);
    double of_room = static_cast<double>(in[w][best]) / static_cast<double>(room_free[best]);
    if (of_wing < wing_share || of_room < room_share) {
      problems += std::string(wings[w].name) + ": " + rooms[best].id + " holds " + std::to_string(of_wing) +
                  " of the wing, the wing " + std::to_string(of_room) + " of the room; ";
    }
    if (std::find(chosen.begin(), chosen.end(), best) != chosen.end()) {
      problems += std::string(wings[w].name) + " shares " + rooms[best].id + " with another wing; ";
    }
    chosen.push_back(best);
  }
  return problems;
}

const OccupancyGrid& house_grid() {
  static const OccupancyGrid grid = load_map(small_house);
  return grid;
}

const Segmentation& house() {
  static const Segmentation segmentation = segment_rooms(house_grid());
  return segmentation;
}

TEST(RoomSegmentation, TheSmallHouseHasOneRoomPerWing) {
  const auto& s = house();
  EXPECT_GE(s.rooms.size(), 3u);
  EXPECT_LE(s.rooms.size(), 10u);
  EXPECT_EQ(wings_mismatch(house_grid(), s.rooms, hand_drawn_wings()), "");
  EXPECT_TRUE(s.reason.empty()) << s.reason;
}

TEST(RoomSegmentation, TheSmallHouseRoomsCoverItsFreeCellsAndCheckClean) {
  const auto& s = house();
  std::size_t covered = free_cells_covered(house_grid(), s.rooms);
  EXPECT_GE(static_cast<double>(covered), 0.9 * static_cast<double>(s.free_cells));
  EXPECT_EQ(covered, s.free_cells_in_rooms);
  SemanticMap map;
  map.rooms = s.rooms;
  map.doors = s.doors;
  auto found = World(map, house_grid(), testing::test_knowledge()).validate();
  for (const auto& d : found) ADD_FAILURE() << d.entity << " " << d.code << ": " << d.message;
  EXPECT_GE(s.doors.size(), 2u);  // the west and east wings open onto the middle
  for (const auto& room : s.rooms) EXPECT_EQ(room.category, "room");
  EXPECT_EQ(s.rooms.front().id, "room_1");
  EXPECT_EQ(s.rooms.front().name, "room 1");
}

TEST(RoomSegmentation, TheWingCheckSaysNoToOneRoomForTheWholeHouse) {
  // The bounding box of the house as one room, and the wings cut in the wrong places.
  std::vector<Room> whole{{.id = "room_1", .outline = {{-9.4, -5.6}, {9.4, -5.6}, {9.4, 5.6}, {-9.4, 5.6}}}};
  EXPECT_THAT(wings_mismatch(house_grid(), whole, hand_drawn_wings()), HasSubstr("shares room_1"));
  std::vector<Room> halves{{.id = "room_1", .outline = {{-9.4, -5.6}, {0, -5.6}, {0, 5.6}, {-9.4, 5.6}}},
                           {.id = "room_2", .outline = {{0, -5.6}, {9.4, -5.6}, {9.4, 5.6}, {0, 5.6}}}};
  EXPECT_NE(wings_mismatch(house_grid(), halves, hand_drawn_wings()), "");
  std::vector<Room> exact;
  for (const auto& wing : hand_drawn_wings()) exact.push_back({.id = wing.name, .outline = wing.outline});
  EXPECT_EQ(wings_mismatch(house_grid(), exact, hand_drawn_wings()), "");
}

// A map drawn with characters: '#' wall, '.' floor, ' ' unknown; the first line is the top.
OccupancyGrid drawn(const std::vector<std::string>& rows, double resolution = 0.1) {
  OccupancyGrid grid(rows.front().size(), rows.size(), resolution);
  for (std::size_t row = 0; row < rows.size(); ++row) {
    for (std::size_t x = 0; x < rows[row].size(); ++x) {
      char c = rows[row][x];
      grid.set_state({x, rows.size() - 1 - row}, c == '#'   ? CellState::occupied
                                                 : c == '.' ? CellState::free
                                                            : CellState::unknown);
    }
  }
  return grid;
}

// Two rooms of 3 x 3 m at 10 cm, `gap` cells of door in the wall between them.
OccupancyGrid two_rooms(std::size_t gap) {
  std::vector<std::string> rows;
  const std::size_t side = 30;
  rows.push_back(std::string(2 * side + 3, '#'));
  for (std::size_t y = 0; y < side; ++y) {
    bool door = y >= (side - gap) / 2 && y < (side - gap) / 2 + gap;
    rows.push_back("#" + std::string(side, '.') + (door ? "." : "#") + std::string(side, '.') + "#");
  }
  rows.push_back(std::string(2 * side + 3, '#'));
  return drawn(rows);
}

TEST(RoomSegmentation, TwoRoomsMeetAtTheirDoor) {
  auto grid = two_rooms(9);
  auto s = segment_rooms(grid);
  ASSERT_EQ(s.rooms.size(), 2u) << s.reason;
  ASSERT_EQ(s.doors.size(), 1u);
  const Door& door = s.doors.front();
  EXPECT_EQ(door.room_a, "room_1");
  EXPECT_EQ(door.room_b, "room_2");
  Point2 middle = door.midpoint();
  EXPECT_NEAR(middle.x, 3.15, 0.15);  // the wall is the 32nd column
  EXPECT_NEAR(middle.y, 1.6, 0.3);
  EXPECT_NEAR(area(s.rooms[0].outline) + area(s.rooms[1].outline), 2 * 9.0 + 0.09,
              0.01);  // and the door cells
  SemanticMap map;
  map.rooms = s.rooms;
  map.doors = s.doors;
  EXPECT_FALSE(has_errors(World(map, grid, testing::test_knowledge()).validate()));
}

TEST(RoomSegmentation, OneOpenRoomIsOneRoomWithTheReason) {
  std::vector<std::string> rows{std::string(42, '#')};
  for (int y = 0; y < 40; ++y) rows.push_back("#" + std::string(40, '.') + "#");
  rows.push_back(std::string(42, '#'));
  auto s = segment_rooms(drawn(rows));
  ASSERT_EQ(s.rooms.size(), 1u);
  EXPECT_THAT(s.reason, HasSubstr("no wall ends or corners"));
  EXPECT_EQ(s.free_cells_in_rooms, s.free_cells);
}

TEST(RoomSegmentation, FurnitureStaysInsideTheRoom) {
  std::vector<std::string> rows{std::string(42, '#')};
  for (int y = 0; y < 40; ++y) {
    std::string inner(40, '.');
    if (y >= 15 && y < 22) inner.replace(10, 12, std::string(12, '#'));  // a table, 1.2 x 0.7 m
    rows.push_back("#" + inner + "#");
  }
  rows.push_back(std::string(42, '#'));
  auto s = segment_rooms(drawn(rows));
  ASSERT_EQ(s.rooms.size(), 1u);
  EXPECT_NEAR(area(s.rooms.front().outline), 16.0, 0.01);  // no hole, no notch for the table
}

TEST(RoomSegmentation, NoFreeSpaceIsNoRoomWithTheReason) {
  OccupancyGrid grid(50, 50, 0.05, {}, occupied_cell);
  auto s = segment_rooms(grid);
  EXPECT_TRUE(s.rooms.empty());
  EXPECT_THAT(s.reason, HasSubstr("no free cells"));
  EXPECT_THAT(segment_rooms(OccupancyGrid(50, 50, 0.05)).reason, HasSubstr("no free cells"));
}

TEST(RoomSegmentation, NoiseIsNoRoomWithTheReason) {
  OccupancyGrid grid(400, 400, 0.05);
  std::mt19937 random(7);
  for (std::size_t y = 0; y < 400; ++y) {
    for (std::size_t x = 0; x < 400; ++x) {
      grid.set_state({x, y}, random() % 5 < 2 ? CellState::free : CellState::occupied);
    }
  }
  auto s = segment_rooms(grid);
  EXPECT_TRUE(s.rooms.empty());
  EXPECT_THAT(s.reason, HasSubstr("noise"));
}

TEST(RoomSegmentation, AStripOutsideTheWallIsNoRoom) {
  // A room with a double outer wall: the robot's scan saw a 15 cm strip of floor between them.
  std::vector<std::string> rows{std::string(46, '#')};
  rows.push_back("#" + std::string(44, '.') + "#");
  rows.push_back("#" + std::string(44, '.') + "#");
  rows.push_back("#..#" + std::string(38, '#') + "#..#");
  for (int y = 0; y < 40; ++y) rows.push_back("#..#" + std::string(38, '.') + "#..#");
  rows.push_back(std::string(46, '#'));
  auto s = segment_rooms(drawn(rows, 0.075));
  ASSERT_EQ(s.rooms.size(), 1u) << s.reason;
  EXPECT_NEAR(area(s.rooms.front().outline), 38 * 40 * 0.075 * 0.075, 0.05);
}

}  // namespace
}  // namespace errand::world

namespace errand::world {
namespace {

TEST(RoomSegmentationIds, ProposalsGiveWayToIdsTheWorldUses) {
  Segmentation proposal;
  proposal.rooms.push_back({.id = "room_1", .name = "room 1", .outline = {{0, 0}, {2, 0}, {2, 2}, {0, 2}}, .proposed = true});
  proposal.rooms.push_back({.id = "room_2", .name = "room 2", .outline = {{2, 0}, {4, 0}, {4, 2}, {2, 2}}, .proposed = true});
  proposal.doors.push_back({.id = "door_1", .name = "door 1", .room_a = "room_1", .room_b = "room_2", .passage = {{2, 1}}});
  SemanticMap world;
  world.unplaced.rooms.push_back({.id = "room_1", .name = "the arena's room 1"});
  world.unplaced.locations.push_back({.id = "door_1", .name = "front door"});
  avoid_taken_ids(proposal, world);
  EXPECT_EQ(proposal.rooms[0].id, "room_3");
  EXPECT_EQ(proposal.rooms[0].name, "room 3") << "the name follows the id";
  EXPECT_EQ(proposal.rooms[1].id, "room_2") << "no clash, no change";
  EXPECT_EQ(proposal.doors[0].id, "door_2");
  EXPECT_EQ(proposal.doors[0].room_a, "room_3") << "the door follows its room";
  EXPECT_EQ(proposal.doors[0].room_b, "room_2");
}

}  // namespace
}  // namespace errand::world
