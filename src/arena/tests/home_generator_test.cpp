// Procedural homes: valid, deterministic per seed, of the size asked for.
#include "errand/arena/home_generator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "errand/common/text.hpp"
#include "errand/world/world.hpp"

namespace errand::arena {
namespace {

const knowledge::KnowledgeBase& default_knowledge() {
  static const auto knowledge = knowledge::KnowledgeBase::load_default();
  return knowledge;
}

HomeWorld generate(std::size_t rooms, std::uint64_t seed, std::optional<std::size_t> objects = std::nullopt,
                   std::optional<std::size_t> people = std::nullopt) {
  return generate_home({rooms, seed, objects, people}, default_knowledge(), default_property_table(),
                       default_generator_vocabulary(default_knowledge()));
}

std::vector<Diagnostic> errors_of(const HomeWorld& home) {
  auto knowledge = default_knowledge().extended(home.categories);
  auto diagnostics = world::validate(home.map, &knowledge);
  std::erase_if(diagnostics, [](const Diagnostic& d) { return d.severity != Severity::error; });
  return diagnostics;
}

TEST(GeneratedHome, HasWhatWasAskedForAndValidates) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto home = generate(40, seed, 150, 12);
    EXPECT_EQ(home.map.rooms.size(), 40u);
    EXPECT_EQ(home.map.objects.size(), 150u);
    EXPECT_EQ(home.map.people.size(), 12u);
    auto errors = errors_of(home);
    for (const auto& e : errors) ADD_FAILURE() << "seed " << seed << ": " << e.entity << " " << e.code << ": " << e.message;
  }
}

TEST(GeneratedHome, TheSameSeedGivesTheSameHome) {
  auto a = generate(25, 9);
  auto b = generate(25, 9);
  auto c = generate(25, 10);
  EXPECT_EQ(a.map, b.map);
  EXPECT_EQ(a.grid, b.grid);
  EXPECT_NE(a.map, c.map);
}

TEST(GeneratedHome, RoomsVaryInShapeAndEveryRoomHasADoor) {
  auto home = generate(60, 4);
  std::set<std::size_t> vertex_counts;
  for (const auto& room : home.map.rooms) vertex_counts.insert(room.outline.size());
  EXPECT_TRUE(vertex_counts.count(4) && vertex_counts.count(6));
  std::set<std::string> rooms_with_doors;
  for (const auto& door : home.map.doors) {
    rooms_with_doors.insert(door.room_a);
    rooms_with_doors.insert(door.room_b);
  }
  EXPECT_EQ(rooms_with_doors.size(), 60u);
  auto knowledge = default_knowledge().extended(home.categories);
  world::World world(home.map, home.grid, std::make_shared<const knowledge::KnowledgeBase>(knowledge));
  EXPECT_TRUE(world.room_path(home.map.rooms.front().id, home.map.rooms.back().id).has_value());
}

TEST(GeneratedHome, ObjectsLieOnPlaceableFurnitureWhereTheirCategoryUsuallyIs) {
  auto home = generate(30, 5, 200);
  std::map<std::string, const world::Location*> locations;
  for (const auto& l : home.map.locations) locations[l.id] = &l;
  std::size_t on_usual_place = 0;
  auto knowledge = default_knowledge().extended(home.categories);
  for (const auto& o : home.map.objects) {
    ASSERT_TRUE(locations.count(o.placement.location)) << o.id;
    const auto& l = *locations[o.placement.location];
    EXPECT_TRUE(l.placeable);
    EXPECT_TRUE(world::covers(l.footprint, *o.placement.position));
    auto places = knowledge.usual_places(*knowledge.find(o.category));
    for (const auto& place : places) {
      if (normalize_name(l.name).rfind(normalize_name(place), 0) == 0) {
        ++on_usual_place;
        break;
      }
    }
  }
  EXPECT_GT(on_usual_place, home.map.objects.size() * 9 / 10);
}

TEST(GeneratedHome, NamesAreUniqueAndNumbered) {
  auto home = generate(30, 6);
  std::set<std::string> names;
  for (const auto& room : home.map.rooms) EXPECT_TRUE(names.insert(normalize_name(room.name)).second) << room.name;
  for (const auto& l : home.map.locations) EXPECT_TRUE(names.insert(normalize_name(l.name)).second) << l.name;
}

TEST(GeneratedHome, CountsOutOfRangeAreRefused) {
  EXPECT_THROW((void)generate(0, 1), std::invalid_argument);
  EXPECT_THROW((void)generate(max_generated_rooms + 1, 1), std::invalid_argument);
  EXPECT_THROW((void)generate(2, 1, max_generated_objects + 1), std::invalid_argument);
}

TEST(GeneratedHome, OneRoomHomesWork) {
  auto home = generate(1, 1, 5, 1);
  EXPECT_EQ(home.map.rooms.size(), 1u);
  EXPECT_TRUE(home.map.doors.empty());
  EXPECT_TRUE(errors_of(home).empty());
}

TEST(GeneratorVocabulary, BadFilesNameTheLine) {
  const auto& kb = default_knowledge();
  try {
    (void)parse_generator_vocabulary("rooms:\n  - {name: kitchen, category: spaceship}\n", "g.yaml", kb);
    FAIL();
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 2u);
    EXPECT_THAT(error.reason(), ::testing::HasSubstr("spaceship"));
  }
  EXPECT_THROW((void)parse_generator_vocabulary("rooms: [", "g.yaml", kb), LoadError);
  EXPECT_THROW((void)parse_generator_vocabulary("rooms: []\n", "g.yaml", kb), LoadError);
  EXPECT_THROW((void)parse_generator_vocabulary("rooms:\n  - {name: kitchen, weight: -1}\n", "g.yaml", kb), LoadError);
}

TEST(PropertyTable, BadFilesNameTheLine) {
  try {
    (void)parse_property_table("objects:\n  drink: {length: [1, 2], width: [1], height: [1, 2], weight: [1, 2]}\n", "p.yaml");
    FAIL();
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 2u);
  }
  EXPECT_THROW((void)parse_property_table("furniture:\n  table: {length: x, depth: 1}\n", "p.yaml"), LoadError);
  EXPECT_THROW((void)parse_property_table("[", "p.yaml"), LoadError);
}

TEST(PropertyTable, SizesComeFromTheNearestListedCategory) {
  auto table = default_property_table();
  const auto& kb = default_knowledge();
  EXPECT_DOUBLE_EQ(table.furniture_footprint("dining_table", kb).length, 1.6);
  EXPECT_DOUBLE_EQ(table.furniture_footprint("side_table", kb).length, 0.5);
  auto armchair = table.furniture_footprint("chair", kb);
  EXPECT_DOUBLE_EQ(armchair.length, 0.5);
  auto grippable = table.object_properties("grippable_object", kb);
  ASSERT_TRUE(grippable.has_value());
  auto a = size_and_weight_for("coke", *grippable);
  auto b = size_and_weight_for("coke", *grippable);
  EXPECT_EQ(a.size, b.size);
  EXPECT_GE(a.size.length, a.size.width);
  EXPECT_GE(a.weight, grippable->weight.min);
  EXPECT_LE(a.weight, grippable->weight.max);
}

}  // namespace
}  // namespace errand::arena
