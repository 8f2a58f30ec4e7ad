// Fuzzes the PGM and PNG decoders and the pixel rules; the first byte picks mode and negate.
#include <cstdint>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/world/occupancy_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace errand::world;
  if (size < 1) return 0;
  MapMetadata metadata;
  metadata.mode = static_cast<MapMode>(data[0] % 3);
  metadata.negate = (data[0] & 4) != 0;
  std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    Image image = decode_image(bytes, "<fuzz image>");
    OccupancyGrid grid = grid_from_image(image, metadata);
    if (grid.width() * grid.height() <= 4096) (void)encode_map_image(grid, MapMode::trinary);
  } catch (const errand::LoadError&) {
  }
  return 0;
}
