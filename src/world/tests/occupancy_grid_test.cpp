#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::world {
namespace {

MapMetadata metadata(MapMode mode = MapMode::trinary, bool negate = false, double free_thresh = 0.196,
                     double occupied_thresh = 0.65) {
  MapMetadata m;
  m.image = "map.pgm";
  m.resolution = 0.5;
  m.mode = mode;
  m.negate = negate;
  m.free_thresh = free_thresh;
  m.occupied_thresh = occupied_thresh;
  return m;
}

// A 3 x 2 P2 image: the top row is 0 254 205, the bottom row 255 100 0.
const std::string ascii_pgm = "P2\n# a comment\n3 2\n255\n0 254 205\n255 100 0\n";

std::string png_bytes(png_uint_32 width, png_uint_32 height, png_uint_32 format, const void* pixels) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = width;
  image.height = height;
  image.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&image, nullptr, &size, 0, pixels, 0, nullptr));
  std::string out(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&image, out.data(), &size, 0, pixels, 0, nullptr));
  out.resize(size);
  return out;
}

std::filesystem::path scratch(const std::string& name) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_world_grid_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(WorldMapImage, TrinaryReadsLikeNav2AndFlipsRows) {
  OccupancyGrid grid = grid_from_image(decode_pgm(ascii_pgm, "test.pgm"), metadata());
  ASSERT_EQ(grid.width(), 3u);
  ASSERT_EQ(grid.height(), 2u);
  // Image row 0 is the top of the map: grid row 1.
  EXPECT_EQ(grid.value({0, 1}), occupied_cell);  // 0: black
  EXPECT_EQ(grid.value({1, 1}), free_cell);      // 254: map_saver's free
  EXPECT_EQ(grid.value({2, 1}), unknown_cell);   // 205: map_saver's unknown
  EXPECT_EQ(grid.value({0, 0}), free_cell);      // 255
  EXPECT_EQ(grid.value({1, 0}), unknown_cell);   // 100: occupancy 0.61, between the thresholds
  EXPECT_EQ(grid.value({2, 0}), occupied_cell);
}

TEST(WorldMapImage, NegateSwapsBlackAndWhite) {
  OccupancyGrid grid = grid_from_image(decode_pgm(ascii_pgm, "test.pgm"), metadata(MapMode::trinary, true));
  EXPECT_EQ(grid.value({0, 1}), free_cell);
  EXPECT_EQ(grid.value({1, 1}), occupied_cell);
  EXPECT_EQ(grid.value({0, 0}), occupied_cell);
}

TEST(WorldMapImage, ThresholdsAreStrictAsInNav2) {
  // Nav2's default free_thresh 0.25 reads 205 (occupancy 0.196) as free.
  OccupancyGrid grid = grid_from_image(decode_pgm(ascii_pgm, "test.pgm"), metadata(MapMode::trinary, false, 0.25));
  EXPECT_EQ(grid.value({2, 1}), free_cell);
  // occupied_thresh 0.6 makes 100 (occupancy 0.608) occupied.
  grid = grid_from_image(decode_pgm(ascii_pgm, "test.pgm"), metadata(MapMode::trinary, false, 0.196, 0.6));
  EXPECT_EQ(grid.value({1, 0}), occupied_cell);
}

TEST(WorldMapImage, ScaleModeMapsBetweenTheThresholds) {
  std::string pgm = "P2 2 1 255 128 0";
  OccupancyGrid grid = grid_from_image(decode_pgm(pgm, "scale.pgm"), metadata(MapMode::scale, false, 0.2, 0.8));
  double occupancy = 1.0 - 128.0 / 255.0;
  EXPECT_EQ(grid.value({0, 0}), static_cast<int>(std::rint((occupancy - 0.2) / 0.6 * 100.0)));
  EXPECT_EQ(grid.value({1, 0}), occupied_cell);
}

TEST(WorldMapImage, ScaleModeTreatsTransparentPixelsAsUnknown) {
  const unsigned char gray_alpha[] = {255, 255, 255, 254, 0, 0};
  Image image = decode_png(png_bytes(3, 1, PNG_FORMAT_GA, gray_alpha), "scale.png");
  ASSERT_EQ(image.channels, 2);
  OccupancyGrid grid = grid_from_image(image, metadata(MapMode::scale));
  EXPECT_EQ(grid.value({0, 0}), free_cell);
  EXPECT_EQ(grid.value({1, 0}), unknown_cell);
  EXPECT_EQ(grid.value({2, 0}), unknown_cell);
}

