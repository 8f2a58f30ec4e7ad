#include "errand/world/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/common/yaml_text.hpp"
#include "yaml_util.hpp"

namespace errand::world {

const char* to_string(MapMode mode) {
  switch (mode) {
    case MapMode::trinary:
      return "trinary";
    case MapMode::scale:
      return "scale";
    case MapMode::raw:
      return "raw";
  }
  return "trinary";
}

const char* to_string(CellState state) {
  switch (state) {
    case CellState::free:
      return "free";
    case CellState::occupied:
      return "occupied";
    case CellState::unknown:
      return "unknown";
  }
  return "unknown";
}

// --- OccupancyGrid ------------------------------------------------------------------------

OccupancyGrid::OccupancyGrid(std::size_t width, std::size_t height, double resolution, Pose2D origin,
                             std::int8_t fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin), cells_(width * height, fill) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("occupancy grid resolution must be a positive number");
  }
}

void OccupancyGrid::set_thresholds(double free_thresh, double occupied_thresh) {
  if (!(0.0 <= free_thresh && free_thresh < occupied_thresh && occupied_thresh <= 1.0)) {
    throw std::invalid_argument("occupancy thresholds need 0 <= free_thresh < occupied_thresh <= 1");
  }
  free_thresh_ = free_thresh;
  occupied_thresh_ = occupied_thresh;
}

std::size_t OccupancyGrid::offset(CellIndex cell) const {
  if (!contains(cell)) throw std::out_of_range("cell outside the occupancy grid");
  return cell.y * width_ + cell.x;
}

std::int8_t OccupancyGrid::value(CellIndex cell) const { return cells_[offset(cell)]; }

void OccupancyGrid::set_value(CellIndex cell, std::int8_t value) {
  cells_[offset(cell)] = (value < 0 || value > 100) ? unknown_cell : value;
}

CellState OccupancyGrid::state(CellIndex cell) const {
  int value = cells_[offset(cell)];
  // The classification Nav2's map_saver uses when it writes a trinary image.
  if (value < 0 || value > 100) return CellState::unknown;
  if (value <= static_cast<int>(std::rint(free_thresh_ * 100.0))) return CellState::free;
  if (value >= static_cast<int>(std::rint(occupied_thresh_ * 100.0))) return CellState::occupied;
  return CellState::unknown;
}

void OccupancyGrid::set_state(CellIndex cell, CellState state) {
  switch (state) {
    case CellState::free:
      set_value(cell, free_cell);
      break;
    case CellState::occupied:
      set_value(cell, occupied_cell);
      break;
    case CellState::unknown:
      set_value(cell, unknown_cell);
      break;
  }
}

std::optional<CellIndex> OccupancyGrid::world_to_cell(Point2 point) const {
  if (empty()) return std::nullopt;
  // Into the grid's own frame: translate to the origin, then undo its yaw.
  double dx = point.x - origin_.x;
  double dy = point.y - origin_.y;
  double c = std::cos(origin_.yaw);
  double s = std::sin(origin_.yaw);
  double gx = (c * dx + s * dy) / resolution_;
  double gy = (-s * dx + c * dy) / resolution_;
  if (!(gx >= 0.0) || !(gy >= 0.0)) return std::nullopt;  // also rejects NaN
  if (gx >= static_cast<double>(width_) || gy >= static_cast<double>(height_)) return std::nullopt;
  return CellIndex{static_cast<std::size_t>(gx), static_cast<std::size_t>(gy)};
}

Point2 OccupancyGrid::cell_center(CellIndex cell) const {
  double gx = (static_cast<double>(cell.x) + 0.5) * resolution_;
  double gy = (static_cast<double>(cell.y) + 0.5) * resolution_;
  double c = std::cos(origin_.yaw);
  double s = std::sin(origin_.yaw);
  return {origin_.x + c * gx - s * gy, origin_.y + s * gx + c * gy};
}

CellState OccupancyGrid::state_at(Point2 point) const {
  auto cell = world_to_cell(point);
  return cell ? state(*cell) : CellState::unknown;
}

// --- Images -------------------------------------------------------------------------------

