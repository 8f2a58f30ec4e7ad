#include <gtest/gtest.h>

#include <algorithm>

#include "errand/world/world.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

std::vector<Diagnostic> diagnostics(const SemanticMap& map) {
  return World(map, {}, testing::test_knowledge()).validate();
}

bool has(const std::vector<Diagnostic>& found, const std::string& entity, const std::string& code,
         Severity severity = Severity::error) {
  return std::any_of(found.begin(), found.end(), [&](const Diagnostic& d) {
    return d.entity == entity && d.code == code && d.severity == severity;
  });
}

TEST(WorldValidation, TheTestHomeHasNoErrors) {
  auto found = diagnostics(testing::test_home());
  for (const Diagnostic& d : found) {
    EXPECT_NE(d.severity, Severity::error) << d.entity << " " << d.code << ": " << d.message;
  }
  EXPECT_FALSE(has_errors(found));
}

TEST(WorldValidation, UnplacedEntitiesAreOneWarningAndTakeTheirIds) {
  SemanticMap map = testing::test_home();
  EXPECT_FALSE(has(diagnostics(map), "", "not_placed", Severity::warning));
  map.unplaced.locations.push_back({.id = "wardrobe", .name = "wardrobe", .category = "wardrobe"});
  map.unplaced.objects.push_back({.id = "sock", .name = "sock", .category = "cup"});
  map.unplaced.objects.push_back({.id = "hat", .name = "hat", .category = "cup"});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "", "not_placed", Severity::warning));
  EXPECT_FALSE(has_errors(found)) << "what is left to place is not wrong";
  auto summary = std::find_if(found.begin(), found.end(), [](const Diagnostic& d) { return d.code == "not_placed"; });
  EXPECT_NE(summary->message.find("1 location and 2 objects are not on the map yet"), std::string::npos) << summary->message;
  // An unplaced entity still owns its id: placing another with it is an error.
  map.unplaced.rooms.push_back({.id = map.rooms.front().id, .name = "again"});
  EXPECT_TRUE(has(diagnostics(map), map.rooms.front().id, "duplicate_id"));
}

TEST(WorldValidation, OverlappingRoomsAreErrorsButSharedWallsAreNot) {
  SemanticMap map = testing::test_home();
  map.rooms.push_back({.id = "closet", .name = "closet", .outline = {{8, 3}, {10, 3}, {10, 5}, {8, 5}}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "closet", "room_overlap"));  // lower id of closet/hallway and closet/kitchen
  EXPECT_FALSE(has(found, "kitchen", "room_overlap"));
  EXPECT_FALSE(has(found, "bedroom", "room_overlap"));
}

TEST(WorldValidation, BadRoomPolygons) {
  SemanticMap map = testing::test_home();
  map.rooms.push_back({.id = "bowtie", .name = "bowtie", .outline = {{20, 20}, {24, 22}, {24, 20}, {20, 21}}});
  map.rooms.push_back({.id = "line", .name = "line", .outline = {{30, 30}, {31, 31}}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "bowtie", "room_self_intersection"));
  EXPECT_TRUE(has(found, "line", "room_invalid_polygon"));
}

TEST(WorldValidation, LocationsOutsideRoomsExceptDoorsOfTheHome) {
  SemanticMap map = testing::test_home();
  map.locations.push_back({.id = "shed", .name = "shed", .category = "cabinet", .footprint = {{-3, -3}, {-2, -3}, {-2, -2}}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "shed", "location_outside_rooms"));
  EXPECT_FALSE(has(found, "entrance", "location_outside_rooms"));
}

TEST(WorldValidation, DoorsMustLieOnTheWallsOfBothRooms) {
  SemanticMap map = testing::test_home();
  map.doors[0].passage = {{4, 1}, {4, 2}};  // inside the living room, a metre from the kitchen wall
  map.doors[1].passage = {{1, 4.1}};        // within the tolerance
  map.doors.push_back({.id = "door_loop", .name = "loop", .room_a = "kitchen", .room_b = "kitchen", .passage = {{7, 0}}});
  map.doors.push_back({.id = "door_nowhere", .name = "nowhere", .room_a = "kitchen", .room_b = "garden", .passage = {{9, 2}}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "door_living_kitchen", "door_not_on_boundary"));
  EXPECT_FALSE(has(found, "door_living_bedroom", "door_not_on_boundary"));
  EXPECT_TRUE(has(found, "door_loop", "door_same_room"));
  EXPECT_TRUE(has(found, "door_nowhere", "unknown_reference"));
}

TEST(WorldValidation, UnknownCategoriesAndAttributes) {
  SemanticMap map = testing::test_home();
  map.objects[0].category = "unicorn";
  map.people[0].gesture = "juggling";
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "cola_1", "unknown_category"));
  EXPECT_TRUE(has(found, "jane", "unknown_attribute", Severity::warning));
  // Without a knowledge base categories are not checked.
  EXPECT_FALSE(has(World(map).validate(), "cola_1", "unknown_category"));
}

TEST(WorldValidation, ObjectsOnlyWhereLocationsTakeThem) {
  SemanticMap map = testing::test_home();
  map.objects[0].placement = {"refrigerator", Relation::on, std::nullopt};  // takes objects only inside
  map.objects[1].placement = {"sofa", Relation::in, std::nullopt};
  map.objects[2].placement = {"garden_table", Relation::on, std::nullopt};
  map.objects.push_back({.id = "ghost", .name = "ghost", .category = "cola", .placement = {"", Relation::on, std::nullopt}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "cola_1", "not_placeable"));
  EXPECT_TRUE(has(found, "juice_1", "not_placeable"));
  EXPECT_TRUE(has(found, "towel_1", "unknown_reference"));
  EXPECT_TRUE(has(found, "ghost", "object_without_place"));
}

TEST(WorldValidation, ReferencesAndDuplicates) {
  SemanticMap map = testing::test_home();
  map.locations[0].room = "garage";
  map.people[0].location = "armchair";
  map.objects.push_back({.id = "kitchen", .name = "pan", .category = "cola", .placement = {"cabinet", Relation::in, {}}});
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "cabinet", "unknown_reference"));
  EXPECT_TRUE(has(found, "jane", "unknown_reference"));
  EXPECT_TRUE(has(found, "kitchen", "duplicate_id"));
}

TEST(WorldValidation, Warnings) {
  SemanticMap map = testing::test_home();
  map.locations[2].room = "kitchen";  // the sofa stands in the living room
  map.objects[0].size.reset();
  map.people[1].position = {20, 20, 0};
  map.rooms[1].synonyms = {"living room"};
  auto found = diagnostics(map);
  EXPECT_TRUE(has(found, "sofa", "location_room_mismatch", Severity::warning));
  EXPECT_TRUE(has(found, "cola_1", "object_without_size", Severity::warning));
  EXPECT_TRUE(has(found, "bob", "person_outside_rooms", Severity::warning));
  EXPECT_TRUE(has(found, "living_room", "duplicate_name", Severity::warning) ||
              has(found, "kitchen", "duplicate_name", Severity::warning));
  EXPECT_FALSE(has_errors(found));
}

TEST(WorldValidation, DiagnosticsAreSortedByEntity) {
  SemanticMap map = testing::test_home();
  map.objects[0].category = "unicorn";
  map.locations[0].room = "garage";
  auto found = diagnostics(map);
  EXPECT_TRUE(std::is_sorted(found.begin(), found.end(),
                             [](const Diagnostic& a, const Diagnostic& b) { return a.entity < b.entity; }));
}

}  // namespace
}  // namespace errand::world
