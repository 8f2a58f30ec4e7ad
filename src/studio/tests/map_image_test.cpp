#include <gtest/gtest.h>

#include "errand/studio/map_image.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::studio {
namespace {

TEST(MapImage, IsAnRgbaPngOfTheGridWithNorthUp) {
  world::OccupancyGrid grid(3, 2, 0.05);
  grid.set_state({0, 0}, world::CellState::occupied);  // bottom left
  grid.set_state({2, 1}, world::CellState::free);      // top right
  auto png = render_map_png(grid);
  auto image = world::decode_png(png, "<map>");
  ASSERT_EQ(image.width, 3u);
  ASSERT_EQ(image.height, 2u);
  ASSERT_EQ(image.channels, 4);
  auto pixel = [&](std::size_t x, std::size_t row, int channel) {
    return image.samples[(row * image.width + x) * 4 + static_cast<std::size_t>(channel)];
  };
  // Image row 0 is the grid's top row.
  EXPECT_LT(pixel(0, 1, 0), 100);   // occupied: dark
  EXPECT_EQ(pixel(0, 1, 3), 255);
  EXPECT_GT(pixel(2, 0, 0), 200);   // free: light
  EXPECT_EQ(pixel(1, 0, 3), 0);     // unknown: transparent
}

TEST(MapImage, EmptyGridIsOneTransparentPixel) {
  auto image = world::decode_png(render_map_png(world::OccupancyGrid{}), "<map>");
  EXPECT_EQ(image.width, 1u);
  EXPECT_EQ(image.height, 1u);
}

}  // namespace
}  // namespace errand::studio
