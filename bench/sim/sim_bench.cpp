// The simulated robot's speed: A* on large generated grids (rooms of a house-like maze with
// door gaps), building the inflated planning grid, and a whole ten-step GPSR-like command on
// the simulated clock (the planner side is a fixed script here: the cost is the robot's).

#include <benchmark/benchmark.h>

#include "errand/sim/grid_planner.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "tests/test_home.hpp"

namespace {

using namespace errand;

// side x side cells at 5 cm: walls every 4 m with a 1 m gap in each, so paths wind through
// door after door, like a large building.
world::OccupancyGrid maze(std::size_t side) {
  world::OccupancyGrid grid(side, side, 0.05, {}, world::free_cell);
  const std::size_t room = 80;  // 4 m
  for (std::size_t y = 0; y < side; ++y) {
    for (std::size_t x = 0; x < side; ++x) {
      bool wall_x = x % room == 0, wall_y = y % room == 0;
      std::size_t gap_y = (x / room * 37 + 20) % (room - 30) + 5;  // door position varies per wall
      std::size_t gap_x = (y / room * 53 + 10) % (room - 30) + 5;
      bool in_gap_x = wall_x && (y % room) >= gap_x && (y % room) < gap_x + 20;
      bool in_gap_y = wall_y && (x % room) >= gap_y && (x % room) < gap_y + 20;
      if ((wall_x && !in_gap_x) || (wall_y && !in_gap_y)) grid.set_value({x, y}, world::occupied_cell);
    }
  }
  return grid;
}

void BM_AStarAcrossMaze(benchmark::State& state) {
  const auto side = static_cast<std::size_t>(state.range(0));
  sim::GridPlanner planner(maze(side), 0.3);
  const double far = static_cast<double>(side) * 0.05 - 2.0;
  auto start = planner.nearest_traversable({2.0, 2.0}, 2.0);
  auto goal = planner.nearest_traversable({far, far}, 2.0);
  if (!start || !goal) return state.SkipWithError("no free start or goal");
  std::size_t waypoints = 0;
  for (auto _ : state) {
    auto path = planner.plan(*start, *goal);
    if (!path) return state.SkipWithError("no path across the maze");
    waypoints = path->size();
    benchmark::DoNotOptimize(path);
  }
  state.counters["cells"] = static_cast<double>(side * side);
  state.counters["waypoints"] = static_cast<double>(waypoints);
}
BENCHMARK(BM_AStarAcrossMaze)->Arg(400)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_InflatePlanningGrid(benchmark::State& state) {
  auto grid = maze(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    sim::GridPlanner planner(grid, 0.3);
    benchmark::DoNotOptimize(planner);
  }
}
BENCHMARK(BM_InflatePlanningGrid)->Arg(400)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);

// navigate, find_object, grab, navigate, deliver, navigate, find_person, greet, talk, count:
// ten steps in 0.1 s simulated ticks, each task started when the previous one ended.
void BM_TenStepCommand(benchmark::State& state) {
  std::vector<tasks::TaskInfo> steps;
  auto add = [&](std::string type, auto&& fill) {
    tasks::TaskInfo info;
    info.type = std::move(type);
    fill(info);
    steps.push_back(info);
  };
  add("navigate", [](auto& i) { i.location = "table"; });
  add("find_object", [](auto& i) { i.category = "drink"; i.location = "table"; });
  add("grab", [](auto& i) { i.category = "drink"; i.location = "table"; });
  add("navigate", [](auto& i) { i.person.name = "Jane"; });
  add("deliver", [](auto& i) { i.category = "drink"; i.person.name = "Jane"; });
  add("navigate", [](auto& i) { i.location = "living room"; });
  add("find_person", [](auto& i) { i.person.gesture = "waving"; });
  add("greet", [](auto& i) { i.person.gesture = "waving"; });
  add("talk", [](auto& i) { i.parameters = {{"topic", "time"}}; });
  add("count", [](auto& i) { i.parameters = {{"what", "persons"}}; });
  double sim_seconds = 0.0;
  for (auto _ : state) {
    sim::SimulatedRobot robot(sim::testing::home_world(), sim::testing::quiet_options());
    double now = 0.0;
    std::uint64_t id = 0;
    for (const auto& step : steps) {
      robot.server().handle(tasks::StartTask{++id, step}, now);
      while (true) {
        now += 0.1;
        robot.update(now);
        auto state_now = robot.server().status_of(step.type).state;
        if (state_now == tasks::State::READY || state_now == tasks::State::ERROR) break;
      }
      if (robot.server().status_of(step.type).status != tasks::Status::SUCCESS) {
        return state.SkipWithError(("step " + step.type + " failed").c_str());
      }
    }
    sim_seconds = now;
  }
  state.counters["simulated_s"] = sim_seconds;
}
BENCHMARK(BM_TenStepCommand)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
