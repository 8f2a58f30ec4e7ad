#pragma once
// The metric layer of errand's world: an occupancy grid in the format of Nav2's map_server
// (map.yaml + a PGM or PNG image). Pixels are read exactly as nav2_map_server reads them, and
// the maps errand writes are what Nav2's map_saver writes, so they load in Nav2 unchanged.
//
// Cell values follow nav_msgs/OccupancyGrid: -1 unknown, 0 free ... 100 occupied. Cells are
// stored row by row starting at the bottom row of the map (the last row of the image), cell
// (0, 0) being the lower-left cell whose corner is the map's origin.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/world/geometry.hpp"

namespace errand::world {

enum class MapMode { trinary, scale, raw };

[[nodiscard]] const char* to_string(MapMode mode);

// The contents of a Nav2 map.yaml.
struct MapMetadata {
  std::string image{};       // as written in the file: relative to the yaml file's folder, or absolute
  double resolution = 0.05;  // metres per cell
  Pose2D origin{};           // pose of the lower-left cell's corner in the map frame
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;  // ROS 1 map_saver's value: 205 (unknown) stays unknown
  MapMode mode = MapMode::trinary;
  // Not part of Nav2's format, but written by some tools beside it: the image's size in pixels.
  // When given, the image must have this size.
  std::optional<std::size_t> width{};
  std::optional<std::size_t> height{};
  std::size_t size_line = 0;  // the line of width or height in the file, for errors
};

enum class CellState { free, occupied, unknown };

[[nodiscard]] const char* to_string(CellState state);

struct CellIndex {
  std::size_t x = 0;  // column, from the left
  std::size_t y = 0;  // row, from the bottom

  friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

inline constexpr std::int8_t unknown_cell = -1;
inline constexpr std::int8_t free_cell = 0;
inline constexpr std::int8_t occupied_cell = 100;

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  // A width x height grid filled with `fill`.
  OccupancyGrid(std::size_t width, std::size_t height, double resolution, Pose2D origin = {},
                std::int8_t fill = unknown_cell);

  [[nodiscard]] bool empty() const { return cells_.empty(); }
  [[nodiscard]] std::size_t width() const { return width_; }
  [[nodiscard]] std::size_t height() const { return height_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const Pose2D& origin() const { return origin_; }

  // The thresholds that classify cell values into free/occupied/unknown (state()), and that
  // saving in trinary mode uses, as Nav2's map_saver does: value <= free_thresh*100 is free,
  // value >= occupied_thresh*100 is occupied, anything else (and -1) unknown.
  [[nodiscard]] double occupied_thresh() const { return occupied_thresh_; }
  [[nodiscard]] double free_thresh() const { return free_thresh_; }
  void set_thresholds(double free_thresh, double occupied_thresh);

  [[nodiscard]] bool contains(CellIndex cell) const { return cell.x < width_ && cell.y < height_; }
  [[nodiscard]] std::int8_t value(CellIndex cell) const;
  void set_value(CellIndex cell, std::int8_t value);
  [[nodiscard]] CellState state(CellIndex cell) const;
  void set_state(CellIndex cell, CellState state);

  // The cell that contains the point of the map frame; nullopt outside the grid.
  [[nodiscard]] std::optional<CellIndex> world_to_cell(Point2 point) const;
  // The centre of the cell in the map frame.
  [[nodiscard]] Point2 cell_center(CellIndex cell) const;
  // The state of the cell under the point; unknown outside the grid.
  [[nodiscard]] CellState state_at(Point2 point) const;

  // Row by row from the bottom row, as nav_msgs/OccupancyGrid's data.
  [[nodiscard]] const std::vector<std::int8_t>& cells() const { return cells_; }

  friend bool operator==(const OccupancyGrid&, const OccupancyGrid&) = default;

 private:
  [[nodiscard]] std::size_t offset(CellIndex cell) const;

  std::size_t width_ = 0;
  std::size_t height_ = 0;
  double resolution_ = 0.05;
  Pose2D origin_{};
  double occupied_thresh_ = 0.65;
  double free_thresh_ = 0.196;
  std::vector<std::int8_t> cells_{};
};

// A decoded image: 8- or 16-bit samples, 1 (gray), 2 (gray+alpha), 3 (RGB) or 4 (RGBA)
// channels, row 0 at the top as in the file.
struct Image {
  std::size_t width = 0;
  std::size_t height = 0;
  int channels = 1;
  unsigned max_value = 255;              // largest sample value: 255, 65535, or a PGM's maxval
  std::vector<std::uint16_t> samples{};  // width * height * channels, row-major from the top
};

// Decoders for the map images errand reads; `file` names the input in LoadErrors.
[[nodiscard]] Image decode_pgm(std::string_view bytes, const std::string& file);  // P2 and P5
[[nodiscard]] Image decode_png(std::string_view bytes, const std::string& file);
// Chooses the decoder by the bytes' signature (PNG, P2, P5).
[[nodiscard]] Image decode_image(std::string_view bytes, const std::string& file);

// Parses a map.yaml's text; throws LoadError with file and line.
[[nodiscard]] MapMetadata parse_map_yaml(std::string_view text, const std::string& file);
[[nodiscard]] std::string to_map_yaml(const MapMetadata& metadata);

// Turns image pixels into cells as nav2_map_server's loadMapFromFile does.
[[nodiscard]] OccupancyGrid grid_from_image(const Image& image, const MapMetadata& metadata);

// Loads map.yaml and its image. As map_server does, a relative image path is read from the yaml
// file's folder; an image that does not exist, cannot be decoded or has another size than the
// yaml's width and height throws a LoadError naming it.
[[nodiscard]] OccupancyGrid load_map(const std::filesystem::path& yaml_file);
// Loads map.yaml and also returns its metadata.
[[nodiscard]] OccupancyGrid load_map(const std::filesystem::path& yaml_file, MapMetadata& metadata);

struct MapSaveOptions {
  MapMode mode = MapMode::trinary;  // trinary: PGM like map_saver; scale: PNG with alpha; raw: PGM
  std::string image_name;           // default: the yaml file's stem + ".pgm" (or ".png" for scale)
};

// Writes the image and then the yaml beside it, each atomically.
void save_map(const OccupancyGrid& grid, const std::filesystem::path& yaml_file,
              const MapSaveOptions& options = {});

// The image bytes save_map writes (PGM P5 or PNG), for tests and tools.
[[nodiscard]] std::string encode_map_image(const OccupancyGrid& grid, MapMode mode);

}  // namespace errand::world
