// Fuzzes the room proposals on small grids drawn from the bytes: the first byte is the width
// (1-64) and the resolution, every later byte four cells (2 bits each: free, occupied, unknown).
// Whatever the grid, the proposals must be simple, non-overlapping rooms whose doors lie on both
// rooms' walls: World::validate finds no error in them.
#include <cstdint>
#include <cstdlib>

#include "errand/world/room_segmentation.hpp"
#include "errand/world/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace errand::world;
  if (size < 2) return 0;
  const std::size_t width = 1 + data[0] % 64;
  const double resolution = (data[0] & 64) != 0 ? 0.05 : 0.1;
  const std::size_t cells = (size - 1) * 4;
  // Only whole rows the bytes fill: a row of fewer cells than the width would read past them.
  const std::size_t height = cells / width;
  if (height == 0) return 0;
  OccupancyGrid grid(width, height, resolution);
  for (std::size_t i = 0; i < width * height; ++i) {
    int value = (data[1 + i / 4] >> (2 * (i % 4))) & 3;
    grid.set_state({i % width, i / width}, value == 0   ? CellState::free
                                           : value == 1 ? CellState::occupied
                                                        : CellState::unknown);
  }
  SegmentationOptions options;
  options.min_room_area = 0.5;
  options.min_region_area = 0.1;
  auto segmentation = segment_rooms(grid, options);
  if (segmentation.rooms.empty() && segmentation.reason.empty()) std::abort();
  SemanticMap map;
  map.rooms = segmentation.rooms;
  map.doors = segmentation.doors;
  for (const auto& d : validate(map, nullptr)) {
    if (d.severity == errand::Severity::error) std::abort();
  }
  return 0;
}
