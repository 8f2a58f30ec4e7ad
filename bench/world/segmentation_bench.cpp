// Speed of the room proposals (errand world new --segment, errand world segment), figures in
// docs/performance.md ("Room proposals"):
//   - the AWS small house, a real SLAM map of 25 x 25 m at 5 cm (500 x 500 cells);
//   - a generated 25 x 25 m home at 5 cm: 5 x 5 rooms of 5 m joined by 0.9 m doors;
//   - the bounded-time cases at 4 000 x 4 000 cells: a generated building of 40 x 40 rooms, one
//     empty hall, and noise (each cell free or occupied by chance).
// Each prints the rooms it proposed as counters.
//
//   ./bench/world/bench_world_segmentation
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "errand/world/room_segmentation.hpp"

namespace {

using namespace errand::world;

// rooms x rooms square rooms of `room_cells`, walls 2 cells thick, joined as a comb: a door of
// `door_cells` in the middle of every wall between two rooms of a row, and of the walls between
// the rows' first rooms. The walls stay joined to the outer wall, as in a real home (a wall
// standing free of all others, up to 6 m2, would be read as furniture).
OccupancyGrid generated_home(std::size_t rooms, std::size_t room_cells, std::size_t door_cells,
                             double resolution) {
  const std::size_t wall = 2;
  const std::size_t side = rooms * (room_cells + wall) + wall;
  OccupancyGrid grid(side, side, resolution, {}, free_cell);
  for (std::size_t y = 0; y < side; ++y) {
    for (std::size_t x = 0; x < side; ++x) {
      std::size_t in_x = x % (room_cells + wall);
      std::size_t in_y = y % (room_cells + wall);
      bool wall_x = in_x < wall;
      bool wall_y = in_y < wall;
      bool outer = x < wall || y < wall || x >= side - wall || y >= side - wall;
      std::size_t door_from = wall + (room_cells - door_cells) / 2;
      bool first_column = x < room_cells + wall;
      bool door = !outer &&
                  ((wall_x && !wall_y && in_y >= door_from && in_y < door_from + door_cells) ||
                   (first_column && wall_y && !wall_x && in_x >= door_from && in_x < door_from + door_cells));
      if ((wall_x || wall_y) && !door) grid.set_value({x, y}, occupied_cell);
    }
  }
  return grid;
}

void run(benchmark::State& state, const OccupancyGrid& grid) {
  std::size_t rooms = 0;
  std::size_t doors = 0;
  double covered = 0.0;
  for (auto _ : state) {
    auto segmentation = segment_rooms(grid);
    rooms = segmentation.rooms.size();
    doors = segmentation.doors.size();
    covered = segmentation.free_cells == 0 ? 0.0
                                           : static_cast<double>(segmentation.free_cells_in_rooms) /
                                                 static_cast<double>(segmentation.free_cells);
    benchmark::DoNotOptimize(segmentation);
  }
  state.counters["rooms"] = static_cast<double>(rooms);
  state.counters["doors"] = static_cast<double>(doors);
  state.counters["free_in_rooms"] = covered;
  state.counters["cells"] = static_cast<double>(grid.width() * grid.height());
}

void BM_SmallHouse(benchmark::State& state) {
  static const OccupancyGrid grid =
      load_map(std::filesystem::path(ERRAND_SOURCE_DIR) / "data/maps/aws_small_house/map.yaml");
  run(state, grid);
}
BENCHMARK(BM_SmallHouse)->Unit(benchmark::kMillisecond);

void BM_Generated25m(benchmark::State& state) {
  static const OccupancyGrid grid = generated_home(5, 98, 18, 0.05);  // 500 x 500 cells
  run(state, grid);
}
BENCHMARK(BM_Generated25m)->Unit(benchmark::kMillisecond);

void BM_Building4000(benchmark::State& state) {
  static const OccupancyGrid grid = generated_home(40, 98, 18, 0.05);  // 4 002 x 4 002 cells
  run(state, grid);
}
BENCHMARK(BM_Building4000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_EmptyHall4000(benchmark::State& state) {
  static const OccupancyGrid grid = generated_home(1, 3996, 0, 0.05);
  run(state, grid);
}
BENCHMARK(BM_EmptyHall4000)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Noise4000(benchmark::State& state) {
  static const OccupancyGrid grid = [] {
    OccupancyGrid noise(4000, 4000, 0.05);
    std::mt19937 random(11);
    for (std::size_t y = 0; y < 4000; ++y) {
      for (std::size_t x = 0; x < 4000; ++x) {
        noise.set_value({x, y}, random() % 2 == 0 ? free_cell : occupied_cell);
      }
    }
    return noise;
  }();
  run(state, grid);
}
BENCHMARK(BM_Noise4000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