namespace {

// Bounds on what errand accepts as a map image: a 100 m x 100 m home at 1 cm per cell is 10^8
// cells; larger claims in a header are taken as corrupt rather than allocated.
constexpr std::size_t max_image_pixels = std::size_t{1} << 27;

// Reads the PGM header's numbers, skipping white space and '#' comments.
class PgmHeader {
 public:
  PgmHeader(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  unsigned long number(const char* what) {
    skip_space_and_comments();
    unsigned long value = 0;
    std::size_t digits = 0;
    while (pos_ < bytes_.size() && bytes_[pos_] >= '0' && bytes_[pos_] <= '9') {
      value = value * 10 + static_cast<unsigned long>(bytes_[pos_] - '0');
      if (value > 1'000'000'000UL) fail(std::string("PGM ") + what + " is too large");
      ++pos_;
      ++digits;
    }
    if (digits == 0) fail(std::string("PGM header: expected the ") + what);
    return value;
  }

  void skip_space_and_comments() {
    while (pos_ < bytes_.size()) {
      char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // After maxval, P5 has exactly one white-space byte before the samples.
  void single_space() {
    if (pos_ >= bytes_.size() ||
        !(bytes_[pos_] == ' ' || bytes_[pos_] == '\t' || bytes_[pos_] == '\n' || bytes_[pos_] == '\r')) {
      fail("PGM header: expected white space after maxval");
    }
    ++pos_;
  }

  [[noreturn]] void fail(const std::string& reason) const { throw LoadError({file_, 0, 0}, reason); }

  std::size_t pos_ = 2;

 private:
  std::string_view bytes_;
  const std::string& file_;
};

}  // namespace

Image decode_pgm(std::string_view bytes, const std::string& file) {
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '2' && bytes[1] != '5')) {
    throw LoadError({file, 0, 0}, "not a PGM image (expected P2 or P5)");
  }
  bool binary = bytes[1] == '5';
  PgmHeader header(bytes, file);
  Image image;
  image.width = header.number("width");
  image.height = header.number("height");
  image.max_value = static_cast<unsigned>(header.number("maxval"));
  image.channels = 1;
  if (image.width == 0 || image.height == 0) header.fail("PGM image has no pixels");
  if (image.max_value == 0 || image.max_value > 65535) header.fail("PGM maxval must be 1..65535");
  if (image.width > max_image_pixels / image.height) header.fail("PGM image is too large");
  std::size_t pixels = image.width * image.height;
  if (binary) {
    header.single_space();
    std::size_t sample_bytes = image.max_value < 256 ? 1 : 2;
    std::size_t available = bytes.size() - header.pos_;
    if (available / sample_bytes < pixels) header.fail("PGM image data is truncated");
    image.samples.resize(pixels);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data() + header.pos_);
    for (std::size_t i = 0; i < pixels; ++i) {
      unsigned value = sample_bytes == 1 ? data[i] : (unsigned{data[2 * i]} << 8) | data[2 * i + 1];
      if (value > image.max_value) header.fail("PGM sample above maxval");
      image.samples[i] = static_cast<std::uint16_t>(value);
    }
  } else {
    // Every ASCII sample takes at least two bytes (a digit and a separator).
    if ((bytes.size() - header.pos_ + 1) / 2 < pixels) header.fail("PGM image data is truncated");
    image.samples.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
      unsigned long value = header.number("sample");
      if (value > image.max_value) header.fail("PGM sample above maxval");
      image.samples[i] = static_cast<std::uint16_t>(value);
    }
  }
  return image;
}

Image decode_image(std::string_view bytes, const std::string& file) {
  static constexpr std::string_view png_signature = "\x89PNG\r\n\x1a\n";
  if (bytes.substr(0, png_signature.size()) == png_signature) return decode_png(bytes, file);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '2' || bytes[1] == '5'))
    return decode_pgm(bytes, file);
  throw LoadError({file, 0, 0}, "unsupported map image: errand reads PGM (P2, P5) and PNG");
}

// --- Pixels to cells, as nav2_map_server's loadMapFromFile --------------------------------

