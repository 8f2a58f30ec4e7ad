// `errand eval run`: carries out every command of a corpus on the simulated robot, each in a
// fresh simulation that a referee (src/referee) set up from the frames the command was meant
// to have, in a home that differs from the robot's map, and judges the outcome against the
// ground truth and the robot's own record (docs/evaluation.md).
//
//   errand eval run --corpus /work/shared/gpsr/dev.jsonl
//   errand eval run --corpus commands.jsonl --faults rough --json
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "errand/common/corpus.hpp"
#include "errand/common/progress.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/referee/corpus.hpp"
#include "errand/report/report.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world_folder.hpp"
#include "simulation_run.hpp"

namespace {

using Json = nlohmann::ordered_json;

struct EvalOptions {
  std::string corpus;
  std::string world;
  std::string faults = "none";
  std::uint64_t seed = 1;
  bool json = false;
  bool details = false;
  bool from_expected = false;
  bool trace = false;
  bool scramble = true;
  bool oracle = true;
  std::string config;
  double min_rate = 0.0;
  std::size_t limit = 0;
  bool quiet = false;
  std::string report;  // HTML report file
};

EvalOptions& options() {
  static EvalOptions shared;
  return shared;
}

using errand::referee::CorpusTally;
using errand::referee::LineOutcome;
using errand::referee::percentile;

// The corpus's lines through errand::referee::CorpusEvaluator, on the world, planner config and
// faults the options name.
class Evaluation {
 public:
  explicit Evaluation(const EvalOptions& o)
      : folder_(o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world)),
        loaded_(errand::world::load_world(folder_)) {
    if (!o.from_expected) {
      parser_ = std::make_unique<errand::language::Parser>(
          errand::language::vocabulary_for_world(folder_),
          errand::language::load_language_file(errand::language::default_language_file()));
    }
    errand::referee::Bench bench;
    bench.map = &loaded_.world;
    bench.knowledge = loaded_.knowledge;
    bench.sim = errand::sim::default_sim_options(o.faults);
    bench.planner = errand::app::planner_config_from(o.config);
    bench.scramble = o.scramble;
    bench.oracle = o.oracle;
    if (o.trace) {
      bench.sink = [](const errand::planner::PlannerEvent& event) {
        spdlog::info("{}", errand::planner::to_text_line(event));
      };
    }
    evaluator_ = std::make_unique<errand::referee::CorpusEvaluator>(std::move(bench), parser_.get(), settings_of(o));
  }

  static errand::referee::CorpusSettings settings_of(const EvalOptions& o) {
    errand::referee::CorpusSettings settings;
    settings.faults = o.faults;
    settings.seed = o.seed;
    settings.from_expected = o.from_expected;
    settings.details = o.details;
    return settings;
  }

  LineOutcome evaluate(const errand::CorpusLine& line, bool trace) {
    if (trace) spdlog::info("== {}", line.string("id", "line-" + std::to_string(line.number)));
    return evaluator_->evaluate(line);
  }

 private:
  std::filesystem::path folder_;
  errand::world::LoadedWorld loaded_;
  std::unique_ptr<errand::language::Parser> parser_;
  std::unique_ptr<errand::referee::CorpusEvaluator> evaluator_;
};

