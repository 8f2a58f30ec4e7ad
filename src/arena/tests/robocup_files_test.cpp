// The readers of the RoboCup@Home arena files, on the real Incheon 2026 files and on broken ones.
#include "errand/arena/robocup_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "errand/common/atomic_file.hpp"

namespace errand::arena {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path incheon = std::filesystem::path(ERRAND_SOURCE_DIR) / "data/arenas/incheon2026";

std::string real(const char* relative) { return read_file(incheon / relative); }

// Runs `parse` and returns the LoadError it throws; fails the test when it throws none.
template <typename Parse>
LoadError load_error(Parse parse) {
  try {
    parse();
  } catch (const LoadError& error) {
    return error;
  }
  ADD_FAILURE() << "no LoadError thrown";
  return LoadError({}, "none");
}

std::vector<std::string> names_of(const std::vector<NamedRow>& rows) {
  std::vector<std::string> names;
  for (const auto& row : rows) names.push_back(row.name);
  return names;
}

std::vector<ObjectClass> real_classes() { return parse_objects(real("objects/objects.md"), "objects.md"); }

TEST(NamesFile, ReadsTheRealFile) {
  auto names = parse_names(real("names/names.md"), "names.md");
  EXPECT_THAT(names_of(names), ::testing::ElementsAre("Adel", "Angel", "Axel", "Charlie", "Jane", "Jules",
                                                      "Morgan", "Paris", "Robin", "Simone"));
  EXPECT_EQ(names.front().line, 4u);
}

// The one warning with this code, or a failure.
const Diagnostic& warning(const std::vector<Diagnostic>& warnings, const std::string& code) {
  static const Diagnostic none{};
  auto it =
      std::find_if(warnings.begin(), warnings.end(), [&](const Diagnostic& d) { return d.code == code; });
  if (it == warnings.end()) {
    ADD_FAILURE() << "no warning " << code;
    return none;
  }
  EXPECT_EQ(it->severity, Severity::warning);
  return *it;
}

TEST(NamesFile, KeepsANameListedTwiceOnceWithAWarningWithBothLines) {
  std::vector<Diagnostic> warnings;
  auto names = parse_names("## Names\n| Names |\n| --- |\n| Jane |\n| Bob |\n| jane |\n", "n.md", &warnings);
  EXPECT_THAT(names_of(names), ::testing::ElementsAre("Jane", "Bob"));
  ASSERT_EQ(warnings.size(), 1u);
  const auto& twice = warning(warnings, "duplicate_name");
  EXPECT_EQ(twice.where.file, "n.md");
  EXPECT_EQ(twice.where.line, 6u);
  EXPECT_THAT(twice.message, HasSubstr("line 4"));
}

TEST(NamesFile, SkipsEmptyAndPlaceholderRowsAndExtraCellsWithWarnings) {
  std::vector<Diagnostic> warnings;
  auto names = parse_names("| Names |\n| --- |\n| Jane |\n|  |\n| - |\n| Ann | Doe |\n", "n.md", &warnings);
  EXPECT_THAT(names_of(names), ::testing::ElementsAre("Jane", "Ann"));
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0].where.line, 4u);
  EXPECT_EQ(warnings[1].where.line, 5u);
  EXPECT_EQ(warnings[2].code, "extra_column");
  EXPECT_EQ(warnings[2].where.line, 6u);
  // A person's name keeps its capitals; without a sink the warnings are dropped, not thrown.
  EXPECT_NO_THROW((void)parse_names("| Names |\n| --- |\n| Jane |\n|  |\n", "n.md"));
}

TEST(NamesFile, RejectsWhatIsNoTableOrNoName) {
  EXPECT_EQ(load_error([] { (void)parse_names("## Names\n| Jane |\nBob\n", "n.md"); }).where().line, 2u);
  EXPECT_THAT(load_error([] { (void)parse_names("## Names\nno table here\n", "n.md"); }).reason(),
              HasSubstr("no table"));
  EXPECT_EQ(load_error([] { (void)parse_names("| Names |\n| --- |\n| Ja[ne |\n", "n.md"); }).where().line,
            3u);
  EXPECT_THAT(load_error([] { (void)parse_names("| Names |\n| --- |\n| - |\n", "n.md"); }).reason(),
              HasSubstr("lists no person"));
}

TEST(RoomNamesFile, CapitalsAreReadInLowerCaseWithAWarning) {
  std::vector<Diagnostic> warnings;
  auto rooms = parse_room_names("| Name |\n| --- |\n| Living Room  |\n| kitchen |\n", "r.md", &warnings);
  EXPECT_THAT(names_of(rooms), ::testing::ElementsAre("living room", "kitchen"));
  EXPECT_EQ(warning(warnings, "name_lowercased").where.line, 3u);
}

