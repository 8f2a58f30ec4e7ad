// Fuzzes errand's reader of Nav2 map.yaml files: any input either parses or throws LoadError,
// and what parses writes back to the same metadata.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/world/occupancy_grid.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  errand::world::MapMetadata metadata;
  try {
    metadata = errand::world::parse_map_yaml(text, "<fuzz map.yaml>");
  } catch (const errand::LoadError&) {
    return 0;
  }
  errand::world::MapMetadata again;
  try {
    again = errand::world::parse_map_yaml(errand::world::to_map_yaml(metadata), "<fuzz again>");
  } catch (const errand::LoadError&) {
    std::abort();  // errand must read what it writes
  }
  if (again.image != metadata.image || again.resolution != metadata.resolution || again.origin != metadata.origin ||
      again.negate != metadata.negate || again.mode != metadata.mode ||
      again.free_thresh != metadata.free_thresh || again.occupied_thresh != metadata.occupied_thresh) {
    std::abort();
  }
  return 0;
}