TEST(WorldMapImage, TrinaryAveragesAlphaWithTheColours) {
  // (0, opaque): (0+0+0+255)/4 = 0.25 -> occupancy 0.75, occupied.
  // (255, transparent): (255*3+0)/4 = 0.75 -> occupancy 0.25, unknown with free_thresh 0.196.
  const unsigned char gray_alpha[] = {0, 255, 255, 0, 255, 255};
  OccupancyGrid grid = grid_from_image(decode_png(png_bytes(3, 1, PNG_FORMAT_GA, gray_alpha), "a.png"), metadata());
  EXPECT_EQ(grid.value({0, 0}), occupied_cell);
  EXPECT_EQ(grid.value({1, 0}), unknown_cell);
  EXPECT_EQ(grid.value({2, 0}), free_cell);
}

TEST(WorldMapImage, ColourPixelsAverageTheirChannels) {
  const unsigned char rgb[] = {255, 0, 0, 255, 255, 0, 255, 255, 255};
  Image image = decode_png(png_bytes(3, 1, PNG_FORMAT_RGB, rgb), "rgb.png");
  ASSERT_EQ(image.channels, 3);
  OccupancyGrid grid = grid_from_image(image, metadata());
  EXPECT_EQ(grid.value({0, 0}), occupied_cell);  // shade 1/3: occupancy 0.67
  EXPECT_EQ(grid.value({1, 0}), unknown_cell);   // shade 2/3: occupancy 0.33
  EXPECT_EQ(grid.value({2, 0}), free_cell);
}

TEST(WorldMapImage, RawModeCopiesValues) {
  std::string pgm = "P2 4 1 255 0 42 100 101";
  OccupancyGrid grid = grid_from_image(decode_pgm(pgm, "raw.pgm"), metadata(MapMode::raw));
  EXPECT_EQ(grid.value({0, 0}), 0);
  EXPECT_EQ(grid.value({1, 0}), 42);
  EXPECT_EQ(grid.value({2, 0}), 100);
  EXPECT_EQ(grid.value({3, 0}), unknown_cell);
}

TEST(WorldMapImage, SixteenBitImages) {
  std::string p5 = "P5 2 1 1000\n";
  p5 += std::string("\x03\xe8\x00\x00", 4);  // 1000 (white), 0 (black), big-endian
  OccupancyGrid grid = grid_from_image(decode_pgm(p5, "deep.pgm"), metadata());
  EXPECT_EQ(grid.value({0, 0}), free_cell);
  EXPECT_EQ(grid.value({1, 0}), occupied_cell);

  const png_uint_16 gray[] = {65535, 0};
  Image image = decode_png(png_bytes(2, 1, PNG_FORMAT_LINEAR_Y, gray), "deep.png");
  EXPECT_EQ(image.max_value, 65535u);
  grid = grid_from_image(image, metadata());
  EXPECT_EQ(grid.value({0, 0}), free_cell);
  EXPECT_EQ(grid.value({1, 0}), occupied_cell);
}

TEST(WorldMapImage, BinaryAndAsciiPgmAgree) {
  std::string p5 = "P5\n3 2\n255\n";
  const unsigned char samples[] = {0, 254, 205, 255, 100, 0};
  p5.append(reinterpret_cast<const char*>(samples), sizeof samples);
  EXPECT_EQ(grid_from_image(decode_pgm(p5, "b.pgm"), metadata()),
            grid_from_image(decode_pgm(ascii_pgm, "a.pgm"), metadata()));
}

TEST(WorldMapImage, BadImagesAreLoadErrors) {
  EXPECT_THROW((void)decode_pgm("P6 1 1 255 x", "x.pgm"), LoadError);
  EXPECT_THROW((void)decode_pgm("P5 4 4 255\n\x01", "short.pgm"), LoadError);
  EXPECT_THROW((void)decode_pgm("P2 2 1 255 1", "short.pgm"), LoadError);
  EXPECT_THROW((void)decode_pgm("P2 1 1 10 11", "above.pgm"), LoadError);
  EXPECT_THROW((void)decode_pgm("P2 1 1 0 0", "zero.pgm"), LoadError);
  EXPECT_THROW((void)decode_pgm("P5 999999999 999999999 255\n", "huge.pgm"), LoadError);
  EXPECT_THROW((void)decode_png("\x89PNG\r\n\x1a\n garbage", "bad.png"), LoadError);
  EXPECT_THROW((void)decode_image("GIF89a", "map.gif"), LoadError);
  try {
    (void)decode_pgm("P5 4 4 255\n", "short.pgm");
    FAIL();
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, "short.pgm");
    EXPECT_NE(error.reason().find("truncated"), std::string::npos);
  }
}

