#pragma once
// A small home for the simulator's tests, built in code so each test states what it relies on:
//
//   y=8 +-------------------------------+
//       |            bedroom            |   shelf (placeable, in) at (4..6, 7.2..7.8); Bob sits
//   y=4 +---door_kb---+-------door_lb---+   door_kb gap x 2..3, door_lb gap x 7..8
//       |  kitchen    d    living room  |   door_kl gap y 1..2 at x=5
//       |  table      |   cabinet       |   table (1..2, 1..2) with coke and milk; cabinet
//   y=0 +-------------+-----------------+   (8..9.5, 0.2..0.8) with a sponge; Jane waves
//      x=0           x=5              x=10

#include <memory>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world.hpp"

namespace errand::sim::testing {

inline std::shared_ptr<const knowledge::KnowledgeBase> test_knowledge() {
  return std::make_shared<const knowledge::KnowledgeBase>(knowledge::KnowledgeBase::load_from_string(R"(
version: 1
categories:
  - name: thing
  - name: drink
    parents: [thing]
  - name: cleaning_supply
    parents: [thing]
  - name: furniture
  - name: table
    parents: [furniture]
  - name: room
  - name: door
  - name: person
  - name: waving
  - name: standing
  - name: sitting
)", "test_knowledge.yaml"));
}

inline world::Polygon box(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Fills the cells of an axis-aligned box with `value`.
inline void fill(world::OccupancyGrid& grid, double x0, double y0, double x1, double y1, std::int8_t value) {
  for (double y = y0; y < y1; y += grid.resolution() / 2) {
    for (double x = x0; x < x1; x += grid.resolution() / 2) {
      if (auto cell = grid.world_to_cell({x, y})) grid.set_value(*cell, value);
    }
  }
}

inline world::OccupancyGrid home_grid() {
  world::OccupancyGrid grid(200, 160, 0.05, {}, world::free_cell);
  const std::int8_t wall = world::occupied_cell;
  fill(grid, 0, 0, 10, 0.1, wall);    // outer walls
  fill(grid, 0, 7.9, 10, 8, wall);
  fill(grid, 0, 0, 0.1, 8, wall);
  fill(grid, 9.9, 0, 10, 8, wall);
  fill(grid, 4.95, 0, 5.05, 1, wall);  // kitchen | living room, gap y 1..2
  fill(grid, 4.95, 2, 5.05, 4, wall);
  fill(grid, 0, 3.95, 2, 4.05, wall);  // kitchen | bedroom, gap x 2..3
  fill(grid, 3, 3.95, 7, 4.05, wall);  // living room | bedroom, gap x 7..8
  fill(grid, 8, 3.95, 10, 4.05, wall);
  fill(grid, 1, 1, 2, 2, wall);        // table
  fill(grid, 8, 0.2, 9.5, 0.8, wall);  // cabinet
  fill(grid, 4, 7.2, 6, 7.8, wall);    // shelf
  return grid;
}

inline world::SemanticMap home_map() {
  world::SemanticMap map;
  map.name = "test home";
  map.rooms = {{.id = "kitchen", .name = "kitchen", .outline = box(0, 0, 5, 4)},
               {.id = "living_room", .name = "living room", .outline = box(5, 0, 10, 4)},
               {.id = "bedroom", .name = "bedroom", .outline = box(0, 4, 10, 8)}};
  map.doors = {{.id = "door_kl", .name = "kitchen door", .room_a = "kitchen", .room_b = "living_room",
                .passage = {{5, 1}, {5, 2}}},
               {.id = "door_kb", .name = "bedroom door", .room_a = "kitchen", .room_b = "bedroom",
                .passage = {{2, 4}, {3, 4}}},
               {.id = "door_lb", .name = "back door", .room_a = "living_room", .room_b = "bedroom",
                .passage = {{7.5, 4}}}};
  map.locations = {
      {.id = "table", .name = "table", .category = "table", .room = "kitchen", .footprint = box(1, 1, 2, 2),
       .placeable = true, .volumes = {world::Relation::on}},
      {.id = "cabinet", .name = "cabinet", .category = "furniture", .room = "living_room",
       .footprint = box(8, 0.2, 9.5, 0.8), .placeable = true, .volumes = {world::Relation::on, world::Relation::in}},
      {.id = "shelf", .name = "shelf", .category = "furniture", .room = "bedroom", .footprint = box(4, 7.2, 6, 7.8),
       .placeable = true, .volumes = {world::Relation::in}},
      {.id = "plant", .name = "plant", .category = "furniture", .room = "living_room",
       .footprint = box(9.3, 3.3, 9.7, 3.7), .placeable = false}};
  map.objects = {
      {.id = "coke", .name = "coke", .category = "drink", .size = world::Size3{0.07, 0.07, 0.12}, .weight = 0.35,
       .placement = {.location = "table"}},
      {.id = "milk", .name = "milk", .category = "drink", .size = world::Size3{0.1, 0.07, 0.2}, .weight = 1.05,
       .placement = {.location = "table"}},
      {.id = "sponge", .name = "sponge", .category = "cleaning_supply", .size = world::Size3{0.1, 0.07, 0.03},
       .weight = 0.02, .placement = {.location = "cabinet"}}};
  map.people = {{.id = "jane", .name = "Jane", .pose = "standing", .gesture = "waving",
                 .clothing = {{"white", "shirt"}}, .position = {7.0, 2.5, 0.0},
                 .answers = {{"what is your favourite drink", "milk"}}},
                {.id = "bob", .name = "Bob", .pose = "sitting", .position = {2.0, 6.0, 0.0}, .location = ""}};
  return map;
}

inline world::World home_world() { return world::World(home_map(), home_grid(), test_knowledge()); }

// Options with no faults and short, round durations; the robot starts in the kitchen.
inline SimOptions quiet_options(std::uint64_t seed = 7) {
  SimOptions options;
  options.seed = seed;
  options.config.answers["what is the capital of korea"] = "Seoul";
  options.tasks.default_timeout = 300.0;
  options.start_pose = world::Pose2D{3.5, 2.5, 0.0};
  return options;
}

}  // namespace errand::sim::testing
