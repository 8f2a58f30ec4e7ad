// How long errand takes to import a RoboCup@Home arena and to generate big homes, and how much
// memory the biggest home takes. Run: build/bench/arena/bench_arena
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>

#include "errand/arena/home_generator.hpp"
#include "errand/arena/robocup_import.hpp"

namespace {

const std::filesystem::path arenas = std::filesystem::path(ERRAND_DATA_DIR) / "arenas";

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

const errand::knowledge::KnowledgeBase& knowledge() {
  static const auto kb = errand::knowledge::KnowledgeBase::load_default();
  return kb;
}

// Reading the five files, inferring, laying out and drawing the grid (no writing).
void import_incheon(benchmark::State& state) {
  auto properties = errand::arena::default_property_table();
  for (auto _ : state) {
    auto source = errand::arena::load_arena_source(arenas / "incheon2026", arenas / "incheon2026/location_rooms.json");
    auto home = errand::arena::import_robocup(source, knowledge(), properties);
    benchmark::DoNotOptimize(home.map.objects.data());
  }
}
BENCHMARK(import_incheon)->Unit(benchmark::kMillisecond);

void generate(benchmark::State& state) {
  auto properties = errand::arena::default_property_table();
  auto vocabulary = errand::arena::default_generator_vocabulary(knowledge());
  errand::arena::GenerateOptions options;
  options.rooms = static_cast<std::size_t>(state.range(0));
  options.objects = static_cast<std::size_t>(state.range(1));
  std::size_t cells = 0;
  for (auto _ : state) {
    auto home = errand::arena::generate_home(options, knowledge(), properties, vocabulary);
    cells = home.grid.width() * home.grid.height();
    benchmark::DoNotOptimize(home.map.objects.data());
  }
  state.counters["grid_cells"] = static_cast<double>(cells);
  state.counters["peak_MiB"] = peak_memory_mib();
}
BENCHMARK(generate)->Args({1000, 10000})->Args({10000, 100000})->Unit(benchmark::kMillisecond)->Iterations(1);

// The biggest home written as a world folder (semantic.yaml, map.yaml + map.pgm, knowledge.yaml).
void generate_and_write(benchmark::State& state) {
  auto properties = errand::arena::default_property_table();
  auto vocabulary = errand::arena::default_generator_vocabulary(knowledge());
  auto folder = std::filesystem::temp_directory_path() / "errand_bench_arena_home";
  errand::arena::GenerateOptions options;
  options.rooms = static_cast<std::size_t>(state.range(0));
  options.objects = static_cast<std::size_t>(state.range(1));
  for (auto _ : state) {
    auto home = errand::arena::generate_home(options, knowledge(), properties, vocabulary);
    errand::arena::write_home_world(folder, home);
  }
  state.counters["semantic_MiB"] =
      static_cast<double>(std::filesystem::file_size(folder / "semantic.yaml")) / (1024.0 * 1024.0);
  state.counters["peak_MiB"] = peak_memory_mib();
  std::filesystem::remove_all(folder);
}
BENCHMARK(generate_and_write)->Args({10000, 100000})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