TEST(NamesFile, ASecondTableIsAnError) {
  auto error =
      load_error([] { (void)parse_names("| N |\n| - |\n| Jane |\n\n| N |\n| - |\n| Bob |\n", "n.md"); });
  EXPECT_EQ(error.where().line, 5u);
}

TEST(RoomNamesFile, ReadsTheRealFileWithSpacesInNames) {
  auto rooms = parse_room_names(real("maps/room_names.md"), "room_names.md");
  EXPECT_THAT(names_of(rooms), ::testing::ElementsAre("bedroom", "kitchen", "laundry", "living room"));
  EXPECT_EQ(rooms.back().line, 7u);
}

TEST(RoomNamesFile, UnderscoreMeansASpaceAndWindowsLineEndsAreFine) {
  auto rooms = parse_room_names("## Rooms\r\n| Name |\r\n| --- |\r\n| living_room |\r\n", "r.md");
  ASSERT_EQ(rooms.size(), 1u);
  EXPECT_EQ(rooms[0].name, "living room");
}

TEST(ObjectsFile, ReadsEveryClassOfTheRealFile) {
  auto classes = real_classes();
  ASSERT_EQ(classes.size(), 8u);
  EXPECT_EQ(classes[0].plural, "fabrics");
  EXPECT_EQ(classes[0].singular, "fabric");
  EXPECT_EQ(classes[0].line, 1u);
  EXPECT_THAT(names_of(classes[0].objects), ::testing::Contains("hand towel"));
  EXPECT_EQ(classes[4].plural, "food");
  EXPECT_EQ(classes[4].singular, "food");
  EXPECT_EQ(classes[6].plural, "cleaning supplies");
  EXPECT_EQ(classes[6].singular, "cleaning supply");
  std::size_t objects = 0;
  for (const auto& c : classes) objects += c.objects.size();
  EXPECT_EQ(objects, 30u);
  EXPECT_EQ(classes[0].objects[0].name, "white shirt");
  EXPECT_EQ(classes[0].objects[0].line, 5u);
}

TEST(ObjectsFile, RejectsMalformedHeadingsAndStrayTables) {
  const char* table = "\n| Objectname | Image |\n:---:|:---:\n| cup | x |\n";
  auto heading = load_error([&] { (void)parse_objects(std::string("# Class dishes\n") + table, "o.md"); });
  EXPECT_EQ(heading.where().line, 1u);
  EXPECT_THAT(heading.reason(), HasSubstr("Class plural (singular)"));
  EXPECT_EQ(load_error([&] { (void)parse_objects(std::string("# Objects\n") + table, "o.md"); }).where().line,
            3u);
  std::vector<Diagnostic> warnings;
  auto classes =
      parse_objects(std::string("# Class a (b)\n") + table + "\n# Class c (d)\n" + table, "o.md", &warnings);
  EXPECT_EQ(classes[1].objects.size(), 0u);  // the cup stays in the class that lists it first
  EXPECT_EQ(warning(warnings, "duplicate_name").where.line, 11u);
  EXPECT_THAT(warning(warnings, "duplicate_name").message, HasSubstr("class 'a'"));
  EXPECT_EQ(load_error([&] {
              (void)parse_objects(std::string("# Class a (b)\n") + table + "\n# Class b (e)\n", "o.md");
            })
                .where()
                .line,
            7u);
  EXPECT_THAT(load_error([] { (void)parse_objects("", "o.md"); }).reason(), HasSubstr("no '# Class"));
}

TEST(LocationsFile, ReadsTheRealFileAndRepairsRow13) {
  auto table = parse_locations(real("maps/location_names.md"), "location_names.md", real_classes());
  ASSERT_EQ(table.rows.size(), 20u);
  const auto& row13 = table.rows[12];
  EXPECT_EQ(row13.number, 13u);
  EXPECT_EQ(row13.name, "cooking table");
  EXPECT_TRUE(row13.placeable);
  EXPECT_EQ(row13.category, "cleaning supplies");
  EXPECT_EQ(row13.line, 16u);
  ASSERT_EQ(table.repairs.size(), 1u);
  EXPECT_EQ(table.repairs[0].severity, Severity::warning);
  EXPECT_EQ(table.repairs[0].where.line, 16u);
  EXPECT_EQ(table.repairs[0].where.file, "location_names.md");

  EXPECT_EQ(table.rows[0].name, "laundry table");
  EXPECT_EQ(table.rows[0].category, "fabrics");
  EXPECT_FALSE(table.rows[9].placeable);  // refrigerator
  EXPECT_EQ(table.rows[9].name, "refrigerator");
  EXPECT_EQ(table.rows[7].category, "foods");
  EXPECT_EQ(find_class(real_classes(), "foods")->singular, "food");
  EXPECT_EQ(table.rows[17].name, "coat rack");
  EXPECT_EQ(table.rows[19].name, "exit");
  for (const auto& row : table.rows) EXPECT_EQ(row.name.find("cleaning"), std::string::npos) << row.name;
}

