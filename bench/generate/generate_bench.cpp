// errand generate's speed: 10 000 commands for a procedural 1 000-room home, each parsed back by
// errand's parser and compared with its own expected frames (the figure: under 5 s).
// Prints how many did not parse back; figures go into docs/performance.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "errand/arena/home_generator.hpp"
#include "errand/arena/robocup_import.hpp"
#include "errand/language/generator.hpp"
#include "errand/language/json.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"

namespace {

const std::string root = ERRAND_SOURCE_DIR;

struct Home {
  errand::language::Vocabulary vocabulary;
  errand::language::LanguageFile language;
  errand::language::ShapeMeanings meanings;
};

const Home& home() {
  static const Home instance = [] {
    auto folder = std::filesystem::temp_directory_path() / "errand-bench-generate-1000";
    std::filesystem::remove_all(folder);
    errand::arena::GenerateOptions options;
    options.rooms = 1000;
    options.seed = 7;
    errand::arena::write_home_world(folder, errand::arena::generate_home(options));
    Home h{errand::language::vocabulary_for_world(folder),
           errand::language::load_language_file(root + "/data/language/en.yaml"),
           errand::language::load_shape_meanings(root + "/data/language/en-frames.yaml")};
    std::filesystem::remove_all(folder);
    return h;
  }();
  return instance;
}

// Generator and parser built once per run (as `errand generate` and `errand parse` do), then
// 10 000 commands generated and each parsed back.
void BM_Generate10000AndParseBack(benchmark::State& state) {
  const auto& h = home();
  std::size_t mismatched = 0;
  for (auto _ : state) {
    errand::language::CommandGenerator generator(h.vocabulary, h.language, h.meanings);
    errand::language::Parser parser(h.vocabulary, h.language);
    mismatched = 0;
    for (std::size_t i = 0; i < 10000; ++i) {
      auto command = generator.generate(1, i);
      auto result = parser.parse(command.text);
      auto got = nlohmann::json::parse(errand::language::to_json(result)["steps"].dump());
      auto expected = nlohmann::json::parse(command.expected.dump());
      if (!result.ok || !errand::language::json_matches(expected, got)) ++mismatched;
    }
  }
  state.counters["not_parsed_back"] = static_cast<double>(mismatched);
  state.counters["rooms"] = static_cast<double>(h.vocabulary.rooms.size());
}
BENCHMARK(BM_Generate10000AndParseBack)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GenerateOnly(benchmark::State& state) {
  const auto& h = home();
  errand::language::CommandGenerator generator(h.vocabulary, h.language, h.meanings);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(generator.generate(2, i++).text.size());
}
BENCHMARK(BM_GenerateOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
