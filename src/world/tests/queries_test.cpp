#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "errand/world/world.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

std::string room_id_at(const World& world, Point2 p) {
  const Room* room = world.room_at(p);
  return room == nullptr ? "" : room->id;
}

TEST(WorldRoomAt, FindsTheRoomContainingAnInteriorPoint) {
  World world = testing::test_world();
  EXPECT_EQ(room_id_at(world, {2, 2}), "living_room");
  EXPECT_EQ(room_id_at(world, {7, 2}), "kitchen");
  EXPECT_EQ(room_id_at(world, {7, 5}), "hallway");
}

TEST(WorldRoomAt, HandlesNonConvexRooms) {
  World world = testing::test_world();
  EXPECT_EQ(room_id_at(world, {1, 7}), "bedroom");   // the upper arm of the L
  EXPECT_EQ(room_id_at(world, {4, 5}), "bedroom");   // the lower arm
  EXPECT_EQ(room_id_at(world, {4, 7}), "");          // the notch of the L is outside
}

TEST(WorldRoomAt, PointsOutsideEveryRoomHaveNoRoom) {
  World world = testing::test_world();
  EXPECT_EQ(world.room_at({-1, 2}), nullptr);
  EXPECT_EQ(world.room_at({10, 10}), nullptr);
  EXPECT_EQ(world.room_at({std::nan(""), 1}), nullptr);
}

TEST(WorldRoomAt, EdgesAndVerticesBelongToTheRoom) {
  World world = testing::test_world();
  EXPECT_EQ(room_id_at(world, {0, 2}), "living_room");  // outer wall
  EXPECT_EQ(room_id_at(world, {0, 0}), "living_room");  // outer corner
  EXPECT_EQ(room_id_at(world, {9, 0}), "kitchen");
  EXPECT_EQ(room_id_at(world, {2, 8}), "bedroom");      // corner of the L
  EXPECT_EQ(room_id_at(world, {2, 7}), "bedroom");      // inner wall of the L
  EXPECT_EQ(room_id_at(world, {2, 6}), "bedroom");      // reflex vertex
}

TEST(WorldRoomAt, SharedWallsGoToTheLowestRoomId) {
  World world = testing::test_world();
  // x = 5 between living_room and kitchen: "kitchen" < "living_room".
  EXPECT_EQ(room_id_at(world, {5, 2}), "kitchen");
  auto both = world.rooms_at({5, 2});
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0]->id, "kitchen");
  EXPECT_EQ(both[1]->id, "living_room");
  // The corner shared by four rooms.
  auto four = world.rooms_at({5, 4});
  ASSERT_EQ(four.size(), 4u);
  EXPECT_EQ(room_id_at(world, {5, 4}), "bedroom");
}

TEST(WorldFindByName, ResolvesIdsNamesAndSynonymsNormalized) {
  World world = testing::test_world();
  EXPECT_EQ(world.find("living_room")->id, "living_room");
  EXPECT_EQ(world.find("Living Room")->id, "living_room");
  EXPECT_EQ(world.find("lounge")->id, "living_room");
  EXPECT_EQ(world.find("FRIDGE")->id, "refrigerator");
  EXPECT_EQ(world.find("hand-towel")->id, "towel_1");
  EXPECT_EQ(world.find("jane")->kind, EntityKind::person);
  EXPECT_FALSE(world.find("unicorn"));
  EXPECT_FALSE(world.find("kitchen", EntityKind::location));
}

TEST(WorldFindByName, ReturnsEveryEntityThatUsesAName) {
  SemanticMap map = testing::test_home();
  map.objects.push_back({.id = "cola_2", .name = "cola", .category = "cola", .placement = {"sofa", Relation::on, {}}});
  World world(map, {}, testing::test_knowledge());
  auto all = world.find_all("cola");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, "cola_1");
  EXPECT_EQ(all[1].id, "cola_2");
}

TEST(WorldSelect, FindsObjectsOfACategoryWithItsDescendants) {
  World world = testing::test_world();
  auto drinks = world.objects({.category = "drink"});
  ASSERT_EQ(drinks.size(), 2u);
  EXPECT_EQ(drinks[0]->id, "cola_1");
  EXPECT_EQ(drinks[1]->id, "juice_1");
  EXPECT_EQ(world.objects({.category = "cola"}).size(), 1u);
  EXPECT_TRUE(world.objects({.category = "fabric", .room = "kitchen"}).empty());
}

TEST(WorldSelect, FiltersByRoomThroughLocationsAndPositions) {
  World world = testing::test_world();
  auto kitchen = world.objects({.room = "kitchen"});
  ASSERT_EQ(kitchen.size(), 2u);
  auto living = world.objects({.room = "living room"});  // a name works as well as an id
  ASSERT_EQ(living.size(), 1u);
  EXPECT_EQ(living[0]->id, "towel_1");
  auto people = world.people({.room = "hallway"});
  ASSERT_EQ(people.size(), 1u);
  EXPECT_EQ(people[0]->id, "bob");
}

TEST(WorldSelect, FiltersByLocationAndVolume) {
  World world = testing::test_world();
  EXPECT_EQ(world.objects({.location = "cabinet"}).size(), 1u);
  EXPECT_EQ(world.objects({.location = "cabinet", .relation = Relation::in}).size(), 0u);
  EXPECT_EQ(world.objects({.location = "fridge", .relation = Relation::in}).size(), 1u);
  auto at_sofa = world.people({.location = "sofa"});
  ASSERT_EQ(at_sofa.size(), 1u);
  EXPECT_EQ(at_sofa[0]->name, "Jane");
}