OccupancyGrid grid_from_image(const Image& image, const MapMetadata& metadata) {
  OccupancyGrid grid(image.width, image.height, metadata.resolution, metadata.origin);
  if (metadata.free_thresh < metadata.occupied_thresh && metadata.free_thresh >= 0.0 &&
      metadata.occupied_thresh <= 1.0) {
    grid.set_thresholds(metadata.free_thresh, metadata.occupied_thresh);
  }
  const bool has_alpha = image.channels == 2 || image.channels == 4;
  const bool gray = image.channels <= 2;
  const double max_value = static_cast<double>(image.max_value);
  const auto channels = static_cast<std::size_t>(image.channels);
  for (std::size_t row = 0; row < image.height; ++row) {
    for (std::size_t column = 0; column < image.width; ++column) {
      const std::uint16_t* pixel = &image.samples[(row * image.width + column) * channels];
      // Colour channels as Magick gives them: gray counts for red, green and blue alike.
      double sum = gray ? 3.0 * pixel[0] : static_cast<double>(pixel[0]) + pixel[1] + pixel[2];
      double count = 3.0;
      double alpha = has_alpha ? static_cast<double>(pixel[channels - 1]) : max_value;
      if (metadata.mode == MapMode::trinary && has_alpha) {
        sum += alpha;  // nav2 averages alpha in with the colour channels in trinary mode
        count += 1.0;
      }
      double shade = sum / count / max_value;
      double occupancy = metadata.negate ? shade : 1.0 - shade;
      std::int8_t cell = unknown_cell;
      switch (metadata.mode) {
        case MapMode::trinary:
          if (metadata.occupied_thresh < occupancy)
            cell = occupied_cell;
          else if (occupancy < metadata.free_thresh)
            cell = free_cell;
          break;
        case MapMode::scale:
          if (alpha < max_value)
            cell = unknown_cell;
          else if (metadata.occupied_thresh < occupancy)
            cell = occupied_cell;
          else if (occupancy < metadata.free_thresh)
            cell = free_cell;
          else {
            double scaled = std::rint((occupancy - metadata.free_thresh) /
                                      (metadata.occupied_thresh - metadata.free_thresh) * 100.0);
            cell = static_cast<std::int8_t>(std::clamp(scaled, 0.0, 100.0));
          }
          break;
        case MapMode::raw: {
          double value = std::round(shade * 255.0);
          if (0.0 <= value && value <= 100.0) cell = static_cast<std::int8_t>(value);
          break;
        }
      }
      // Image row 0 is the top of the map; grid row 0 is the bottom.
      grid.set_value({column, image.height - row - 1}, cell);
    }
  }
  return grid;
}

// --- map.yaml -----------------------------------------------------------------------------

