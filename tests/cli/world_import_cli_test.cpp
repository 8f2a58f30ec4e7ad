// `errand world import-robocup` and `errand world generate`, run as a user runs them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;

const std::filesystem::path source_dir = ERRAND_SOURCE_DIR;
const std::filesystem::path incheon = source_dir / "data/arenas/incheon2026";

std::filesystem::path temp_folder(const std::string& name) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_world_import_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  return folder;
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(WorldImportCommand, ImportsIncheonIntoAValidWorldFolder) {
  auto out = temp_folder("incheon");
  auto result = run_errand({"world", "import-robocup", incheon.string(), "--rooms", (incheon / "location_rooms.json").string(),
                            "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("4 rooms"), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("location_names.md:16"), std::string::npos) << "row 13 is repaired and reported: " << result.err;
  for (const char* file : {"map.yaml", "map.pgm", "semantic.yaml", "knowledge.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
  auto check = run_errand({"world", "check", out.string()});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_EQ(slurp(out / "semantic.yaml"), slurp(source_dir / "data/worlds/incheon2026/semantic.yaml"));
  std::filesystem::remove_all(out);
}

TEST(WorldImportCommand, JsonReportListsCountsAndNotes) {
  auto out = temp_folder("json");
  auto result = run_errand({"world", "import-robocup", incheon.string(), "--out", out.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report["rooms"], 4);
  EXPECT_EQ(report["objects"], 30);
  EXPECT_EQ(report["categories"], 8);
  bool inferred = false;
  for (const auto& note : report["notes"]) inferred = inferred || note["code"] == "location_room_inferred";
  EXPECT_TRUE(inferred) << "without --rooms the rooms of locations are inferred and said so";
  std::filesystem::remove_all(out);
}

TEST(WorldImportCommand, OntoARecordedMapEveryEntityWaitsUnplaced) {
  auto out = temp_folder("on_map");
  auto map = source_dir / "data/maps/aws_small_house/map.yaml";
  auto result = run_errand({"world", "import-robocup", incheon.string(), "--map", map.string(), "--segment", "--out",
                            out.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto report = nlohmann::json::parse(result.out);
  EXPECT_EQ(report["grid"]["width"], 500) << "the recorded map, not an invented floor plan";
  EXPECT_GE(report["rooms"], 3) << "the map's proposed rooms";
  EXPECT_EQ(report["locations"], 0);
  EXPECT_EQ(report["objects"], 0);
  EXPECT_EQ(report["unplaced"]["rooms"], 4);
  EXPECT_EQ(report["unplaced"]["objects"], 30);
  EXPECT_GE(report["unplaced"]["locations"], 15);
  auto semantic = slurp(out / "semantic.yaml");
  EXPECT_NE(semantic.find("unplaced:"), std::string::npos);
  EXPECT_NE(semantic.find("proposed: true"), std::string::npos);
  auto check = run_errand({"world", "check", out.string()});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  EXPECT_NE((check.out + check.err).find("not_placed"), std::string::npos) << check.out << check.err;
  std::filesystem::remove_all(out);
}

TEST(WorldImportCommand, SegmentWithoutAMapIsAUsageError) {
  auto out = temp_folder("segment_alone");
  auto result = run_errand({"world", "import-robocup", incheon.string(), "--segment", "--out", out.string()});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("--map"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out / "semantic.yaml"));
}

TEST(WorldImportCommand, AMalformedFileIsReportedWithFileAndLine) {
  auto arena = temp_folder("broken_arena");
  std::filesystem::copy(incheon, arena, std::filesystem::copy_options::recursive);
  {
    std::ofstream names(arena / "names/names.md", std::ios::trunc);
    names << "## Names\n| Names |\n| --- |\n| Jane |\n| Ja[ne |\n";
  }
  auto out = temp_folder("broken_out");
  auto result = run_errand({"world", "import-robocup", arena.string(), "--out", out.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("names.md:5"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out / "semantic.yaml"));
  std::filesystem::remove_all(arena);
}

TEST(WorldImportCommand, AMissingArenaFolderIsBadInput) {
  auto result = run_errand({"world", "import-robocup", "/no/such/arena", "--out", temp_folder("missing").string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("/no/such/arena"), std::string::npos);
}

TEST(WorldGenerateCommand, TheSameSeedWritesTheSameHome) {
  auto a = temp_folder("gen_a");
  auto b = temp_folder("gen_b");
  auto c = temp_folder("gen_c");
  ASSERT_EQ(run_errand({"world", "generate", "--rooms", "12", "--seed", "5", "--objects", "40", "--people", "3", "--out", a.string()}).exit_code, 0);
  ASSERT_EQ(run_errand({"world", "generate", "--rooms", "12", "--seed", "5", "--objects", "40", "--people", "3", "--out", b.string()}).exit_code, 0);
  ASSERT_EQ(run_errand({"world", "generate", "--rooms", "12", "--seed", "6", "--objects", "40", "--people", "3", "--out", c.string()}).exit_code, 0);
  EXPECT_EQ(slurp(a / "semantic.yaml"), slurp(b / "semantic.yaml"));
  EXPECT_EQ(slurp(a / "map.pgm"), slurp(b / "map.pgm"));
  EXPECT_NE(slurp(a / "semantic.yaml"), slurp(c / "semantic.yaml"));
  auto info = run_errand({"world", "info", "--json", a.string()});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  auto world = nlohmann::json::parse(info.out);
  EXPECT_EQ(world["rooms"].size(), 12u);
  EXPECT_EQ(world["objects"].size(), 40u);
  EXPECT_EQ(world["people"].size(), 3u);
  EXPECT_EQ(run_errand({"world", "check", a.string()}).exit_code, 0);
  for (const auto& folder : {a, b, c}) std::filesystem::remove_all(folder);
}

TEST(WorldGenerateCommand, CountsOutOfRangeAreUsageErrors) {
  EXPECT_EQ(run_errand({"world", "generate", "--rooms", "0", "--out", temp_folder("zero").string()}).exit_code, 2);
  EXPECT_EQ(run_errand({"world", "generate", "--rooms", "10001", "--out", temp_folder("big").string()}).exit_code, 2);
  EXPECT_EQ(run_errand({"world", "generate", "--rooms", "3", "--objects", "100001", "--out", temp_folder("many").string()}).exit_code, 2);
  EXPECT_EQ(run_errand({"world", "generate", "--rooms", "3"}).exit_code, 2) << "--out is required";
}

}  // namespace