TEST(WorldSelect, FindsLocationsByCategoryAncestor) {
  World world = testing::test_world();
  auto furniture = world.locations({.category = "furniture", .room = "kitchen"});
  std::vector<std::string> ids;
  for (const Location* l : furniture) ids.push_back(l->id);
  EXPECT_NE(std::find(ids.begin(), ids.end(), "cabinet"), ids.end());
  auto rooms = world.select({.kind = EntityKind::room, .category = "room"});
  EXPECT_EQ(rooms.size(), 4u);  // corridor is a room
}

TEST(WorldNearest, FindsTheClosestEntityOfACategory) {
  World world = testing::test_world();
  auto nearest = world.nearest({8.5, 2}, {.category = "drink"});
  ASSERT_TRUE(nearest);
  EXPECT_EQ(nearest->entity.id, "cola_1");
  nearest = world.nearest({5.5, 3.5}, {.category = "drink"});
  EXPECT_EQ(nearest->entity.id, "juice_1");
  auto furniture = world.nearest({2, 1.5}, {.kind = EntityKind::location});
  ASSERT_TRUE(furniture);
  EXPECT_EQ(furniture->entity.id, "sofa");
  EXPECT_DOUBLE_EQ(furniture->distance, 0.0);  // inside its footprint
  EXPECT_FALSE(world.nearest({0, 0}, {.category = "unicorn"}));
}

TEST(WorldPositions, EveryEntityHasAPlaceAndARoom) {
  World world = testing::test_world();
  EXPECT_EQ(world.room_of("cola_1")->id, "kitchen");
  EXPECT_EQ(world.room_of("towel_1")->id, "living_room");
  EXPECT_EQ(world.room_of("jane")->id, "living_room");
  EXPECT_EQ(world.room_of("bed")->id, "bedroom");
  EXPECT_EQ(world.room_of("entrance"), nullptr);
  Point2 bedroom = *world.position_of("bedroom");
  EXPECT_EQ(world.room_at(bedroom)->id, "bedroom");  // inside the L, not in its notch
  Point2 cola = *world.position_of("cola_1");
  EXPECT_NEAR(cola.x, 8.4, 1e-9);
  EXPECT_NEAR(cola.y, 0.6, 1e-9);
  EXPECT_FALSE(world.position_of("nothing"));
}

TEST(WorldRoomGraph, ListsDoorsOutOfARoom) {
  World world = testing::test_world();
  auto links = world.room_links("hallway");
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].door, "door_bedroom_hallway");
  EXPECT_EQ(links[0].room, "bedroom");
  EXPECT_FALSE(links[0].open);
  EXPECT_EQ(links[1].room, "kitchen");
}

TEST(WorldRoomGraph, PathAvoidsClosedDoorsUnlessAsked) {
  World world = testing::test_world();
  auto path = world.room_path("bedroom", "hallway");
  ASSERT_TRUE(path);
  EXPECT_EQ(path->rooms, (std::vector<std::string>{"bedroom", "living_room", "kitchen", "hallway"}));
  EXPECT_EQ(path->doors, (std::vector<std::string>{"door_living_bedroom", "door_living_kitchen", "door_kitchen_hallway"}));
  auto direct = world.room_path("bedroom", "hallway", {.through_closed_doors = true});
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->rooms, (std::vector<std::string>{"bedroom", "hallway"}));
  EXPECT_LT(direct->length, path->length);
}

TEST(WorldRoomGraph, PathToItselfAndUnreachableRooms) {
  SemanticMap map = testing::test_home();
  map.rooms.push_back({.id = "attic", .name = "attic", .outline = {{20, 20}, {22, 20}, {22, 22}, {20, 22}}});
  World world(map, {}, testing::test_knowledge());
  auto same = world.room_path("kitchen", "kitchen");
  ASSERT_TRUE(same);
  EXPECT_EQ(same->rooms, (std::vector<std::string>{"kitchen"}));
  EXPECT_TRUE(same->doors.empty());
  EXPECT_FALSE(world.room_path("kitchen", "attic"));
  EXPECT_FALSE(world.room_path("kitchen", "nowhere"));
}

TEST(WorldFreeSpace, ReadsTheGridUnderAPose) {
  OccupancyGrid grid(10, 10, 0.5, {0, 0, 0}, free_cell);
  grid.set_state({4, 4}, CellState::occupied);  // covers [2, 2.5) x [2, 2.5)
  grid.set_state({0, 9}, CellState::unknown);
  World world(testing::test_home(), grid, testing::test_knowledge());
  EXPECT_TRUE(world.is_free(Point2{1, 1}));
  EXPECT_FALSE(world.is_free(Point2{2.2, 2.2}));
  EXPECT_FALSE(world.is_free(Point2{0.2, 4.8}));
  EXPECT_FALSE(world.is_free(Point2{-1, 1}));   // outside the grid
  EXPECT_TRUE(world.is_free(Pose2D{1, 1, 0}, 0.4));
  EXPECT_FALSE(world.is_free(Pose2D{1.6, 2.2, 0}, 0.6));  // the robot's circle touches the obstacle
  EXPECT_FALSE(World(testing::test_home()).is_free(Point2{1, 1}));  // no grid: nothing is known free
}

}  // namespace
}  // namespace errand::world