MapMetadata parse_map_yaml(std::string_view text, const std::string& file) {
  YAML::Node document = detail::parse_document(text, file);
  try {
    if (!document.IsMap()) throw LoadError(detail::where(document, file), "a map.yaml must be a mapping");
    detail::Fields fields(document, file, "the map");
    MapMetadata metadata;
    metadata.image = fields.required_string("image");
    metadata.resolution = fields.required_number("resolution");
    if (!(metadata.resolution > 0.0))
      detail::fail(fields.get("resolution"), file, "'resolution' must be positive");
    YAML::Node origin = fields.required("origin");
    if (!origin.IsSequence() || origin.size() != 3) {
      detail::fail(origin, file, "'origin' must be a list of 3 numbers [x, y, yaw]");
    }
    metadata.origin = {fields.number(origin[0], "origin"), fields.number(origin[1], "origin"),
                       fields.number(origin[2], "origin")};
    // Nav2 requires these three; errand does too, so a map it accepts also loads in Nav2.
    // As Nav2: an integer (non-zero negates), else a boolean.
    YAML::Node negate = fields.required("negate");
    int negate_number = 0;
    bool negate_flag = false;
    if (negate.IsScalar() && YAML::convert<int>::decode(negate, negate_number))
      metadata.negate = negate_number != 0;
    else if (negate.IsScalar() && YAML::convert<bool>::decode(negate, negate_flag))
      metadata.negate = negate_flag;
    else
      detail::fail(negate, file, "'negate' must be 0 or 1");
    metadata.occupied_thresh = fields.required_number("occupied_thresh");
    metadata.free_thresh = fields.required_number("free_thresh");
    if (!(0.0 <= metadata.free_thresh && metadata.free_thresh < metadata.occupied_thresh &&
          metadata.occupied_thresh <= 1.0)) {
      detail::fail(fields.get("free_thresh"), file,
                   "thresholds need 0 <= free_thresh < occupied_thresh <= 1");
    }
    for (const char* key : {"width", "height"}) {
      auto value = fields.optional_number(key);
      if (!value) continue;
      if (!(*value >= 1.0 && *value <= 1e9 && std::floor(*value) == *value)) {
        detail::fail(fields.get(key), file, std::string("'") + key + "' must be a whole number of pixels");
      }
      (std::string_view(key) == "width" ? metadata.width : metadata.height) =
          static_cast<std::size_t>(*value);
      if (metadata.size_line == 0) metadata.size_line = detail::where(fields.get(key), file).line;
    }
    std::string mode = fields.string("mode", "trinary");
    if (mode == "trinary")
      metadata.mode = MapMode::trinary;
    else if (mode == "scale")
      metadata.mode = MapMode::scale;
    else if (mode == "raw")
      metadata.mode = MapMode::raw;
    else
      detail::fail(fields.get("mode"), file, "'mode' must be trinary, scale or raw, not '" + mode + "'");
    return metadata;
  } catch (const YAML::Exception& error) {
    throw LoadError(detail::where(error.mark, file), error.msg);
  }
}

std::string to_map_yaml(const MapMetadata& metadata) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "image" << YAML::Value;
  emit_yaml_text(out, metadata.image);  // "map.pgm\r" or "null" must survive as written
  out << YAML::Key << "mode" << YAML::Value << to_string(metadata.mode);
  out << YAML::Key << "resolution" << YAML::Value << metadata.resolution;
  out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << metadata.origin.x
      << metadata.origin.y << metadata.origin.yaw << YAML::EndSeq;
  out << YAML::Key << "negate" << YAML::Value << (metadata.negate ? 1 : 0);
  out << YAML::Key << "occupied_thresh" << YAML::Value << metadata.occupied_thresh;
  out << YAML::Key << "free_thresh" << YAML::Value << metadata.free_thresh;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

OccupancyGrid load_map(const std::filesystem::path& yaml_file, MapMetadata& metadata) {
  metadata = parse_map_yaml(read_file(yaml_file), yaml_file.string());
  std::filesystem::path image_path = metadata.image;
  if (image_path.is_relative()) image_path = yaml_file.parent_path() / image_path;
  std::error_code error;
  if (!std::filesystem::is_regular_file(image_path, error)) {
    std::string why = std::filesystem::exists(image_path, error) ? "is not a file" : "does not exist";
    std::string relative = std::filesystem::path(metadata.image).is_relative()
                               ? " (a relative image path is read from the folder of " +
                                     yaml_file.filename().string() + ", as map_server does)"
                               : "";
    throw LoadError({yaml_file.string(), 0, 0},
                    "the map image " + image_path.string() + " " + why + relative);
  }
  Image image = decode_image(read_file(image_path), image_path.string());
  if ((metadata.width && *metadata.width != image.width) ||
      (metadata.height && *metadata.height != image.height)) {
    throw LoadError({yaml_file.string(), metadata.size_line, 0},
                    "the image " + image_path.string() + " is " + std::to_string(image.width) + " x " +
                        std::to_string(image.height) + " pixels, but the yaml says " +
                        (metadata.width ? std::to_string(*metadata.width) : std::string("?")) + " x " +
                        (metadata.height ? std::to_string(*metadata.height) : std::string("?")));
  }
  return grid_from_image(image, metadata);
}

OccupancyGrid load_map(const std::filesystem::path& yaml_file) {
  MapMetadata metadata;
  return load_map(yaml_file, metadata);
}

