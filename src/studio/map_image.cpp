#include "errand/studio/map_image.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <csetjmp>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace errand::studio {

namespace {

using Rgba = std::array<std::uint8_t, 4>;

constexpr Rgba free_color{250, 250, 247, 255};
constexpr Rgba occupied_color{52, 58, 70, 255};
constexpr Rgba unknown_color{0, 0, 0, 0};

Rgba color_of(world::CellState state) {
  switch (state) {
    case world::CellState::free: return free_color;
    case world::CellState::occupied: return occupied_color;
    case world::CellState::unknown: return unknown_color;
  }
  return unknown_color;
}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void ignore_flush(png_structp /*png*/) {}

struct RgbaImage {
  png_uint_32 width = 1;
  png_uint_32 height = 1;
  std::vector<std::uint8_t> pixels;  // RGBA, top row first
};

// Writes the PNG into *out; false when libpng fails. libpng reports errors by longjmp, so this
// function creates nothing with a destructor and keeps its state behind pointers.
bool encode_png(const RgbaImage* image, std::string* out) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info == nullptr ? nullptr : &info);
    return false;
  }
  png_set_write_fn(png, out, append_bytes, ignore_flush);
  png_set_IHDR(png, info, image->width, image->height, 8, PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (png_uint_32 row = 0; row < image->height; ++row) {
    png_write_row(png, image->pixels.data() + static_cast<std::size_t>(row) * image->width * 4);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string render_map_png(const world::OccupancyGrid& grid) {
  RgbaImage image;
  if (!grid.empty()) {
    image.width = static_cast<png_uint_32>(grid.width());
    image.height = static_cast<png_uint_32>(grid.height());
  }
  image.pixels.assign(static_cast<std::size_t>(image.width) * image.height * 4, 0);
  if (!grid.empty()) {
    for (std::size_t row = 0; row < image.height; ++row) {
      const std::size_t cell_y = image.height - 1 - row;  // image rows go down, grid rows go up
      for (std::size_t x = 0; x < image.width; ++x) {
        Rgba color = color_of(grid.state({x, cell_y}));
        std::copy(color.begin(), color.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>((row * image.width + x) * 4));
      }
    }
  }
  std::string out;
  if (!encode_png(&image, &out)) throw std::runtime_error("cannot encode the map image");
  return out;
}

}  // namespace errand::studio