int summarise(const EvalOptions& o, const std::vector<LineOutcome>& outcomes, const CorpusTally& tally,
              double seconds, errand::report::RunRecorder& report) {
  Json summary = tally.summary(Evaluation::settings_of(o), o.scramble, seconds);
  report.add(summary);
  report.write();
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%-24s %6s %6s %7s %8s %8s %10s\n", "command type", "ok", "total", "rate", "p50 s", "p95 s", "oracle p50");
    auto row = [&](const std::string& name, const CorpusTally::Figures& figures) {
      // Without --oracle there is no oracle time to show.
      std::string oracle = figures.oracle_times.empty() ? "-" : fmt::format("{:.1f}", percentile(figures.oracle_times, 0.5));
      std::printf("%-24s %6zu %6zu %6.1f%% %8.1f %8.1f %10s\n", name.c_str(), figures.ok, figures.total,
                  figures.total ? 100.0 * static_cast<double>(figures.ok) / static_cast<double>(figures.total) : 0.0,
                  percentile(figures.times, 0.5), percentile(figures.times, 0.95), oracle.c_str());
    };
    for (const auto& [type, figures] : tally.by_type()) row(type, figures);
    row("all", tally.all());
    const std::size_t trivial = tally.trivial();
    std::printf("\njudged from %s; faults %s; %s world%s\n", tally.judged_from().c_str(), o.faults.c_str(),
                o.scramble ? "scrambled" : "unscrambled", trivial ? (", " + std::to_string(trivial) + " trivial left out").c_str() : "");
    if (!tally.causes().empty()) {
      std::vector<std::pair<std::size_t, std::string>> ranked;
      for (const auto& [cause, count] : tally.causes()) ranked.emplace_back(count, cause);
      std::sort(ranked.rbegin(), ranked.rend());
      std::printf("\nCauses of failure:\n");
      for (const auto& [count, cause] : ranked) std::printf("  %5zu  %s\n", count, cause.c_str());
    }
    std::size_t shown = 0;
    for (const auto& outcome : outcomes) {
      if (outcome.ok || outcome.trivial || shown >= 20) continue;
      if (shown++ == 0) std::printf("\nFailures (first 20):\n");
      std::printf("  %s: [%s] %s\n", outcome.id.c_str(), outcome.cause.c_str(), outcome.reason.c_str());
    }
    spdlog::info("{} commands in {:.1f} s", outcomes.size(), seconds);
  }
  return tally.rate() + 1e-12 >= o.min_rate ? 0 : 1;
}

int run_eval(const EvalOptions& o) {
  // Every line is checked before the world is loaded or a command runs (errand/common/corpus.hpp).
  auto shape = errand::referee::CorpusEvaluator::line_shape();
  shape.limit = o.limit;
  const auto corpus = errand::read_corpus(o.corpus, shape);
  Evaluation evaluation(o);
  std::vector<LineOutcome> outcomes;
  CorpusTally tally;
  auto started = std::chrono::steady_clock::now();
  errand::Progress progress("eval run", corpus.lines.size(), o.quiet || o.trace);
  errand::report::RunRecorder report(o.report, o.corpus);
  for (const auto& line : corpus.lines) {
    auto outcome = evaluation.evaluate(line, o.trace);
    // Every command gets its line in --json and in the report, whatever became of it.
    if (o.json || report.enabled()) {
      auto out = outcome.record();
      if (o.json) {
        std::printf("%s\n", out.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
        std::fflush(stdout);
      }
      report.add(out);
    }
    progress.step(outcome.ok);
    tally.add(outcome);
    outcome.extra = Json();
    outcomes.push_back(std::move(outcome));
  }
  progress.finish();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summarise(o, outcomes, tally, seconds, report);
}

void setup(CLI::App& root, int& exit_code) {
  auto& o = options();
  auto& group = errand::app::eval_group(root);
  auto* command = group.add_subcommand("run", "Carry out every command of a corpus on the simulated robot and referee the outcome");
  command->add_option("--corpus", o.corpus, "JSON lines with id, text and optionally expected frames")->required();
  command->add_option("--world", o.world, "World folder (default: data/worlds/incheon2026)");
  command->add_option("--faults", o.faults, "none, default, rough, or a fault file")->default_val("none");
  command->add_option("--seed", o.seed, "Seed of the referee's and the simulation's chance");
  command->add_flag("--json", o.json, "One JSON line per command, then a summary line");
  command->add_flag("--details", o.details, "With --json: each line also carries the plan, the event log and what was said");
  command->add_flag("--trace", o.trace, "Print each command's event log (plan, steps, decisions) to stderr");
  command->add_flag("--from-expected", o.from_expected, "Act on each line's expected frames instead of parsing its text");
  command->add_flag("--scramble,!--no-scramble", o.scramble,
                    "Move what the command does not name, so the world differs from the map (default on)");
  command->add_flag("--oracle,!--no-oracle", o.oracle,
                    "Also run each command with the truth as the robot's map, for the time it would take (default on)");
  command->add_option("--config", o.config, "Planner config file (default: data/config/planner.yaml)");
  command->add_option("--min-rate", o.min_rate, "Exit 1 when fewer than this share of commands succeed (0..1)")
      ->check(CLI::Range(0.0, 1.0));
  command->add_option("--limit", o.limit, "Only the first N commands");
  command->add_flag("--quiet", o.quiet, "No progress on standard error");
  command->add_option("--report", o.report, "Also write an HTML report (one self-contained file) of the run");
  command->callback([&exit_code] { exit_code = run_eval(options()); });
}

}  // namespace

ERRAND_COMMAND(eval_run, setup);
