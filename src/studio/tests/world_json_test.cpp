#include <gtest/gtest.h>

#include "errand/studio/world_json.hpp"
#include "studio_fixture.hpp"

namespace errand::studio {
namespace {

using nlohmann::json;

TEST(WorldJson, RoundTripsEveryLayer) {
  auto map = testing::small_home();
  map.objects[0].size = world::Size3{0.1, 0.08, 0.12};
  map.objects[0].weight = 0.3;
  map.objects.push_back({.id = "ball", .name = "ball", .category = "toy",
                         .placement = {.location = "", .relation = world::Relation::on, .position = world::Point2{3, 4}}});
  map.people[0].clothing.push_back({"red", "shirt"});
  map.people[0].answers["favourite drink"] = "tea";
  map.people[0].synonyms = {"the lady"};
  map.locations[0].volumes.push_back(world::Relation::in);
  EXPECT_EQ(semantic_map_from_json(to_json(map)), map);
  EXPECT_EQ(semantic_map_from_json(json::parse(to_json(map).dump())), map);
}

std::string error_of(const std::string& text, const std::vector<std::string>& ignored = {});

TEST(WorldJson, RoundTripsProposedRoomsAndUnplacedEntities) {
  auto map = testing::small_home();
  map.rooms[0].proposed = true;
  map.unplaced.rooms.push_back({.id = "bedroom", .name = "bedroom", .category = "bedroom"});
  map.unplaced.locations.push_back({.id = "bed", .name = "bed", .category = "bed", .room = "bedroom", .placeable = true});
  map.unplaced.objects.push_back({.id = "pillow", .name = "pillow", .category = "toy", .placement = {.location = "bed"}});
  EXPECT_EQ(semantic_map_from_json(json::parse(to_json(map).dump())), map);
}

TEST(WorldJson, AnUnplacedEntityWithAPlaceIsRefused) {
  EXPECT_EQ(error_of(R"({"unplaced": {"rooms": [{"id": "a", "outline": [{"x": 0, "y": 0}]}]}})"),
            "unplaced.rooms[0].outline: an unplaced entity has no place on the map yet; place it in its layer");
  EXPECT_EQ(error_of(R"({"unplaced": {"objects": [{"id": "c", "placement": {"position": {"x": 1, "y": 2}}}]}})"),
            "unplaced.objects[0].placement.position: an unplaced entity has no place on the map yet; place it in its layer");
  EXPECT_EQ(error_of(R"({"unplaced": {"people": []}})"), "unplaced.people: unknown field");
  EXPECT_EQ(error_of(R"({"unplaced": {"rooms": [{"id": "a", "outline": []}]}})"), "no error");
}

TEST(WorldJson, MissingLayersAreEmptyAndDefaultsApply) {
  auto map = semantic_map_from_json(json::parse(R"({"rooms": [{"id": "hall", "outline": []}]})"));
  ASSERT_EQ(map.rooms.size(), 1u);
  EXPECT_EQ(map.rooms[0].category, "room");
  EXPECT_TRUE(map.people.empty());
}

std::string error_of(const std::string& text, const std::vector<std::string>& ignored) {
  try {
    (void)semantic_map_from_json(json::parse(text), ignored);
  } catch (const JsonShapeError& error) {
    return error.what();
  }
  return "no error";
}

TEST(WorldJson, ShapeErrorsSayWhere) {
  EXPECT_EQ(error_of("[]"), "expected an object, got a list");
  EXPECT_EQ(error_of(R"({"rooms": {}})"), "rooms: expected a list, got an object");
  EXPECT_EQ(error_of(R"({"rooms": [{"name": "x"}]})"), "rooms[0].id: missing");
  EXPECT_EQ(error_of(R"({"rooms": [{"id": ""}]})"), "rooms[0].id: must not be empty");
  EXPECT_EQ(error_of(R"({"rooms": [{"id": 7}]})"), "rooms[0].id: expected a string, got a number");
  EXPECT_EQ(error_of(R"({"rooms": [{"id": "a", "outline": [{"x": 1}]}]})"), "rooms[0].outline[0]: a point needs both x and y");
  EXPECT_EQ(error_of(R"({"doors": [{"id": "d", "open": "yes"}]})"), "doors[0].open: expected true or false, got a string");
  EXPECT_EQ(error_of(R"({"locations": [{"id": "t", "volumes": ["under"]}]})"),
            "locations[0].volumes[0]: expected \"on\" or \"in\", got \"under\"");
  EXPECT_EQ(error_of(R"({"objects": [{"id": "c", "placement": {"position": {"x": 1, "y": "2"}}}]})"),
            "objects[0].placement.position.y: expected a number, got a string");
  EXPECT_EQ(error_of(R"({"people": [{"id": "p", "answers": {"q": 1}}]})"), "people[0].answers.q: expected a string, got a number");
  EXPECT_EQ(error_of(R"({"revision": 3})"), "revision: unknown field");
  EXPECT_EQ(error_of(R"({"revision": 3})", {"revision"}), "no error");
}

}  // namespace
}  // namespace errand::studio
