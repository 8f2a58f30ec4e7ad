// `errand world new --map` and `errand world segment`, run as a user runs them: the AWS small
// house's real SLAM map, maps made by hand in an image editor, and the bad maps that must get a
// clear error naming what is wrong.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;
namespace fs = std::filesystem;

const fs::path small_house = fs::path(ERRAND_SOURCE_DIR) / "data/maps/aws_small_house";

fs::path temp_folder(const std::string& name) {
  auto folder =
      fs::temp_directory_path() / ("errand_world_new_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  return folder;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// A w x h P5 image: a room of floor (254) inside a wall (0).
std::string room_pgm(std::size_t w, std::size_t h, const char* comment = "") {
  std::string pixels;
  for (std::size_t y = 0; y < h; ++y) {
    for (std::size_t x = 0; x < w; ++x)
      pixels += (x == 0 || y == 0 || x + 1 == w || y + 1 == h) ? '\0' : '\xfe';
  }
  return std::string("P5\n") + comment + std::to_string(w) + " " + std::to_string(h) + "\n255\n" + pixels;
}

std::string map_yaml(const std::string& image, const std::string& resolution = "0.05",
                     const std::string& extra = "") {
  return "image: " + image + "\nresolution: " + resolution +
         "\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

TEST(WorldNewCommand, TheSmallHouseBecomesAWorldWithProposedRooms) {
  auto out = temp_folder("house");
  auto result = run_errand({"world", "new", "--map", (small_house / "map.yaml").string(), "--segment",
                            "--out", out.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto report = nlohmann::json::parse(result.out);
  EXPECT_GE(report["rooms"].get<int>(), 3);
  EXPECT_LE(report["rooms"].get<int>(), 10);
  EXPECT_GE(report["free_cells_in_rooms"].get<double>(), 0.9 * report["free_cells"].get<double>());
  EXPECT_EQ(report["name"], "aws_small_house");
  auto check = run_errand({"world", "check", out.string()});
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
  auto info = nlohmann::json::parse(run_errand({"world", "info", "--json", out.string()}).out);
  EXPECT_EQ(info["rooms"][0]["id"], "room_1");
  EXPECT_EQ(info["grid"]["width"], 500);
  EXPECT_TRUE(info["locations"].empty());
  // A world is never overwritten.
  auto again =
      run_errand({"world", "new", "--map", (small_house / "map.yaml").string(), "--out", out.string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds a world"), std::string::npos) << again.err;
  // segment refuses to drop rooms unless told, then proposes them again.
  EXPECT_EQ(run_errand({"world", "segment", out.string()}).exit_code, 2);
  auto replaced = run_errand({"world", "segment", out.string(), "--replace"});
  EXPECT_EQ(replaced.exit_code, 0) << replaced.err;
  fs::remove_all(out);
}

TEST(WorldNewCommand, SegmentingAndGeneratingShowTheirStagesOnATerminal) {
  if (std::system("command -v script >/dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  using errand::testing::errand_on_a_terminal;
  auto out = temp_folder("stages");
  auto shown =
      errand_on_a_terminal({"world", "new", "--segment", "--map", (small_house / "map.yaml").string(), "--out", out.string()});
  EXPECT_NE(shown.find("\rworld new  "), std::string::npos) << shown.substr(0, 400);
  EXPECT_NE(shown.find("9/9  100.0%"), std::string::npos) << shown.substr(0, 600);
  shown = errand_on_a_terminal({"world", "segment", "--replace", out.string()});
  EXPECT_NE(shown.find("world segment  9/9  100.0%"), std::string::npos) << shown.substr(0, 600);
  shown = errand_on_a_terminal({"world", "segment", "--quiet", "--replace", out.string()});
  EXPECT_EQ(shown.find("world segment  "), std::string::npos) << shown.substr(0, 600);
  fs::remove_all(out);
  shown = errand_on_a_terminal({"world", "generate", "--rooms", "20", "--out", out.string()});
  EXPECT_NE(shown.find("world generate  3/3  100.0%"), std::string::npos) << shown.substr(0, 600);
  fs::remove_all(out);
}

TEST(WorldNewCommand, WithoutSegmentTheSemanticLayersStartEmpty) {
  auto out = temp_folder("empty");
  auto result =
      run_errand({"world", "new", "--map", (small_house / "map.yaml").string(), "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto info = nlohmann::json::parse(run_errand({"world", "info", "--json", out.string()}).out);
  EXPECT_TRUE(info["rooms"].empty());
  EXPECT_TRUE(info["doors"].empty());
  EXPECT_EQ(run_errand({"world", "segment", out.string()}).exit_code, 0);
  info = nlohmann::json::parse(run_errand({"world", "info", "--json", out.string()}).out);
  EXPECT_GE(info["rooms"].size(), 3u);
  fs::remove_all(out);
}

TEST(WorldNewCommand, TheImagePathIsReadAsMapServerReadsIt) {
  auto maps = temp_folder("paths");
  // Relative to the yaml file's folder, not to where errand runs; in a sub-folder; absolute.
  write(maps / "images/flat.pgm", room_pgm(40, 30, "# CREATOR: GIMP PNM Filter Version 1.1\n"));
  write(maps / "flat.yaml", map_yaml("images/flat.pgm"));
  write(maps / "absolute.yaml", map_yaml((maps / "images/flat.pgm").string()));
  // An image editor's map: odd resolution, written as an integer or in exponent form.
  write(maps / "odd.yaml", map_yaml("./images/flat.pgm", "0.0254"));
  write(maps / "exponent.yaml", map_yaml("images/flat.pgm", "5e-2"));
  write(maps / "sized.yaml", map_yaml("images/flat.pgm", "1", "width: 40\nheight: 30\n"));
  for (const char* yaml : {"flat.yaml", "absolute.yaml", "odd.yaml", "exponent.yaml", "sized.yaml"}) {
    auto out = temp_folder(std::string("paths_out_") + yaml);
    auto result =
        run_errand({"world", "new", "--map", (maps / yaml).string(), "--out", out.string(), "--json"});
    EXPECT_EQ(result.exit_code, 0) << yaml << ": " << result.err;
    fs::remove_all(out);
  }
  fs::remove_all(maps);
}

// Runs `world new` on the yaml and returns stderr; expects exit 2 and no world written.
std::string refused(const fs::path& yaml) {
  auto out = temp_folder("refused");
  auto result = run_errand({"world", "new", "--map", yaml.string(), "--out", out.string()});
  EXPECT_EQ(result.exit_code, 2) << result.out;
  EXPECT_FALSE(fs::exists(out / "semantic.yaml"));
  fs::remove_all(out);
  return result.err;
}

TEST(WorldNewCommand, BadMapsGetAClearErrorNamingWhatIsWrong) {
  auto maps = temp_folder("bad");
  write(maps / "room.pgm", room_pgm(40, 30));
  write(maps / "missing.yaml", map_yaml("no_such.pgm"));
  std::string missing = refused(maps / "missing.yaml");
  EXPECT_NE(missing.find((maps / "no_such.pgm").string()), std::string::npos) << missing;
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  write(maps / "absolute.yaml", map_yaml("/no/such/folder/map.pgm"));
  EXPECT_NE(refused(maps / "absolute.yaml").find("/no/such/folder/map.pgm does not exist"),
            std::string::npos);
  write(maps / "garbage.pgm", "this is no image");
  write(maps / "garbage.yaml", map_yaml("garbage.pgm"));
  EXPECT_NE(refused(maps / "garbage.yaml").find("garbage.pgm"), std::string::npos);
  write(maps / "truncated.pgm", room_pgm(40, 30).substr(0, 200));
  write(maps / "truncated.yaml", map_yaml("truncated.pgm"));
  EXPECT_NE(refused(maps / "truncated.yaml").find("truncated"), std::string::npos);
  write(maps / "size.yaml", map_yaml("room.pgm", "0.05", "width: 400\nheight: 300\n"));
  std::string size = refused(maps / "size.yaml");
  EXPECT_NE(size.find("40 x 30 pixels, but the yaml says 400 x 300"), std::string::npos) << size;
  EXPECT_NE(size.find("size.yaml:7"), std::string::npos) << size;
  write(maps / "zero.yaml", map_yaml("room.pgm", "0"));
  std::string zero = refused(maps / "zero.yaml");
  EXPECT_NE(zero.find("zero.yaml:2"), std::string::npos) << zero;
  EXPECT_NE(zero.find("resolution"), std::string::npos) << zero;
  std::string black(40 * 30, '\0');
  write(maps / "black.pgm", "P5\n40 30\n255\n" + black);
  write(maps / "black.yaml", map_yaml("black.pgm"));
  EXPECT_NE(refused(maps / "black.yaml").find("no free space"), std::string::npos);
  EXPECT_NE(refused(maps / "nothing_here.yaml").find("nothing_here.yaml"), std::string::npos);
  fs::remove_all(maps);
}

}  // namespace
