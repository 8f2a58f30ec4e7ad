#include <gtest/gtest.h>

#include "errand/world/semantic_file.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

const char* const example = R"(version: 1
name: tiny flat
rooms:
  - id: kitchen
    synonyms: [cookery]
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: hall
    name: entrance hall
    category: entrance_hall
    outline: [[4, 0], [6, 0], [6, 3], [4, 3]]
doors:
  - id: kitchen_door
    rooms: [kitchen, hall]
    passage: [4, 1.5]
    open: false
locations:
  - id: counter
    category: counter
    room: kitchen
    footprint: [[0, 0], [2, 0], [2, 0.6], [0, 0.6]]
    placeable: true
    volumes: [on]
objects:
  - id: cup
    category: cup
    size: [0.08, 0.08, 0.1]
    weight: 0.2
    on: counter
  - id: ball
    category: toy
    at: [1, 2]
people:
  - id: ann
    name: Ann
    pose: standing
    gesture: waving
    clothing:
      - {color: red, garment: t shirt}
    position: [3, 2]
    answers:
      what is your name: Ann
)";

TEST(WorldSemanticFile, ReadsEveryLayer) {
  SemanticMap map = parse_semantic_yaml(example, "semantic.yaml");
  EXPECT_EQ(map.name, "tiny flat");
  ASSERT_EQ(map.rooms.size(), 2u);
  EXPECT_EQ(map.rooms[0].name, "kitchen");  // defaults to the id
  EXPECT_EQ(map.rooms[0].category, "room");
  EXPECT_EQ(map.rooms[0].synonyms, (std::vector<std::string>{"cookery"}));
  EXPECT_EQ(map.rooms[1].name, "entrance hall");
  EXPECT_EQ(map.rooms[0].outline.size(), 4u);
  ASSERT_EQ(map.doors.size(), 1u);
  EXPECT_EQ(map.doors[0].passage, (std::vector<Point2>{{4, 1.5}}));
  EXPECT_FALSE(map.doors[0].open);
  ASSERT_EQ(map.locations.size(), 1u);
  EXPECT_TRUE(map.locations[0].placeable);
  EXPECT_EQ(map.locations[0].volumes, (std::vector<Relation>{Relation::on}));
  ASSERT_EQ(map.objects.size(), 2u);
  EXPECT_EQ(map.objects[0].placement.location, "counter");
  EXPECT_EQ(map.objects[0].placement.relation, Relation::on);
  EXPECT_DOUBLE_EQ(*map.objects[0].weight, 0.2);
  EXPECT_EQ(map.objects[1].placement.position, (Point2{1, 2}));
  EXPECT_FALSE(map.objects[1].size);
  ASSERT_EQ(map.people.size(), 1u);
  EXPECT_EQ(map.people[0].clothing, (std::vector<Clothing>{{"red", "t shirt"}}));
  EXPECT_EQ(map.people[0].position, (Pose2D{3, 2, 0}));
  EXPECT_EQ(map.people[0].answers.at("what is your name"), "Ann");
}

TEST(WorldSemanticFile, WritingAndReadingGivesTheSameMap) {
  SemanticMap map = testing::test_home();
  map.rooms[0].outline[0] = {0.1, -1e-7};  // numbers that need every digit
  map.people[0].answers["null"] = "~";      // words YAML would read as nothing
  std::string text = to_semantic_yaml(map);
  EXPECT_EQ(parse_semantic_yaml(text, "round.yaml"), map);
  SemanticMap example_map = parse_semantic_yaml(example, "semantic.yaml");
  EXPECT_EQ(parse_semantic_yaml(to_semantic_yaml(example_map), "again.yaml"), example_map);
}

std::size_t error_line(const std::string& text);

const char* const unplaced_example = R"(version: 1
rooms:
  - id: room_1
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
    proposed: true
unplaced:
  rooms:
    - id: kitchen
      category: kitchen
  locations:
    - id: table
      category: table
      room: kitchen
      placeable: true
      volumes: [on]
  objects:
    - id: cup
      category: cup
      weight: 0.2
      on: table
    - id: sponge
      category: cleaning_supply
)";