TEST(WorldMapYaml, ReadsEveryField) {
  MapMetadata m = parse_map_yaml(
      "image: maps/home.png\nresolution: 0.05\norigin: [-1.5, 2.0, 0.1]\nnegate: 1\n"
      "occupied_thresh: 0.7\nfree_thresh: 0.2\nmode: scale\n",
      "map.yaml");
  EXPECT_EQ(m.image, "maps/home.png");
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_EQ(m.origin, (Pose2D{-1.5, 2.0, 0.1}));
  EXPECT_TRUE(m.negate);
  EXPECT_DOUBLE_EQ(m.occupied_thresh, 0.7);
  EXPECT_DOUBLE_EQ(m.free_thresh, 0.2);
  EXPECT_EQ(m.mode, MapMode::scale);
  EXPECT_EQ(parse_map_yaml("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: false\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n", "m.yaml").mode,
            MapMode::trinary);  // mode defaults to trinary, as in Nav2
}

TEST(WorldMapYaml, ErrorsNameFileAndLine) {
  auto line_of = [](const std::string& text) {
    try {
      (void)parse_map_yaml(text, "bad.yaml");
    } catch (const LoadError& error) {
      EXPECT_EQ(error.where().file, "bad.yaml");
      return error.where().line;
    }
    ADD_FAILURE() << "no error for: " << text;
    return std::size_t{0};
  };
  std::string good_tail = "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n";
  EXPECT_EQ(line_of("image: a.pgm\nresolution: 1\norigin: [0, 0]\n" + good_tail), 3u);
  EXPECT_EQ(line_of("image: a.pgm\nresolution: -1\norigin: [0, 0, 0]\n" + good_tail), 2u);
  EXPECT_EQ(line_of("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\n" + good_tail + "mode: fancy\n"), 7u);
  EXPECT_EQ(line_of("image: a.pgm\nresolution: [1\n"), 3u);  // syntax error at the end of input
  EXPECT_GT(line_of("resolution: 1\norigin: [0, 0, 0]\n" + good_tail), 0u);  // no image
  EXPECT_GT(line_of("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.2\nfree_thresh: 0.5\n"), 0u);
  EXPECT_GT(line_of("image: a.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"), 0u);
}

TEST(WorldOccupancyGrid, ConvertsBetweenWorldAndCells) {
  OccupancyGrid grid(4, 3, 0.5, {-1, 2, 0});
  EXPECT_EQ(grid.world_to_cell({-1, 2}), (CellIndex{0, 0}));
  EXPECT_EQ(grid.world_to_cell({0.9, 3.4}), (CellIndex{3, 2}));
  EXPECT_FALSE(grid.world_to_cell({1.0, 2.5}));  // right edge is outside
  EXPECT_FALSE(grid.world_to_cell({-1.1, 2.5}));
  EXPECT_EQ(grid.cell_center({1, 1}), (Point2{-0.25, 2.75}));
  EXPECT_EQ(grid.state_at({0, 3}), CellState::unknown);

  OccupancyGrid turned(4, 2, 1.0, {0, 0, M_PI / 2});  // x of the grid runs along the map's y
  auto cell = turned.world_to_cell({-0.5, 2.5});
  ASSERT_TRUE(cell);
  EXPECT_EQ(*cell, (CellIndex{2, 0}));
  Point2 back = turned.cell_center({2, 0});
  EXPECT_NEAR(back.x, -0.5, 1e-9);
  EXPECT_NEAR(back.y, 2.5, 1e-9);
}

