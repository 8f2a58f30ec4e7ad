// The GPSR test's cost and the interleaving's saving: tests of three commands drawn from the
// rephrased dev corpus, text in, default faults, on the Incheon home as the map has it (the
// referee's scramble and checks are not part of this figure: its judge here checks nothing, so
// scores are not measured, only CPU and simulated time). Counters: CPU seconds per test, the
// share of tests the planner interleaved, and the interleaved run's simulated time over the same
// commands one by one (returning to the operator after each), on average and at worst.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>

#include "errand/common/random.hpp"
#include "errand/gpsr/gpsr_test.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/world/world_folder.hpp"

namespace {

const std::string root = ERRAND_SOURCE_DIR;

class NoChecks final : public errand::gpsr::Judge {
 public:
  explicit NoChecks(const errand::world::World& map) : map_(map) {}
  std::unique_ptr<errand::gpsr::Scenario> set_up(const std::vector<errand::language::Frame>&, std::uint64_t) override {
    auto scenario = std::make_unique<errand::gpsr::Scenario>();
    scenario->truth = map_;
    return scenario;
  }
  std::vector<errand::gpsr::FrameCheck> judge(const errand::gpsr::Scenario&, const std::vector<errand::language::Frame>& expected,
                                              const std::vector<errand::language::Frame>&,
                                              const errand::simulation::SimulationResult&) override {
    return std::vector<errand::gpsr::FrameCheck>(expected.size(), errand::gpsr::FrameCheck{false, false, "not checked"});
  }

 private:
  const errand::world::World& map_;
};

void BM_GpsrTest(benchmark::State& state) {
  auto loaded = errand::world::load_world(root + "/data/worlds/incheon2026");
  errand::language::Parser parser(errand::language::vocabulary_for_world(root + "/data/worlds/incheon2026"),
                                  errand::language::load_language_file(root + "/data/language/en.yaml"));
  auto corpus = errand::gpsr::load_gpsr_corpus(root + "/data/corpora/gpsr-incheon2026-dev-rephrased.jsonl");
  errand::gpsr::TextFrontEnd text(parser);
  NoChecks judge(loaded.world);
  errand::gpsr::GpsrOptions options;
  options.sim = errand::sim::default_sim_options("default");
  options.measure_one_by_one = true;
  std::size_t test = 0, interleaved = 0, compared = 0, over_limit = 0;
  double ratio_sum = 0, ratio_worst = 0, cpu = 0, longest = 0;
  for (auto _ : state) {
    errand::Random random(errand::stable_hash("bench:" + std::to_string(test)));
    std::vector<const errand::gpsr::GpsrCommand*> drawn;
    while (drawn.size() < 3) {
      const auto* c = &corpus[random.below(corpus.size())];
      if (std::find(drawn.begin(), drawn.end(), c) == drawn.end()) drawn.push_back(c);
    }
    std::clock_t start = std::clock();
    auto result = errand::gpsr::run_gpsr_test(loaded.world, loaded.knowledge, drawn, text, judge, options, test + 1);
    cpu += static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
    ++test;
    interleaved += result.interleaved ? 1 : 0;
    longest = std::max(longest, result.sim_time);
    over_limit += result.time_ran_out ? 1 : 0;
    if (result.one_by_one_time > 0) {
      double ratio = result.run_time / result.one_by_one_time;
      ratio_sum += ratio;
      ratio_worst = std::max(ratio_worst, ratio);
      ++compared;
    }
  }
  state.counters["cpu_s_per_test"] = cpu / static_cast<double>(test);
  state.counters["interleaved_share"] = static_cast<double>(interleaved) / static_cast<double>(test);
  state.counters["time_vs_one_by_one"] = compared ? ratio_sum / static_cast<double>(compared) : 0.0;
  state.counters["worst_vs_one_by_one"] = ratio_worst;
  state.counters["longest_test_s"] = longest;
  state.counters["ran_out_of_time"] = static_cast<double>(over_limit);
}
BENCHMARK(BM_GpsrTest)->Unit(benchmark::kMillisecond)->Iterations(40);

}  // namespace

BENCHMARK_MAIN();