TEST(WorldSemanticFile, ProposedRoomsAndUnplacedEntitiesRoundTrip) {
  SemanticMap map = parse_semantic_yaml(unplaced_example, "semantic.yaml");
  ASSERT_EQ(map.rooms.size(), 1u);
  EXPECT_TRUE(map.rooms[0].proposed);
  ASSERT_EQ(map.unplaced.rooms.size(), 1u);
  EXPECT_TRUE(map.unplaced.rooms[0].outline.empty());
  EXPECT_EQ(map.unplaced.rooms[0].category, "kitchen");
  ASSERT_EQ(map.unplaced.locations.size(), 1u);
  EXPECT_EQ(map.unplaced.locations[0].room, "kitchen");
  EXPECT_TRUE(map.unplaced.locations[0].footprint.empty());
  ASSERT_EQ(map.unplaced.objects.size(), 2u);
  EXPECT_EQ(map.unplaced.objects[0].placement.location, "table");
  EXPECT_EQ(map.unplaced.objects[1].placement.location, "");  // where it usually is is not known
  EXPECT_EQ(parse_semantic_yaml(to_semantic_yaml(map), "again.yaml"), map);
  // A world without either writes neither.
  std::string plain = to_semantic_yaml(testing::test_home());
  EXPECT_EQ(plain.find("unplaced"), std::string::npos);
  EXPECT_EQ(plain.find("proposed"), std::string::npos);
}

TEST(WorldSemanticFile, UnplacedEntitiesHaveNoGeometry) {
  EXPECT_EQ(error_line("unplaced:\n  rooms:\n    - id: a\n      outline: [[0, 0], [1, 0], [0, 1]]\n"), 4u);
  EXPECT_EQ(error_line("unplaced:\n  locations:\n    - id: a\n      footprint: [[0, 0]]\n"), 4u);
  EXPECT_EQ(error_line("unplaced:\n  objects:\n    - id: a\n      at: [1, 2]\n"), 4u);
  EXPECT_EQ(error_line("unplaced:\n  objects:\n    - id: a\n      on: t\n      in: u\n"), 3u);
  EXPECT_EQ(error_line("unplaced:\n  people:\n    - id: p\n"), 2u);
  EXPECT_EQ(error_line("unplaced: [a]\n"), 1u);
}

TEST(WorldSemanticFile, AnEmptyFileIsAnEmptyWorld) {
  EXPECT_EQ(parse_semantic_yaml("", "empty.yaml"), SemanticMap{});
  EXPECT_EQ(parse_semantic_yaml("# nothing yet\n", "empty.yaml"), SemanticMap{});
}

std::size_t error_line(const std::string& text);

std::size_t error_line(const std::string& text) {
  try {
    (void)parse_semantic_yaml(text, "semantic.yaml");
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, "semantic.yaml");
    return error.where().line;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return 0;
}

TEST(WorldSemanticFile, ShapeErrorsNameTheLine) {
  EXPECT_EQ(error_line("rooms:\n  - id: a\n    outline: [[0, 0], [1]]\n"), 3u);
  EXPECT_EQ(error_line("rooms:\n  - name: a\n    outline: []\n"), 2u);                  // no id
  EXPECT_EQ(error_line("rooms:\n  - id: a\n    outlin: [[0, 0]]\n"), 3u);               // typo
  EXPECT_EQ(error_line("objects:\n  - id: a\n    on: t\n    at: [1, 2]\n"), 2u);         // two places
  EXPECT_EQ(error_line("objects:\n  - id: a\n    category: b\n"), 2u);                   // no place
  EXPECT_EQ(error_line("objects:\n  - id: a\n    at: [1, 2]\n    weight: heavy\n"), 4u);
  EXPECT_EQ(error_line("locations:\n  - id: a\n    volumes: [under]\n"), 3u);
  EXPECT_EQ(error_line("doors:\n  - id: d\n    rooms: [a]\n    passage: [1, 1]\n"), 3u);
  EXPECT_EQ(error_line("people:\n  - id: p\n    position: [1]\n"), 3u);
  EXPECT_EQ(error_line("people:\n  - id: p\n    position: [1, 2]\n    answers: [x]\n"), 4u);
  EXPECT_EQ(error_line("rooms: 3\n"), 1u);
  EXPECT_EQ(error_line("version: 2\n"), 1u);
  EXPECT_EQ(error_line("rooms:\n  - id: [a, b]\n"), 2u);
  EXPECT_GT(error_line("rooms: [\n"), 0u);                                                // syntax
  EXPECT_EQ(error_line("name: flat\nrooms:\n  - id: caf\xc3\n"), 3u);                       // not UTF-8
  EXPECT_GT(error_line("- just\n- a list\n"), 0u);
  EXPECT_EQ(error_line("rooms:\n  - id: a\n    outline: [[0, .nan], [1, 1], [0, 1]]\n"), 3u);
  // Beyond what Boost.Geometry's robust arithmetic takes (found by fuzz_world_semantic).
  EXPECT_EQ(error_line("rooms:\n  - id: a\n    outline: [[2e71, 1], [3, 1], [3, 3]]\n"), 3u);
}

}  // namespace
}  // namespace errand::world
