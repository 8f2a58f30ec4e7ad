// What errand's progress display costs an evaluation: one step() per command (a counter and a
// clock read) plus a redraw at most every 1/8 s. Prints its share of an `errand eval run` over
// 2 000 commands, taking the run's time per command from ERRAND_EVAL_MS_PER_COMMAND (default:
// 8.1 ms, 1 964 dev commands in 16 s on the development machine; see docs/performance.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "errand/common/progress.hpp"

namespace {

std::FILE* null_output() {
  static std::FILE* file = std::fopen("/dev/null", "w");
  return file;
}

// A display that draws (as on a terminal), stepped like an eval: redraws are rate-limited, so
// this is the per-command cost.
void BM_ProgressStep(benchmark::State& state) {
  auto progress = errand::Progress::always("eval run", 1U << 30, null_output());
  bool ok = false;
  for (auto _ : state) {
    progress.step(ok = !ok);
  }
  benchmark::DoNotOptimize(progress.state().done);
}
BENCHMARK(BM_ProgressStep);

// One redraw of the line (format + write + flush): a fresh display draws on its first step and
// again when it finishes, so this measures two.
void BM_ProgressTwoRedraws(benchmark::State& state) {
  for (auto _ : state) {
    auto progress = errand::Progress::always("eval run", 2000, null_output());
    progress.step(true);
    progress.finish();
  }
}
BENCHMARK(BM_ProgressTwoRedraws);

// Silent (not a terminal, or --quiet): what every run in a pipe or CI pays.
void BM_ProgressSilentStep(benchmark::State& state) {
  errand::Progress progress("eval run", 2000, /*quiet=*/true);
  for (auto _ : state) {
    progress.step(true);
  }
  benchmark::DoNotOptimize(progress.state().done);
}
BENCHMARK(BM_ProgressSilentStep);

// The console's table, and each benchmark's seconds per iteration for the figure.
struct Capture : benchmark::ConsoleReporter {
  std::map<std::string, double> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs)
      seconds[run.benchmark_name()] =
          run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  Capture capture;
  benchmark::RunSpecifiedBenchmarks(&capture);
  double step = capture.seconds["BM_ProgressStep"];
  double redraw = capture.seconds["BM_ProgressTwoRedraws"] / 2;
  const char* given = std::getenv("ERRAND_EVAL_MS_PER_COMMAND");
  double per_command = (given != nullptr ? std::atof(given) : 8.1) / 1000.0;
  const double commands = 2000;
  double run = commands * per_command;
  double redraws = run * 8 + 2;
  double cost = commands * step + redraws * redraw;
  std::printf(
      "\nprogress over an eval run of %.0f commands at %.1f ms each (%.1f s, %.0f redraws): "
      "%.0f ns per step, %.1f us per redraw, %.4f%% of the run\n",
      commands, per_command * 1000, run, redraws, step * 1e9, redraw * 1e6, 100.0 * cost / run);
  benchmark::Shutdown();
  return 0;
}
