#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "run_errand.hpp"

namespace {

namespace fs = std::filesystem;

const char* const semantic_yaml = R"(version: 1
name: cli flat
rooms:
  - id: kitchen
    category: kitchen
    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]
  - id: living_room
    name: living room
    category: living_room
    outline: [[4, 0], [8, 0], [8, 3], [4, 3]]
doors:
  - id: kitchen_door
    rooms: [kitchen, living_room]
    passage: [[4, 1], [4, 2]]
locations:
  - id: counter
    category: counter
    room: kitchen
    footprint: [[0, 0], [2, 0], [2, 0.6], [0, 0.6]]
    placeable: true
    volumes: [on]
  - id: sofa
    category: sofa
    room: living_room
    footprint: [[5, 1], [7, 1], [7, 2], [5, 2]]
    placeable: true
    volumes: [on]
objects:
  - id: cup_1
    name: cup
    category: mug
    size: [0.08, 0.08, 0.1]
    weight: 0.25
    on: counter
people:
  - id: ann
    name: Ann
    pose: sitting
    position: [6, 1.5]
    at: sofa
)";

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

fs::path make_world(const std::string& name, const std::string& semantic) {
  fs::path folder = fs::temp_directory_path() / ("errand_world_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  write(folder / "semantic.yaml", semantic);
  write(folder / "knowledge.yaml", "version: 1\ncategories:\n  - name: mug\n    parents: [grippable_object]\n");
  write(folder / "map.yaml",
        "image: map.pgm\nmode: trinary\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  write(folder / "map.pgm", "P2\n8 3\n255\n0 0 0 0 0 0 0 0\n0 254 254 254 254 254 254 0\n0 0 0 0 0 0 0 0\n");
  return folder;
}

TEST(WorldCommandLine, CheckPassesAValidWorld) {
  fs::path folder = make_world("valid", semantic_yaml);
  auto result = errand::testing::run_errand({"world", "check", folder.string()});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_EQ(result.out.find("error "), std::string::npos) << result.out;
  fs::remove_all(folder);
}

TEST(WorldCommandLine, CheckHintsAtARoomCategoryTheFurnitureSays) {
  std::string semantic = semantic_yaml;
  semantic.replace(semantic.find("name: living room\n    category: living_room"), 43, "name: room 2\n    category: room");
  auto folder = make_world("hint", semantic);
  auto result = errand::testing::run_errand({"world", "check", folder.string()});
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("hint living_room room_category: its furniture (sofa) says living_room"), std::string::npos)
      << result.out;
  EXPECT_EQ(result.out.find("hint kitchen"), std::string::npos) << "a kitchen with a counter is no news";
  auto json = nlohmann::json::parse(errand::testing::run_errand({"world", "check", folder.string(), "--json"}).out);
  ASSERT_EQ(json["suggestions"].size(), 1u);
  EXPECT_EQ(json["suggestions"][0]["category"], "living_room");
  fs::remove_all(folder);
}

TEST(WorldCommandLine, CheckPrintsOneLinePerProblemAndFailsOnErrors) {
  std::string broken = semantic_yaml;
  broken.replace(broken.find("on: counter"), 11, "on: fridge");
  broken.replace(broken.find("category: sofa"), 14, "category: unicorn");
  fs::path folder = make_world("broken", broken);
  auto result = errand::testing::run_errand({"world", "check", folder.string()});
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  std::regex line_format(R"(^(error|warning) \S+ [a-z_]+: .+$)");
  std::istringstream lines(result.out);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(std::regex_match(line, line_format)) << line;
    ++count;
  }
  EXPECT_GE(count, 2);
  EXPECT_NE(result.out.find("error cup_1 unknown_reference: "), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("error sofa unknown_category: "), std::string::npos) << result.out;

  auto json = errand::testing::run_errand({"world", "check", "--json", folder.string()});
  EXPECT_EQ(json.exit_code, 1);
  auto parsed = nlohmann::json::parse(json.out);
  EXPECT_GE(parsed["errors"].get<int>(), 2);
  fs::remove_all(folder);
}

TEST(WorldCommandLine, BadFilesAreUsageErrorsWithFileAndLine) {
  fs::path folder = make_world("syntax", "rooms:\n  - id: a\n    outline: [[0, 0], [1]]\n");
  auto result = errand::testing::run_errand({"world", "check", folder.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("semantic.yaml:3"), std::string::npos) << result.err;
  auto missing = errand::testing::run_errand({"world", "info", (folder / "nowhere").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  fs::remove_all(folder);
}

TEST(WorldCommandLine, InfoJsonListsEveryLayer) {
  fs::path folder = make_world("info", semantic_yaml);
  auto result = errand::testing::run_errand({"world", "info", "--json", folder.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto info = nlohmann::json::parse(result.out);
  EXPECT_EQ(info["name"], "cli flat");
  EXPECT_EQ(info["revision"], 0);
  ASSERT_EQ(info["rooms"].size(), 2u);
  EXPECT_EQ(info["rooms"][1]["name"], "living room");
  EXPECT_EQ(info["rooms"][1]["id"], "living_room");
  ASSERT_EQ(info["doors"].size(), 1u);
  EXPECT_EQ(info["doors"][0]["rooms"][1], "living_room");
  ASSERT_EQ(info["locations"].size(), 2u);
  EXPECT_EQ(info["locations"][0]["room"], "kitchen");
  ASSERT_EQ(info["objects"].size(), 1u);
  EXPECT_EQ(info["objects"][0]["name"], "cup");
  EXPECT_EQ(info["objects"][0]["category"], "mug");
  EXPECT_EQ(info["objects"][0]["room"], "kitchen");
  ASSERT_EQ(info["people"].size(), 1u);
  EXPECT_EQ(info["people"][0]["name"], "Ann");
  EXPECT_EQ(info["people"][0]["room"], "living_room");
  EXPECT_EQ(info["grid"]["width"], 8);
  fs::remove_all(folder);
}

TEST(WorldCommandLine, InfoSummarizesRoomsAndTheirContents) {
  fs::path folder = make_world("summary", semantic_yaml);
  auto result = errand::testing::run_errand({"world", "info", folder.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("2 rooms, 1 doors, 2 locations, 1 objects, 1 people"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("living room [living_room]"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("on cup [cup_1]"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("person Ann [ann] sitting"), std::string::npos) << result.out;
  fs::remove_all(folder);
}

}  // namespace
