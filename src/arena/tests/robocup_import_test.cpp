// Importing RoboCup@Home arenas: categories, rooms, layout validity, determinism.
#include "errand/arena/robocup_import.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "errand/common/text.hpp"
#include "errand/world/world.hpp"

namespace errand::arena {
namespace {

using ::testing::ElementsAre;

const std::filesystem::path arenas = std::filesystem::path(ERRAND_SOURCE_DIR) / "data/arenas";

const knowledge::KnowledgeBase& default_knowledge() {
  static const auto knowledge = knowledge::KnowledgeBase::load_default();
  return knowledge;
}

const HomeWorld& incheon() {
  static const HomeWorld home =
      import_robocup(load_arena_source(arenas / "incheon2026", arenas / "incheon2026/location_rooms.json"),
                     default_knowledge(), default_property_table());
  return home;
}

const world::Location& location(const HomeWorld& home, std::string_view name) {
  for (const auto& l : home.map.locations) {
    if (same_name(l.name, name)) return l;
  }
  throw std::runtime_error("no location " + std::string(name));
}

const world::Room& room(const HomeWorld& home, std::string_view id) {
  for (const auto& r : home.map.rooms) {
    if (r.id == id) return r;
  }
  throw std::runtime_error("no room " + std::string(id));
}

std::vector<Diagnostic> errors_of(const HomeWorld& home) {
  auto knowledge = default_knowledge().extended(home.categories);
  auto diagnostics = world::validate(home.map, &knowledge);
  std::erase_if(diagnostics, [](const Diagnostic& d) { return d.severity != Severity::error; });
  return diagnostics;
}

std::string describe(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const auto& d : diagnostics) text += d.entity + " " + d.code + ": " + d.message + "\n";
  return text;
}

TEST(LocationCategory, LastWordsNameTheCategory) {
  const auto& kb = default_knowledge();
  EXPECT_EQ(location_category("laundry table", true, kb), "table");
  EXPECT_EQ(location_category("kitchen trash bin", false, kb), "trash_bin");
  EXPECT_EQ(location_category("dinner table", true, kb), "dining_table");
  EXPECT_EQ(location_category("tv stand", true, kb), "tv_stand");
  EXPECT_EQ(location_category("washing machine", true, kb), "washing_machine");
  EXPECT_EQ(location_category("exercise mat", true, kb), "surface_artifact");
  EXPECT_EQ(location_category("umbrella stand", false, kb), "other_furniture");
}

TEST(IncheonImport, TheWorldValidatesWithoutErrors) {
  EXPECT_TRUE(errors_of(incheon()).empty()) << describe(errors_of(incheon()));
}

TEST(IncheonImport, CountsMatchTheArenaFiles) {
  const auto& map = incheon().map;
  EXPECT_EQ(map.rooms.size(), 4u);
  EXPECT_EQ(map.locations.size(), 20u);
  EXPECT_EQ(map.objects.size(), 30u);
  EXPECT_EQ(map.people.size(), 10u);
  EXPECT_GE(map.doors.size(), 3u);
  EXPECT_EQ(location(incheon(), "cooking table").category, "table");
  EXPECT_TRUE(location(incheon(), "cooking table").placeable);
  for (const auto& l : map.locations) EXPECT_EQ(l.name.find("cleaning"), std::string::npos);
}

TEST(IncheonImport, Row13IsReportedAsARepair) {
  const auto& notes = incheon().notes;
  auto repair = std::find_if(notes.begin(), notes.end(),
                             [](const Diagnostic& d) { return d.code == "missing_column_separator"; });
  ASSERT_NE(repair, notes.end());
  EXPECT_EQ(repair->where.line, 16u);
  EXPECT_THAT(repair->where.file, ::testing::EndsWith("location_names.md"));
}

TEST(IncheonImport, ArenaCategoriesComeFromTheObjectsFile) {
  const auto& categories = incheon().categories;
  ASSERT_EQ(categories.size(), 8u);
  std::map<std::string, knowledge::CategorySpec> by_name;
  for (const auto& spec : categories) by_name[spec.name] = spec;
  ASSERT_TRUE(by_name.count("cleaning_supply"));
  EXPECT_EQ(by_name["cleaning_supply"].singular, "cleaning supply");
  EXPECT_EQ(by_name["cleaning_supply"].plural, "cleaning supplies");
  EXPECT_THAT(by_name["drink"].parents, ElementsAre("grippable_object"));
  auto places = [&](const std::string& name) {
    return std::get<std::vector<std::string>>(by_name[name].properties.at("usual_places"));
  };
  EXPECT_THAT(places("drink"), ElementsAre("cabinet"));
  EXPECT_THAT(places("food"), ElementsAre("coffee table"));
  EXPECT_THAT(places("cleaning_supply"), ElementsAre("cooking table"));
  EXPECT_EQ(by_name["food"].plural, "food");
  auto kb = default_knowledge().extended(categories);
  EXPECT_TRUE(kb.is_a("cleaning supplies", "GrippableObject"));
}

TEST(IncheonImport, LocationsStandInsideTheirRoomAndHomeDoorsOnTheOuterWall) {
  const auto& home = incheon();
  EXPECT_EQ(location(home, "sink").room, "kitchen");
  EXPECT_EQ(location(home, "coat rack").room, "bedroom");
  for (const auto& l : home.map.locations) {
    if (l.room.empty()) continue;
    for (const auto& corner : l.footprint)
      EXPECT_TRUE(world::covers(room(home, l.room).outline, corner)) << l.id;
  }
  for (const char* name : {"entrance", "exit"}) {
    const auto& door = location(home, name);
    EXPECT_TRUE(door.room.empty());
    EXPECT_EQ(door.category, "doorway");
    auto centre = world::centroid(door.footprint);
    bool on_some_wall = std::any_of(home.map.rooms.begin(), home.map.rooms.end(), [&](const world::Room& r) {
      return world::distance_to_boundary(r.outline, centre) < 1e-6;
    });
    EXPECT_TRUE(on_some_wall) << name;
    EXPECT_EQ(home.grid.state_at(centre), world::CellState::free) << name << " must be a gap in the wall";
  }
}

TEST(IncheonImport, DoorsLieOnTheWallTheirRoomsShare) {
  const auto& home = incheon();
  for (const auto& door : home.map.doors) {
    ASSERT_EQ(door.passage.size(), 2u);
    for (const auto& id : {door.room_a, door.room_b}) {
      for (const auto& point : door.passage)
        EXPECT_LT(world::distance_to_boundary(room(home, id).outline, point), 1e-9);
    }
    world::Point2 middle{(door.passage[0].x + door.passage[1].x) / 2,
                         (door.passage[0].y + door.passage[1].y) / 2};
    EXPECT_EQ(home.grid.state_at(middle), world::CellState::free) << door.id;
  }
}

TEST(IncheonImport, ObjectsLieOnPlaceableLocationsOfTheirCategory) {
  const auto& home = incheon();
  std::map<std::string, std::string> category_of;
  for (const auto& o : home.map.objects) category_of[o.name] = o.category;
  for (const auto& o : home.map.objects) {
    const auto& l = location(home, o.placement.location);
    EXPECT_TRUE(l.placeable) << o.id;
    ASSERT_TRUE(o.placement.position.has_value());
    EXPECT_TRUE(world::covers(l.footprint, *o.placement.position)) << o.id;
    ASSERT_TRUE(o.size && o.weight) << o.id;
  }
  auto on = [&](std::string_view object) {
    for (const auto& o : home.map.objects) {
      if (same_name(o.name, object)) return o.placement.location;
    }
    return std::string();
  };
  EXPECT_EQ(on("coke"), "cabinet");
  EXPECT_EQ(on("hand towel"), "laundry_table");
  EXPECT_EQ(on("sponge"), "cooking_table");
  EXPECT_EQ(on("cornflakes"), "coffee_table");
  EXPECT_EQ(on("cup"), "dishwasher");
}

TEST(IncheonImport, TheHeaviestDrinkHasOneAnswer) {
  std::vector<double> weights;
  for (const auto& o : incheon().map.objects) {
    if (o.category == "drink") weights.push_back(*o.weight);
  }
  ASSERT_EQ(weights.size(), 5u);
  std::sort(weights.begin(), weights.end());
  EXPECT_LT(weights[3], weights[4]);
  EXPECT_EQ(std::adjacent_find(weights.begin(), weights.end()), weights.end());
}

TEST(IncheonImport, PeopleStandInRoomsOnFreeGroundWithLooks) {
  const auto& home = incheon();
  std::set<std::string> rooms_with_people;
  for (const auto& p : home.map.people) {
    EXPECT_FALSE(p.pose.empty()) << p.id;
    ASSERT_EQ(p.clothing.size(), 1u);
    EXPECT_EQ(home.grid.state_at(p.position.position()), world::CellState::free) << p.id;
    for (const auto& r : home.map.rooms) {
      if (world::covers(r.outline, p.position.position())) rooms_with_people.insert(r.id);
    }
  }
  EXPECT_EQ(rooms_with_people.size(), 4u);
}

TEST(IncheonImport, ImportingTwiceGivesTheSameWorld) {
  auto again =
      import_robocup(load_arena_source(arenas / "incheon2026", arenas / "incheon2026/location_rooms.json"),
                     default_knowledge(), default_property_table());
  EXPECT_EQ(again.map, incheon().map);
  EXPECT_EQ(again.grid, incheon().grid);
}

TEST(ImportWithoutRoomsFile, InfersRoomsAndSaysSo) {
  auto home = import_robocup(load_arena_source(arenas / "incheon2026", std::nullopt), default_knowledge(),
                             default_property_table());
  EXPECT_TRUE(errors_of(home).empty()) << describe(errors_of(home));
  EXPECT_EQ(location(home, "laundry table").room, "laundry");
  EXPECT_EQ(location(home, "kitchen trash bin").room, "kitchen");
  EXPECT_EQ(location(home, "bed").room, "bedroom");
  EXPECT_EQ(location(home, "sofa").room, "living_room");
  EXPECT_TRUE(location(home, "entrance").room.empty());
  EXPECT_TRUE(location(home, "exit").room.empty());
  auto inferred = std::count_if(home.notes.begin(), home.notes.end(),
                                [](const Diagnostic& d) { return d.code == "location_room_inferred"; });
  EXPECT_EQ(inferred, 18);
}

TEST(OakridgeImport, TheSecondArenaImportsWithTheSameCode) {
  auto home = import_robocup(
      load_arena_source(arenas / "oakridge_care_home", arenas / "oakridge_care_home/location_rooms.json"),
      default_knowledge(), default_property_table());
  EXPECT_TRUE(errors_of(home).empty()) << describe(errors_of(home));
  EXPECT_EQ(home.map.rooms.size(), 6u);
  EXPECT_EQ(home.map.objects.size(), 35u);
  EXPECT_EQ(location(home, "dining hall trash bin").category, "trash_bin");
  EXPECT_EQ(location(home, "bookcase").category, "bookshelf");
  // Stationery has no location of its own: its objects still lie on placeable furniture.
  for (const auto& o : home.map.objects) EXPECT_TRUE(location(home, o.placement.location).placeable) << o.id;
}

TEST(EindhovenImport, ThePublishedFilesImportWithWarningsOnly) {
  auto home = import_robocup(
      load_arena_source(arenas / "eindhoven2024", arenas / "eindhoven2024/location_rooms.json"),
      default_knowledge(), default_property_table());
  EXPECT_TRUE(errors_of(home).empty()) << describe(errors_of(home));
  EXPECT_EQ(home.map.rooms.size(), 4u);
  EXPECT_EQ(home.map.people.size(), 19u);
  EXPECT_EQ(location(home, "tv table").name, "tv table");
  EXPECT_EQ(location(home, "tv table").room, "living_room");
  // The flaws of the files are among the notes, with file and line.
  auto noted = [&](const char* code, const char* file, std::size_t line) {
    return std::any_of(home.notes.begin(), home.notes.end(), [&](const Diagnostic& d) {
      return d.code == code && d.where.file.find(file) != std::string::npos && d.where.line == line;
    });
  };
  EXPECT_TRUE(noted("duplicate_name", "names.md", 23));
  EXPECT_TRUE(noted("name_lowercased", "location_names.md", 10));
  EXPECT_TRUE(noted("unknown_category", "location_names.md", 10));
  // Gabriëlle keeps her name, and "Gabrielle" finds her too.
  auto gabrielle = std::find_if(home.map.people.begin(), home.map.people.end(), [](const world::Person& p) {
    return p.name ==
           "Gabri\xc3\xabl"
           "le";
  });
  ASSERT_NE(gabrielle, home.map.people.end());
  EXPECT_THAT(gabrielle->synonyms, ::testing::Contains("Gabrielle"));
  // Names without diacritics get no synonym.
  for (const auto& person : home.map.people) {
    if (person.name == "Robin") {
      EXPECT_TRUE(person.synonyms.empty());
    }
  }
}

}  // namespace
}  // namespace errand::arena
