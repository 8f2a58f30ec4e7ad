#pragma once
// A small home used by the world tests, built in code as the arena importer builds worlds:
//
//   y=8 +--------+
//       |bedroom |            (L-shaped: (0,4) (5,4) (5,6) (2,6) (2,8) (0,8))
//   y=6 |   +----+--------+
//       |   |  hallway    |
//   y=4 +---+----+--------+
//       | living | kitchen|
//       | room   |        |
//   y=0 +--------+--------+
//       x=0     x=5      x=9

#include <memory>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/world.hpp"

namespace errand::world::testing {

inline std::shared_ptr<const knowledge::KnowledgeBase> test_knowledge() {
  static auto knowledge = [] {
    std::vector<knowledge::CategorySpec> extra;
    auto category = [&](std::string name, std::vector<std::string> parents) {
      knowledge::CategorySpec spec;
      spec.name = std::move(name);
      spec.parents = std::move(parents);
      extra.push_back(std::move(spec));
    };
    category("drink", {"grippable_object"});
    category("cola", {"drink"});
    category("juice", {"drink"});
    category("fabric", {"grippable_object"});
    return std::make_shared<const knowledge::KnowledgeBase>(knowledge::KnowledgeBase::load_default().extended(extra));
  }();
  return knowledge;
}

inline SemanticMap test_home() {
  SemanticMap map;
  map.name = "test home";
  map.rooms = {
      {.id = "living_room", .name = "living room", .synonyms = {"lounge"}, .category = "living_room",
       .outline = {{0, 0}, {5, 0}, {5, 4}, {0, 4}}},
      {.id = "kitchen", .name = "kitchen", .category = "kitchen", .outline = {{5, 0}, {9, 0}, {9, 4}, {5, 4}}},
      {.id = "bedroom", .name = "bedroom", .category = "bedroom",
       .outline = {{0, 4}, {5, 4}, {5, 6}, {2, 6}, {2, 8}, {0, 8}}},
      {.id = "hallway", .name = "hallway", .category = "corridor", .outline = {{5, 4}, {9, 4}, {9, 6}, {5, 6}}},
  };
  map.doors = {
      {.id = "door_living_kitchen", .name = "kitchen door", .room_a = "living_room", .room_b = "kitchen",
       .passage = {{5, 1}, {5, 2}}},
      {.id = "door_living_bedroom", .name = "bedroom door", .room_a = "living_room", .room_b = "bedroom",
       .passage = {{1, 4}}},
      {.id = "door_kitchen_hallway", .name = "hallway door", .room_a = "kitchen", .room_b = "hallway",
       .passage = {{6.5, 4}, {7.5, 4}}},
      {.id = "door_bedroom_hallway", .name = "back door", .room_a = "bedroom", .room_b = "hallway",
       .passage = {{5, 5}}, .open = false},
  };
  map.locations = {
      {.id = "cabinet", .name = "cabinet", .category = "cabinet", .room = "kitchen",
       .footprint = {{8, 0.2}, {8.8, 0.2}, {8.8, 1}, {8, 1}}, .placeable = true,
       .volumes = {Relation::on, Relation::in}},
      {.id = "refrigerator", .name = "refrigerator", .synonyms = {"fridge"}, .category = "refrigerator",
       .room = "kitchen", .footprint = {{5.2, 3}, {6, 3}, {6, 3.8}, {5.2, 3.8}}, .volumes = {Relation::in}},
      {.id = "sofa", .name = "sofa", .category = "sofa", .room = "living_room",
       .footprint = {{1, 1}, {3, 1}, {3, 2}, {1, 2}}, .placeable = true, .volumes = {Relation::on}},
      {.id = "bed", .name = "bed", .category = "bed", .room = "bedroom",
       .footprint = {{0.2, 6}, {1.8, 6}, {1.8, 7.8}, {0.2, 7.8}}, .placeable = true, .volumes = {Relation::on}},
      {.id = "entrance", .name = "entrance", .category = "doorway", .footprint = {{-0.5, 2}}},
  };
  map.objects = {
      {.id = "cola_1", .name = "cola", .category = "cola", .size = Size3{0.07, 0.07, 0.12}, .weight = 0.35,
       .placement = {"cabinet", Relation::on, std::nullopt}},
      {.id = "juice_1", .name = "juice", .category = "juice", .size = Size3{0.06, 0.09, 0.2}, .weight = 1.1,
       .placement = {"refrigerator", Relation::in, std::nullopt}},
      {.id = "towel_1", .name = "hand towel", .category = "fabric", .size = Size3{0.3, 0.2, 0.01}, .weight = 0.1,
       .placement = {"", Relation::on, Point2{2, 3}}},
  };
  map.people = {
      {.id = "jane", .name = "Jane", .pose = "sitting", .gesture = "waving",
       .clothing = {{"white", "shirt"}}, .position = {2, 1.5, 0}, .location = "sofa",
       .answers = {{"favorite drink", "cola"}}},
      {.id = "bob", .name = "Bob", .pose = "standing", .position = {7, 5, 1.57}},
  };
  return map;
}

inline World test_world() { return World(test_home(), {}, test_knowledge()); }

}  // namespace errand::world::testing
