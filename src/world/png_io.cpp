// PNG map images through libpng, read without colour or gamma conversions so that samples reach
// the occupancy rules exactly as Magick hands them to nav2_map_server.

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

#include "errand/common/error.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::world {

namespace {

struct MemoryReader {
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;
};

struct PngSession {
  png_structp png = nullptr;
  png_infop info = nullptr;
  MemoryReader reader;
  char error[200] = {};
};

void read_from_memory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->size - reader->position < length) png_error(png, "PNG data is truncated");
  std::memcpy(out, reader->data + reader->position, length);
  reader->position += length;
}

void on_error(png_structp png, png_const_charp message) {
  auto* session = static_cast<PngSession*>(png_get_error_ptr(png));
  std::snprintf(session->error, sizeof session->error, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // warnings do not stop a map from loading

struct Layout {
  png_uint_32 width = 0;
  png_uint_32 height = 0;
  int channels = 0;
  int bit_depth = 0;
  std::size_t row_bytes = 0;
};

// The libpng calls that may longjmp live in functions that own no C++ objects, so that the
// jump skips no destructor.
bool read_layout(PngSession& session, Layout& layout) {
  if (setjmp(png_jmpbuf(session.png))) return false;
  png_set_read_fn(session.png, &session.reader, read_from_memory);
  png_set_user_limits(session.png, 1u << 16, 1u << 16);
  png_read_info(session.png, session.info);
  int color_type = png_get_color_type(session.png, session.info);
  int bit_depth = png_get_bit_depth(session.png, session.info);
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(session.png);
  if (color_type == PNG_COLOR_TYPE_GRAY && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(session.png);
  if (png_get_valid(session.png, session.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(session.png);
  png_set_interlace_handling(session.png);
  png_read_update_info(session.png, session.info);
  layout.width = png_get_image_width(session.png, session.info);
  layout.height = png_get_image_height(session.png, session.info);
  layout.channels = png_get_channels(session.png, session.info);
  layout.bit_depth = png_get_bit_depth(session.png, session.info);
  layout.row_bytes = png_get_rowbytes(session.png, session.info);
  return true;
}

bool read_rows(PngSession& session, png_bytepp rows) {
  if (setjmp(png_jmpbuf(session.png))) return false;
  png_read_image(session.png, rows);
  png_read_end(session.png, nullptr);
  return true;
}

class PngReadGuard {
 public:
  explicit PngReadGuard(PngSession& session) : session_(session) {}
  ~PngReadGuard() { png_destroy_read_struct(&session_.png, &session_.info, nullptr); }
  PngReadGuard(const PngReadGuard&) = delete;
  PngReadGuard& operator=(const PngReadGuard&) = delete;

 private:
  PngSession& session_;
};

}  // namespace

Image decode_png(std::string_view bytes, const std::string& file) {
  PngSession session;
  session.reader = {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0};
  session.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &session, on_error, on_warning);
  if (session.png == nullptr) throw LoadError({file, 0, 0}, "cannot start the PNG reader");
  PngReadGuard guard(session);
  session.info = png_create_info_struct(session.png);
  if (session.info == nullptr) throw LoadError({file, 0, 0}, "cannot start the PNG reader");

  Layout layout;
  if (!read_layout(session, layout)) throw LoadError({file, 0, 0}, std::string("bad PNG: ") + session.error);
  if (layout.width == 0 || layout.height == 0 || layout.channels < 1 || layout.channels > 4 ||
      (layout.bit_depth != 8 && layout.bit_depth != 16)) {
    throw LoadError({file, 0, 0}, "unsupported PNG layout");
  }
  if (std::size_t{layout.width} * layout.height > (std::size_t{1} << 26)) {
    throw LoadError({file, 0, 0}, "PNG image is too large for a map");
  }
  std::vector<unsigned char> buffer(layout.row_bytes * layout.height);
  std::vector<png_bytep> rows(layout.height);
  for (png_uint_32 y = 0; y < layout.height; ++y) rows[y] = buffer.data() + y * layout.row_bytes;
  if (!read_rows(session, rows.data())) throw LoadError({file, 0, 0}, std::string("bad PNG: ") + session.error);

  Image image;
  image.width = layout.width;
  image.height = layout.height;
  image.channels = layout.channels;
  image.max_value = layout.bit_depth == 16 ? 65535 : 255;
  std::size_t samples = image.width * image.height * static_cast<std::size_t>(image.channels);
  image.samples.resize(samples);
  std::size_t per_row = image.width * static_cast<std::size_t>(image.channels);
  for (std::size_t y = 0; y < image.height; ++y) {
    const unsigned char* row = rows[y];
    for (std::size_t i = 0; i < per_row; ++i) {
      image.samples[y * per_row + i] = layout.bit_depth == 16
                                           ? static_cast<std::uint16_t>((row[2 * i] << 8) | row[2 * i + 1])
                                           : row[i];
    }
  }
  return image;
}

std::string encode_png_rgba(std::size_t width, std::size_t height, const std::vector<unsigned char>& rgba) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGBA;
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&image, nullptr, &size, 0, rgba.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("cannot encode PNG: ") + image.message);
  }
  std::string out(size, '\0');
  if (!png_image_write_to_memory(&image, out.data(), &size, 0, rgba.data(), 0, nullptr)) {
    throw std::runtime_error(std::string("cannot encode PNG: ") + image.message);
  }
  out.resize(size);
  return out;
}

}  // namespace errand::world