// --- Writing, as Nav2's map_saver ---------------------------------------------------------

namespace {

std::string pgm(std::size_t width, std::size_t height, const std::vector<unsigned char>& pixels) {
  std::string out = "P5\n# errand map\n" + std::to_string(width) + " " + std::to_string(height) + "\n255\n";
  out.append(reinterpret_cast<const char*>(pixels.data()), pixels.size());
  return out;
}

// Thresholds written beside a trinary image must read its three grays back as they were
// meant: 254 free, 0 occupied, 205 unknown (occupancy 50/255 = 0.196...). Nav2's default
// free_thresh of 0.25 would read 205 as free, so it is lowered to ROS 1's 0.196.
std::pair<double, double> trinary_thresholds(const OccupancyGrid& grid) {
  double free_thresh = std::clamp(grid.free_thresh(), 0.01, 0.196);
  double occupied_thresh = std::clamp(grid.occupied_thresh(), 0.197, 0.99);
  return {free_thresh, occupied_thresh};
}

}  // namespace

// In png_io.cpp.
std::string encode_png_rgba(std::size_t width, std::size_t height, const std::vector<unsigned char>& rgba);

std::string encode_map_image(const OccupancyGrid& grid, MapMode mode) {
  const std::size_t width = grid.width();
  const std::size_t height = grid.height();
  const int free_limit = static_cast<int>(std::rint(grid.free_thresh() * 100.0));
  const int occupied_limit = static_cast<int>(std::rint(grid.occupied_thresh() * 100.0));
  std::vector<unsigned char> pixels(width * height * (mode == MapMode::scale ? 4 : 1));
  for (std::size_t row = 0; row < height; ++row) {
    for (std::size_t column = 0; column < width; ++column) {
      int cell = grid.value({column, height - row - 1});
      std::size_t at = row * width + column;
      switch (mode) {
        case MapMode::trinary: {
          unsigned char gray = 205;
          if (0 <= cell && cell <= free_limit)
            gray = 254;
          else if (occupied_limit <= cell && cell <= 100)
            gray = 0;
          pixels[at] = gray;
          break;
        }
        case MapMode::raw:
          pixels[at] = static_cast<unsigned char>(cell < 0 || cell > 100 ? 255 : cell);
          break;
        case MapMode::scale: {
          bool known = 0 <= cell && cell <= 100;
          auto gray = static_cast<unsigned char>(known ? std::lround((100.0 - cell) / 100.0 * 255.0) : 128);
          pixels[4 * at] = pixels[4 * at + 1] = pixels[4 * at + 2] = gray;
          pixels[4 * at + 3] = known ? 255 : 0;
          break;
        }
      }
    }
  }
  if (mode == MapMode::scale) return encode_png_rgba(width, height, pixels);
  return pgm(width, height, pixels);
}

void save_map(const OccupancyGrid& grid, const std::filesystem::path& yaml_file,
              const MapSaveOptions& options) {
  if (grid.empty())
    throw std::invalid_argument("cannot save an empty occupancy grid as " + yaml_file.string());
  MapMetadata metadata;
  metadata.image = options.image_name.empty()
                       ? yaml_file.stem().string() + (options.mode == MapMode::scale ? ".png" : ".pgm")
                       : options.image_name;
  metadata.mode = options.mode;
  metadata.resolution = grid.resolution();
  metadata.origin = grid.origin();
  metadata.negate = false;
  if (options.mode == MapMode::trinary) {
    std::tie(metadata.free_thresh, metadata.occupied_thresh) = trinary_thresholds(grid);
  } else {
    metadata.free_thresh = grid.free_thresh();
    metadata.occupied_thresh = grid.occupied_thresh();
  }
  std::filesystem::path image_path = metadata.image;
  if (image_path.is_relative()) image_path = yaml_file.parent_path() / image_path;
  // The image first: a crash in between leaves the old yaml beside a complete new image.
  write_file_atomically(image_path, encode_map_image(grid, options.mode));
  write_file_atomically(yaml_file, to_map_yaml(metadata));
}

}  // namespace errand::world