TEST(LocationsFile, RejectsTextAfterTheMarkThatIsNoCategory) {
  auto error = load_error([] {
    (void)parse_locations(
        "| N | Name | Cat |\n| - | - | - |\n| 1 | sofa (p) |\n| 2 | cooking table (p) garden tools |\n",
        "l.md", real_classes());
  });
  EXPECT_EQ(error.where().file, "l.md");
  EXPECT_EQ(error.where().line, 4u);
  EXPECT_THAT(error.reason(), HasSubstr("garden tools"));
  EXPECT_THAT(error.reason(), HasSubstr("'|' missing"));
}

TEST(LocationsFile, PublishedFlawsAreWarningsWithTheirLines) {
  auto parse = [](const std::string& rows) {
    return parse_locations("| N | Name | Cat |\n| - | - | - |\n" + rows, "l.md", real_classes());
  };
  auto only = [](const LocationTable& table, const char* code, std::size_t line) {
    ASSERT_EQ(table.repairs.size(), 1u) << table.repairs.front().message;
    EXPECT_EQ(table.repairs.front().code, code);
    EXPECT_EQ(table.repairs.front().where.file, "l.md");
    EXPECT_EQ(table.repairs.front().where.line, line);
  };
  only(parse("| 1 | sofa |\n| x | bed |\n"), "bad_number", 4);
  only(parse("| 1 | sofa |\n| 1 | bed |\n"), "duplicate_number", 4);
  only(parse("| 1 | sofa |\n| 4 | - |\n| 5 | bed |\n"), "placeholder_row", 4);
  only(parse("| 1 | sofa |\n| 4 |  |\n"), "placeholder_row", 4);
  only(parse("| 1 | sofa |\n| 4 |\n"), "placeholder_row", 4);
  only(parse("| 1 | sofa | drinks | extra |\n"), "extra_column", 3);
  auto unicorns = parse("| 1 | sofa (p) | unicorns |\n");
  only(unicorns, "unknown_category", 3);
  EXPECT_THAT(unicorns.repairs.front().message, HasSubstr("unicorns"));
  EXPECT_EQ(unicorns.rows.front().category, "");
  EXPECT_TRUE(unicorns.rows.front().placeable);
  // The same location twice: one location, with what both rows say.
  auto twice = parse("| 1 | sofa |\n| 2 | Sofa (p) | drinks |\n");
  ASSERT_EQ(twice.rows.size(), 1u);
  EXPECT_TRUE(twice.rows.front().placeable);
  EXPECT_EQ(twice.rows.front().category, "drinks");
  EXPECT_EQ(warning(twice.repairs, "duplicate_name").where.line, 4u);
  EXPECT_EQ(warning(twice.repairs, "name_lowercased").where.line, 4u);
  // Capitals and trailing spaces: "TV table" is the location "tv table".
  auto tv = parse("| 7 | TV table (p)   | drinks |\n");
  EXPECT_EQ(tv.rows.front().name, "tv table");
  only(tv, "name_lowercased", 3);
  // A table of placeholders only lists nothing: that is an error.
  EXPECT_THAT(load_error([&] { (void)parse("| 4 | - |\n"); }).reason(), HasSubstr("lists no locations"));
}

TEST(Diacritics, AreTakenOffForThePlainSpellingOnly) {
  EXPECT_EQ(without_diacritics("Gabri\xc3\xabl"
                               "le"),
            "Gabrielle");
  EXPECT_EQ(without_diacritics("M\xc3\xbcller Stra\xc3\x9f"
                               "e \xc3\x86sir"),
            "Muller Strasse AEsir");
  EXPECT_EQ(without_diacritics("Jane"), "Jane");
  EXPECT_EQ(without_diacritics("caf\xc3\xa9 \xc3\x97"), "cafe \xc3\x97");  // a sign stays as it is
  EXPECT_EQ(without_diacritics("\xc3"), "\xc3");                           // a cut sequence too
}

TEST(RoomsFile, ReadsTheRealFileInOrder) {
  auto placements = parse_location_rooms(real("location_rooms.json"), "location_rooms.json");
  ASSERT_EQ(placements.size(), 4u);
  EXPECT_EQ(placements[0].room, "laundry");
  EXPECT_THAT(names_of(placements[3].locations), ::testing::Contains("cooking table"));
  EXPECT_EQ(placements[0].locations[0].line, 5u);
}

