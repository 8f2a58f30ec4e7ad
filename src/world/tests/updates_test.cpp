#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "errand/world/world.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

TEST(WorldUpdates, AddMoveAndRemoveInOneBatch) {
  World world = testing::test_world();
  EXPECT_EQ(world.revision(), 0u);
  UpdateRequest request;
  request.add(Object{.id = "cola_2", .name = "cola", .category = "cola", .placement = {"sofa", Relation::on, {}}})
      .move_object("cola_1", {"cabinet", Relation::in, std::nullopt})
      .move_person("bob", {1, 7, 0}, "bed")
      .remove("towel_1")
      .set_door_open("door_bedroom_hallway", true);
  UpdateResult result = world.apply(request);
  ASSERT_TRUE(result.applied) << (result.problems.empty() ? "" : result.problems[0].message);
  EXPECT_EQ(result.revision, 1u);
  EXPECT_EQ(world.revision(), 1u);
  EXPECT_EQ(world.object("cola_2")->placement.location, "sofa");
  EXPECT_EQ(world.object("cola_1")->placement.relation, Relation::in);
  EXPECT_EQ(world.room_of("bob")->id, "bedroom");
  EXPECT_EQ(world.object("towel_1"), nullptr);
  EXPECT_FALSE(world.find("hand towel"));
  EXPECT_TRUE(world.door("door_bedroom_hallway")->open);
  EXPECT_EQ(world.entity_revision("cola_2"), 1u);
  EXPECT_EQ(world.entity_revision("jane"), 0u);
  EXPECT_EQ(world.objects({.room = "living_room"}).size(), 1u);
}

TEST(WorldUpdates, ABatchWithOneBadChangeChangesNothing) {
  World world = testing::test_world();
  SemanticMap before = world.semantic();
  UpdateRequest request;
  request.move_object("cola_1", {"sofa", Relation::on, std::nullopt}).move_object("unicorn", {"sofa", Relation::on, {}});
  UpdateResult result = world.apply(request);
  EXPECT_FALSE(result.applied);
  ASSERT_FALSE(result.problems.empty());
  EXPECT_EQ(result.problems[0].entity, "unicorn");
  EXPECT_EQ(result.problems[0].code, "unknown_reference");
  EXPECT_EQ(world.semantic(), before);
  EXPECT_EQ(world.revision(), 0u);
}

TEST(WorldUpdates, RefusesDuplicatesDanglingReferencesAndBadPlacements) {
  World world = testing::test_world();
  auto refused = [&](UpdateRequest request, const std::string& code) {
    UpdateResult result = world.apply(request);
    EXPECT_FALSE(result.applied);
    bool found = std::any_of(result.problems.begin(), result.problems.end(),
                             [&](const Diagnostic& d) { return d.code == code; });
    EXPECT_TRUE(found) << "expected " << code;
  };
  refused(UpdateRequest().add(Room{.id = "kitchen", .name = "kitchen"}), "duplicate_id");
  refused(UpdateRequest().remove("cabinet"), "unknown_reference");  // cola_1 still stands on it
  refused(UpdateRequest().remove("kitchen"), "unknown_reference");  // doors and locations use it
  refused(UpdateRequest().move_object("cola_1", {"refrigerator", Relation::on, {}}), "not_placeable");
  refused(UpdateRequest().put(Location{.id = "cola_1", .name = "x"}), "kind_mismatch");
  refused(UpdateRequest().remove("nothing"), "unknown_reference");
  EXPECT_EQ(world.revision(), 0u);
  // Removing the cabinet together with what stands on it is fine.
  EXPECT_TRUE(world.apply(UpdateRequest().remove("cola_1").remove("cabinet")).applied);
}

TEST(WorldUpdates, AnUnplacedEntityKeepsItsIdFromRunTimeUpdates) {
  SemanticMap map = testing::test_home();
  map.unplaced.objects.push_back({.id = "mug", .name = "mug", .category = "cup"});
  World world(std::move(map), {}, testing::test_knowledge());
  Object mug{.id = "mug", .name = "mug", .category = "cup", .placement = {.location = "", .position = Point2{1, 1}}};
  UpdateResult result = world.apply(UpdateRequest().add(mug));
  EXPECT_FALSE(result.applied);
  ASSERT_FALSE(result.problems.empty());
  EXPECT_EQ(result.problems.front().code, "duplicate_id");
  mug.id = "mug_2";
  EXPECT_TRUE(world.apply(UpdateRequest().add(mug)).applied) << "another id is fine";
}

TEST(WorldUpdates, KeepsTheRoomIndexInSync) {
  World world = testing::test_world();
  Room garden{.id = "garden", .name = "garden", .outline = {{9, 0}, {12, 0}, {12, 4}, {9, 4}}};
  ASSERT_TRUE(world.apply(UpdateRequest().add(garden)).applied);
  EXPECT_EQ(world.room_at({10, 2})->id, "garden");
  garden.outline = {{9, 0}, {15, 0}, {15, 4}, {9, 4}};
  ASSERT_TRUE(world.apply(UpdateRequest().put(garden)).applied);
  EXPECT_EQ(world.room_at({14, 2})->id, "garden");
  ASSERT_TRUE(world.apply(UpdateRequest().remove("garden")).applied);
  EXPECT_EQ(world.room_at({10, 2}), nullptr);
  EXPECT_EQ(world.revision(), 3u);
}

TEST(WorldUpdates, ReplacesTheGrid) {
  World world = testing::test_world();
  EXPECT_FALSE(world.is_free(Point2{1, 1}));
  ASSERT_TRUE(world.apply(UpdateRequest().set_grid(OccupancyGrid(20, 20, 0.5, {}, free_cell))).applied);
  EXPECT_TRUE(world.is_free(Point2{1, 1}));
  EXPECT_EQ(world.grid_revision(), 1u);
}

TEST(WorldUpdates, CopiesAreIndependent) {
  World world = testing::test_world();
  World copy = world;
  ASSERT_TRUE(world.apply(UpdateRequest().remove("towel_1")).applied);
  EXPECT_NE(copy.object("towel_1"), nullptr);
  EXPECT_EQ(world.object("towel_1"), nullptr);
  EXPECT_EQ(copy.room_at({2, 2})->id, "living_room");
}

}  // namespace
}  // namespace errand::world
