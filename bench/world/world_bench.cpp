// Speed of the semantic map's questions and files:
//   - the room containing a point on a generated 10 000-room world, through the R-tree of room
//     boxes and Boost.Geometry covered_by, against a linear even-odd scan over every room polygon
//     (the thesis's algorithm 1), both a full scan that answers what room_at answers (lowest id
//     on shared walls) and one that stops at the first hit; the ratios are printed at the end;
//   - validating that world (room overlaps through the R-tree);
//   - applying an update batch;
//   - loading a small world folder, and data/worlds/incheon2026 when it is there.
//
//   ./bench/world/bench_world
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include "errand/common/atomic_file.hpp"
#include "errand/world/semantic_file.hpp"
#include "errand/world/world.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using namespace errand::world;

// A grid of side x side rooms, 4 m apart; every other room is L-shaped, so that polygons are
// not all boxes.
SemanticMap grid_of_rooms(int side) {
  SemanticMap map;
  map.name = "benchmark grid";
  for (int row = 0; row < side; ++row) {
    for (int column = 0; column < side; ++column) {
      double x = column * 4.0;
      double y = row * 4.0;
      Room room;
      room.id = "room_" + std::to_string(row) + "_" + std::to_string(column);
      room.name = room.id;
      if ((row + column) % 2 == 0) {
        room.outline = {{x, y}, {x + 4, y}, {x + 4, y + 4}, {x, y + 4}};
      } else {
        room.outline = {{x, y}, {x + 4, y}, {x + 4, y + 2}, {x + 2, y + 2}, {x + 2, y + 4}, {x, y + 4}};
      }
      map.rooms.push_back(std::move(room));
    }
  }
  return map;
}

const World& big_world() {
  static const World world(grid_of_rooms(100));
  return world;
}

const std::vector<Point2>& query_points() {
  static const std::vector<Point2> points = [] {
    std::mt19937 random(42);
    std::uniform_real_distribution<double> coordinate(0.0, 400.0);
    std::vector<Point2> list(4096);
    for (auto& p : list) p = {coordinate(random), coordinate(random)};
    return list;
  }();
  return points;
}

// Algorithm 1 of the thesis: count the crossings of a horizontal line through the point with
// the polygon's edges left of it; odd means inside. Horizontal edges are skipped, and an edge's
// end points are handled half-open (lower end counts, upper does not) so that a line through a
// vertex is counted once.
bool even_odd_inside(const Polygon& polygon, Point2 point) {
  bool inside = false;
  for (std::size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if (a.y == b.y) continue;
    if ((a.y > point.y) == (b.y > point.y)) continue;
    double crossing = a.x + (point.y - a.y) * (b.x - a.x) / (b.y - a.y);
    if (crossing <= point.x) inside = !inside;
  }
  return inside;
}

void BM_RoomAtRTree(benchmark::State& state) {
  const World& world = big_world();
  const auto& points = query_points();
  std::size_t i = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    const Room* room = world.room_at(points[i++ & 4095]);
    found += room != nullptr;
    benchmark::DoNotOptimize(room);
  }
  state.counters["rooms"] = static_cast<double>(world.semantic().rooms.size());
  if (found == 0) state.SkipWithError("no point was in a room");
}
BENCHMARK(BM_RoomAtRTree);