TEST(WorldSaveMap, WritesWhatNav2MapSaverWrites) {
  OccupancyGrid grid(3, 2, 0.05, {1, 2, 0});
  grid.set_state({0, 0}, CellState::free);
  grid.set_state({1, 0}, CellState::occupied);
  grid.set_value({0, 1}, 10);   // free below free_thresh*100
  grid.set_value({1, 1}, 80);   // occupied above occupied_thresh*100
  std::string image = encode_map_image(grid, MapMode::trinary);
  // Top image row is grid row 1.
  std::string expected_header = "P5\n# errand map\n3 2\n255\n";
  ASSERT_EQ(image.substr(0, expected_header.size()), expected_header);
  std::string pixels = image.substr(expected_header.size());
  EXPECT_EQ(pixels, std::string("\xfe\x00\xcd\xfe\x00\xcd", 6));

  auto folder = scratch("save");
  save_map(grid, folder / "map.yaml");
  std::string yaml = read_file(folder / "map.yaml");
  EXPECT_NE(yaml.find("image: map.pgm"), std::string::npos);
  EXPECT_NE(yaml.find("mode: trinary"), std::string::npos);
  EXPECT_NE(yaml.find("negate: 0"), std::string::npos);
  MapMetadata read_back;
  OccupancyGrid loaded = load_map(folder / "map.yaml", read_back);
  EXPECT_EQ(read_back.origin, (Pose2D{1, 2, 0}));
  EXPECT_EQ(loaded.state({0, 0}), CellState::free);
  EXPECT_EQ(loaded.state({1, 0}), CellState::occupied);
  EXPECT_EQ(loaded.state({2, 0}), CellState::unknown);
  EXPECT_EQ(loaded.state({0, 1}), CellState::free);
  EXPECT_EQ(loaded.state({1, 1}), CellState::occupied);
  std::filesystem::remove_all(folder);
}

TEST(WorldSaveMap, UnknownStaysUnknownWithNav2DefaultThresholds) {
  OccupancyGrid grid(2, 1, 0.1);
  grid.set_thresholds(0.25, 0.65);
  grid.set_state({0, 0}, CellState::unknown);
  grid.set_state({1, 0}, CellState::free);
  auto folder = scratch("thresholds");
  save_map(grid, folder / "map.yaml");
  OccupancyGrid loaded = load_map(folder / "map.yaml");
  EXPECT_EQ(loaded.state({0, 0}), CellState::unknown);
  EXPECT_EQ(loaded.state({1, 0}), CellState::free);
  std::filesystem::remove_all(folder);
}

TEST(WorldSaveMap, RawAndScaleModesRoundTrip) {
  OccupancyGrid grid(4, 1, 0.1);
  grid.set_value({0, 0}, 0);
  grid.set_value({1, 0}, 37);
  grid.set_value({2, 0}, 100);
  auto folder = scratch("modes");
  save_map(grid, folder / "raw.yaml", {MapMode::raw, ""});
  EXPECT_EQ(load_map(folder / "raw.yaml"), grid);
  save_map(grid, folder / "scale.yaml", {MapMode::scale, ""});
  EXPECT_TRUE(std::filesystem::exists(folder / "scale.png"));
  OccupancyGrid scaled = load_map(folder / "scale.yaml");
  EXPECT_EQ(scaled.value({3, 0}), unknown_cell);  // transparent
  EXPECT_EQ(scaled.value({2, 0}), occupied_cell);
  EXPECT_EQ(scaled.value({0, 0}), free_cell);
  std::filesystem::remove_all(folder);
}

// Found by the map.yaml fuzzer: an image name ending in a carriage return was written plain, and
// read back without it.
TEST(WorldSaveMap, AnyImageNameReadsBackAsWritten) {
  for (std::string image : {"4\r", "map\r.pgm", " map.pgm", "null", "map.pgm"}) {
    MapMetadata metadata;
    metadata.image = image;
    metadata.resolution = 0.05;
    EXPECT_EQ(parse_map_yaml(to_map_yaml(metadata), "<written>").image, image) << to_map_yaml(metadata);
  }
}

TEST(WorldLoadMap, TextThatCannotBeWrittenBackIsRefusedWhereItStands) {
  const std::string rest = "\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.1\n";
  try {
    (void)parse_map_yaml("image: \"|\\ufffe\"" + rest, "map.yaml");
    ADD_FAILURE() << "a noncharacter was accepted";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 1u);
    EXPECT_NE(std::string(error.what()).find("cannot write back"), std::string::npos) << error.what();
  }
  EXPECT_EQ(parse_map_yaml("image: \"caf\\u00e9\"" + rest, "map.yaml").image, "caf\xC3\xA9");
}

TEST(WorldLoadMap, ImagePathIsRelativeToTheYaml) {
  auto folder = scratch("relative");
  std::filesystem::create_directories(folder / "images");
  write_file_atomically(folder / "images" / "home.pgm", ascii_pgm);
  write_file_atomically(folder / "map.yaml",
                        "image: images/home.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  OccupancyGrid grid = load_map(folder / "map.yaml");
  EXPECT_EQ(grid.width(), 3u);
  EXPECT_THROW((void)load_map(folder / "missing.yaml"), LoadError);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace errand::world