TEST(RoomsFile, ReportsBadJsonAndDoublePlacementsWithLines) {
  EXPECT_EQ(
      load_error([] { (void)parse_location_rooms("{\n \"rooms\": {\n  \"a\": [\"x\",]\n}}", "r.json"); })
          .where()
          .line,
      3u);
  auto twice = load_error(
      [] { (void)parse_location_rooms("{\"rooms\": {\n\"a\": [\"sofa\"],\n\"b\": [\"sofa\"]}}", "r.json"); });
  EXPECT_EQ(twice.where().line, 3u);
  EXPECT_THAT(twice.reason(), HasSubstr("twice"));
  EXPECT_EQ(load_error([] { (void)parse_location_rooms("[1]", "r.json"); }).where().line, 1u);
  // A number no double holds is bad JSON too, not an escaping exception.
  EXPECT_THAT(load_error([] { (void)parse_location_rooms("{\"rooms\": {\"a\": [1e99999]}}", "r.json"); }).reason(),
              HasSubstr("number overflow"));
  EXPECT_EQ(load_error([] { (void)parse_location_rooms("{\"rooms\": {\n\"a\": \"sofa\"}}", "r.json"); })
                .where()
                .line,
            2u);
  EXPECT_EQ(
      load_error([] { (void)parse_location_rooms("{\"rooms\": {\n\"a\": [\n3]}}", "r.json"); }).where().line,
      2u);
}

TEST(ArenaFolder, LoadsIncheonAndChecksTheRoomsFileAgainstTheOtherFiles) {
  auto source = load_arena_source(incheon, incheon / "location_rooms.json");
  EXPECT_EQ(source.people.size(), 10u);
  EXPECT_EQ(source.rooms.size(), 4u);
  EXPECT_EQ(source.locations.rows.size(), 20u);
  EXPECT_EQ(source.room_placements.size(), 4u);
  EXPECT_EQ(source.name, "incheon2026");
}

TEST(ArenaFolder, AMissingFileIsNamed) {
  auto error = load_error([] { (void)load_arena_source(incheon / "maps", std::nullopt); });
  EXPECT_THAT(std::string(error.what()), HasSubstr("names.md"));
  // Each of the four files, on its own.
  auto copy = std::filesystem::temp_directory_path() / "errand_arena_missing_file";
  for (const char* file :
       {"names/names.md", "maps/room_names.md", "maps/location_names.md", "objects/objects.md"}) {
    std::filesystem::remove_all(copy);
    std::filesystem::copy(incheon, copy, std::filesystem::copy_options::recursive);
    std::filesystem::remove(copy / file);
    auto missing = load_error([&] { (void)load_arena_source(copy, std::nullopt); });
    EXPECT_THAT(missing.reason(), HasSubstr("has no " + std::filesystem::path(file).filename().string()));
  }
  std::filesystem::remove_all(copy);
}

TEST(ArenaFolder, EindhovenLoadsAsPublishedWithWarningsOnly) {
  auto folder = std::filesystem::path(ERRAND_SOURCE_DIR) / "data/arenas/eindhoven2024";
  auto source = load_arena_source(folder, folder / "location_rooms.json");
  EXPECT_EQ(source.people.size(), 19u);  // Robin once
  EXPECT_EQ(source.rooms.size(), 4u);
  EXPECT_EQ(source.locations.rows.size(), 16u);
  const auto& robin = warning(source.warnings, "duplicate_name");
  EXPECT_THAT(robin.where.file, HasSubstr("names.md"));
  EXPECT_EQ(robin.where.line, 23u);
  EXPECT_THAT(robin.message, HasSubstr("Robin"));
  const auto& tv = warning(source.warnings, "name_lowercased");
  EXPECT_THAT(tv.where.file, HasSubstr("location_names.md"));
  EXPECT_EQ(tv.where.line, 10u);
  const auto& toys = warning(source.warnings, "unknown_category");
  EXPECT_EQ(toys.where.line, 10u);
  EXPECT_THAT(toys.message, HasSubstr("toys"));
  EXPECT_TRUE(std::any_of(source.people.begin(), source.people.end(), [](const NamedRow& p) {
    return p.name ==
           "Gabri\xc3\xabl"
           "le";
  }));
  for (const auto& w : source.warnings) EXPECT_EQ(w.severity, Severity::warning) << w.message;
}

TEST(ArenaFolder, TheSecondArenaLoadsWithTheSameCode) {
  auto folder = std::filesystem::path(ERRAND_SOURCE_DIR) / "data/arenas/oakridge_care_home";
  auto source = load_arena_source(folder, folder / "location_rooms.json");
  EXPECT_EQ(source.people.size(), 10u);
  EXPECT_EQ(source.rooms.size(), 6u);
  EXPECT_EQ(source.classes.size(), 8u);
  EXPECT_TRUE(source.locations.repairs.empty());
}

}  // namespace
}  // namespace errand::arena