// The same question as room_at: every room is tested, and the lowest id among the rooms that
// hold the point wins.
void BM_RoomAtLinearEvenOdd(benchmark::State& state) {
  const auto& rooms = big_world().semantic().rooms;
  const auto& points = query_points();
  std::size_t i = 0;
  for (auto _ : state) {
    Point2 p = points[i++ & 4095];
    const Room* found = nullptr;
    for (const Room& room : rooms) {
      if ((found == nullptr || room.id < found->id) && even_odd_inside(room.outline, p)) found = &room;
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["rooms"] = static_cast<double>(rooms.size());
}
BENCHMARK(BM_RoomAtLinearEvenOdd);

// A scan that stops at the first room holding the point (no rule for shared walls): on average
// it tests half of the rooms.
void BM_RoomAtLinearEvenOddFirstHit(benchmark::State& state) {
  const auto& rooms = big_world().semantic().rooms;
  const auto& points = query_points();
  std::size_t i = 0;
  for (auto _ : state) {
    Point2 p = points[i++ & 4095];
    const Room* found = nullptr;
    for (const Room& room : rooms) {
      if (even_odd_inside(room.outline, p)) {
        found = &room;
        break;
      }
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["rooms"] = static_cast<double>(rooms.size());
}
BENCHMARK(BM_RoomAtLinearEvenOddFirstHit);

void BM_Validate10000Rooms(benchmark::State& state) {
  const World& world = big_world();
  for (auto _ : state) {
    auto diagnostics = world.validate();
    benchmark::DoNotOptimize(diagnostics);
  }
}
BENCHMARK(BM_Validate10000Rooms)->Unit(benchmark::kMillisecond);

SemanticMap small_home() {
  SemanticMap map = grid_of_rooms(2);
  map.doors.push_back({.id = "door_a", .name = "door a", .room_a = "room_0_0", .room_b = "room_0_1", .passage = {{4, 1}, {4, 2}}});
  map.locations.push_back({.id = "table", .name = "table", .category = "table", .room = "room_0_0",
                           .footprint = {{1, 1}, {2, 1}, {2, 2}, {1, 2}}, .placeable = true, .volumes = {Relation::on}});
  for (int i = 0; i < 20; ++i) {
    map.objects.push_back({.id = "cup_" + std::to_string(i), .name = "cup", .category = "container",
                           .size = Size3{0.1, 0.1, 0.1}, .weight = 0.2, .placement = {"table", Relation::on, {}}});
  }
  map.people.push_back({.id = "ann", .name = "Ann", .position = {1, 3, 0}});
  return map;
}

void BM_ApplyMovePerson(benchmark::State& state) {
  World world(small_home());
  double x = 0.5;
  for (auto _ : state) {
    x = x > 3.5 ? 0.5 : x + 0.01;
    auto result = world.apply(UpdateRequest().move_person("ann", {x, 3, 0}));
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_ApplyMovePerson);

std::filesystem::path small_world_folder() {
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() / ("errand_bench_world_" + std::to_string(::getpid()));
    OccupancyGrid grid(400, 400, 0.05, {-1, -1, 0}, free_cell);
    save_world(path, World(small_home(), grid));
    return path;
  }();
  return folder;
}

void BM_LoadSmallWorldFolder(benchmark::State& state) {
  auto folder = small_world_folder();
  for (auto _ : state) {
    auto loaded = load_world(folder);
    benchmark::DoNotOptimize(loaded);
  }
}
BENCHMARK(BM_LoadSmallWorldFolder)->Unit(benchmark::kMillisecond);

void BM_LoadIncheonWorld(benchmark::State& state) {
  std::filesystem::path folder = std::filesystem::path(ERRAND_DATA_DIR) / "worlds" / "incheon2026";
  for (auto _ : state) {
    auto loaded = load_world(folder);
    benchmark::DoNotOptimize(loaded);
  }
}

// Prints what Google Benchmark prints, then the R-tree's speed-up over the linear scan.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) times_[run.benchmark_name()] = run.GetAdjustedCPUTime();  // CPU time: steadier on a shared machine
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    auto tree = times_.find("BM_RoomAtRTree");
    if (tree == times_.end() || !(tree->second > 0.0)) return;
    for (const char* scan_name : {"BM_RoomAtLinearEvenOdd", "BM_RoomAtLinearEvenOddFirstHit"}) {
      auto scan = times_.find(scan_name);
      if (scan == times_.end()) continue;
      std::printf("room_at on %zu rooms: R-tree %.3g ns CPU, %s %.3g ns CPU: speed-up %.0fx (goal: at least 100x)\n",
                  big_world().semantic().rooms.size(), tree->second, scan_name, scan->second,
                  scan->second / tree->second);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  if (std::filesystem::exists(std::filesystem::path(ERRAND_DATA_DIR) / "worlds" / "incheon2026" / "semantic.yaml")) {
    benchmark::RegisterBenchmark("BM_LoadIncheonWorld", BM_LoadIncheonWorld)->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  std::filesystem::remove_all(small_world_folder());
  return 0;
}
