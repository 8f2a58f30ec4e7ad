// `errand eval run`: carries out every command of a corpus on the simulated robot, each in a
// fresh simulation that a referee (src/referee) set up from the frames the command was meant
// to have, in a home that differs from the robot's map, and judges the outcome against the
// ground truth and the robot's own record (docs/evaluation.md).
//
//   errand eval run --corpus /work/shared/gpsr/dev.jsonl
//   errand eval run --corpus commands.jsonl --faults rough --json
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "simulation_run.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/common/text.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/frame_json.hpp"
#include "errand/referee/evaluation.hpp"
#include "errand/report/report.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using errand::language::Frame;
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

struct CommandOutcome {
  std::string id;
  std::string type;
  std::string text;
  bool ok = false;
  bool trivial = false;
  std::string reason;
  std::string cause;
  std::string judged_from;
  double sim_time = -1.0;
  double oracle_time = -1.0;
  Json line;  // the whole --json line
};

// The frames a line was meant to have, and the robot's understanding of its text.
struct Understanding {
  std::vector<Frame> meant;
  std::vector<Frame> acted_on;
  std::string judged_from;  // "expected" or "parse"
};

class Evaluation {
 public:
  explicit Evaluation(const EvalOptions& o)
      : o_(o),
        folder_(o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world)),
        loaded_(errand::world::load_world(folder_)),
        sim_options_(errand::sim::default_sim_options(o.faults)),
        planner_config_(errand::app::planner_config_from(o.config)) {
    if (!o.from_expected) {
      parser_ = std::make_unique<errand::language::Parser>(
          errand::language::vocabulary_for_world(folder_),
          errand::language::load_language_file(errand::language::default_language_file()));
    }
  }

  CommandOutcome evaluate(const std::string& line, std::size_t line_number) {
    CommandOutcome outcome;
    outcome.id = "line-" + std::to_string(line_number);
    nlohmann::json entry;
    try {
      entry = nlohmann::json::parse(line);
      if (!entry.is_object()) throw std::invalid_argument("a line must be a JSON object");
    } catch (const std::exception& error) {
      return failed(std::move(outcome), "malformed", o_.corpus + ":" + std::to_string(line_number) + ": not a JSON object: " + error.what());
    }
    outcome.id = entry.contains("id") && entry["id"].is_string() ? entry["id"].get<std::string>() : outcome.id;
    outcome.type = entry.contains("type") && entry["type"].is_string() ? entry["type"].get<std::string>() : "";
    outcome.text = entry.contains("text") && entry["text"].is_string() ? entry["text"].get<std::string>() : "";
    Understanding understanding;
    try {
      if (entry.contains("expected")) understanding.meant = errand::planner::frames_from_json(entry["expected"]);
    } catch (const std::exception& error) {
      return failed(std::move(outcome), "setup", "line " + std::to_string(line_number) + ": bad expected frames: " + error.what());
    }
    understanding.judged_from = entry.contains("expected") ? "expected" : "parse";
    outcome.judged_from = understanding.judged_from;
    // "ok": false: the robot must ask back ("cook dinner", "bring it to me" out of the blue). A
    // refusal is the right outcome; carrying anything out is acting on a guess.
    if (entry.contains("ok") && entry["ok"].is_boolean() && !entry["ok"].get<bool>()) {
      if (outcome.type.empty()) outcome.type = "refusal";
      if (o_.from_expected) return failed(std::move(outcome), "setup", "a line to be refused has no frames to act on");
      auto parsed = parser_->parse(outcome.text);
      outcome.line["parse"] = errand::language::to_json(parsed)["steps"];
      if (parsed.ok) return failed(std::move(outcome), "misunderstood: steps", "acted on a request it should have asked back about");
      outcome.ok = true;
      outcome.reason = "asked back, as it should: " + parsed.error;
      return outcome;
    }
    if (o_.from_expected) {
      if (!entry.contains("expected")) return failed(std::move(outcome), "setup", "no 'expected' frames");
      understanding.acted_on = understanding.meant;
    } else {
      auto parsed = parser_->parse(outcome.text);
      outcome.line["parse"] = errand::language::to_json(parsed)["steps"];
      if (!parsed.ok) return failed(std::move(outcome), "not_understood", "not understood: " + parsed.error);
      understanding.acted_on = parsed.steps;
      if (!entry.contains("expected")) understanding.meant = parsed.steps;
    }
    if (outcome.type.empty()) outcome.type = understanding.meant.empty() ? "empty" : understanding.meant.front().task;
    return run(std::move(outcome), understanding, line_number);
  }

 private:
  CommandOutcome failed(CommandOutcome outcome, std::string cause, std::string reason) {
    if (outcome.type.empty()) outcome.type = cause == "not_understood" ? "unparsed" : cause;
    outcome.cause = std::move(cause);
    outcome.reason = std::move(reason);
    return outcome;
  }

  CommandOutcome run(CommandOutcome outcome, const Understanding& understanding, std::size_t line_number) {
    errand::referee::Bench bench;
    bench.map = &loaded_.world;
    bench.knowledge = loaded_.knowledge;
    bench.sim = sim_options_;
    bench.planner = planner_config_;
    bench.scramble = o_.scramble;
    bench.oracle = o_.oracle;
    events_.clear();
    if (o_.trace) std::fprintf(stderr, "== %s\n", outcome.id.c_str());
    if (o_.trace || o_.details) {
      // Why a command failed is in its event log: the same lines `errand run` prints.
      bench.sink = [this](const errand::planner::PlannerEvent& event) {
        auto text = errand::planner::to_text_line(event);
        if (o_.trace) std::fprintf(stderr, "%s\n", text.c_str());
        if (o_.details) events_.push_back(std::move(text));
      };
    }
    auto refereed = errand::referee::referee_command(bench, understanding.meant, understanding.acted_on,
                                                     o_.seed * 1000003 + line_number);
    const auto& scenario = refereed.scenario;
    if (!scenario.problem.empty()) return failed(std::move(outcome), "setup", "referee could not set the world up: " + scenario.problem);
    if (scenario.trivial) {
      outcome.trivial = true;
      return failed(std::move(outcome), "trivial", "trivial: " + scenario.trivial_because);
    }
    const auto& verdict = *refereed.verdict;
    outcome.sim_time = refereed.result->sim_time;
    outcome.oracle_time = refereed.oracle_time;
    outcome.ok = verdict.solved;
    outcome.reason = verdict.reason;
    outcome.cause = verdict.cause;
    describe_run(outcome, verdict, *refereed.result);
    return outcome;
  }

  void describe_run(CommandOutcome& outcome, const errand::referee::Verdict& verdict,
                    const errand::app::SimulationResult& result) {
    std::size_t done = 0, total = 0;
    for (const auto& frame : verdict.frames) {
      total += frame.checked ? 1 : 0;
      done += frame.checked && frame.done ? 1 : 0;
    }
    outcome.line["checks_passed"] = verdict.checks_passed;
    outcome.line["frames_done"] = done;
    outcome.line["frames_total"] = total;
    outcome.line["checks"] = errand::referee::checks_json(verdict);
    outcome.line["faults"] = verdict.faults;
    if (o_.details) {
      Json plan = Json::array();
      for (const auto& step : result.report.steps) {
        plan.push_back(step.info.type + (step.info.location.empty() ? "" : " " + step.info.location) +
                       (step.info.object.empty() ? "" : " " + step.info.object) + " [" + errand::planner::to_string(step.outcome) + "]");
      }
      outcome.line["plan"] = plan;
      outcome.line["events"] = events_;
      Json said = Json::array();
      for (const auto& line : result.speech) said.push_back({{"time", line.time}, {"text", line.text}, {"to", line.addressee}});
      outcome.line["speech"] = said;
    }
  }

  const EvalOptions& o_;
  std::filesystem::path folder_;
  errand::world::LoadedWorld loaded_;
  errand::sim::SimOptions sim_options_;
  errand::planner::PlannerConfig planner_config_;
  std::unique_ptr<errand::language::Parser> parser_;
  std::vector<std::string> events_;
};

double percentile(std::vector<double> values, double share) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  auto index = static_cast<std::size_t>(share * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

Json line_json(const CommandOutcome& outcome) {
  Json out = {{"id", outcome.id}, {"type", outcome.type}, {"text", outcome.text}, {"ok", outcome.ok},
              {"reason", outcome.reason}, {"cause", outcome.cause}, {"judged_from", outcome.judged_from},
              {"trivial", outcome.trivial}};
  out["sim_time"] = outcome.sim_time >= 0.0 ? Json(outcome.sim_time) : Json(nullptr);
  out["oracle_time"] = outcome.oracle_time >= 0.0 ? Json(outcome.oracle_time) : Json(nullptr);
  for (const auto& [key, value] : outcome.line.items()) out[key] = value;
  return out;
}

struct TypeFigures {
  std::size_t ok = 0, total = 0;
  std::vector<double> times, oracle_times;
};

int summarise(const EvalOptions& o, const std::vector<CommandOutcome>& outcomes, double seconds,
              errand::report::RunRecorder& report) {
  std::map<std::string, TypeFigures> by_type;
  std::map<std::string, std::size_t> causes;
  std::size_t ok = 0, counted = 0, trivial = 0, from_parse = 0;
  TypeFigures all;
  for (const auto& outcome : outcomes) {
    if (outcome.judged_from == "parse") ++from_parse;
    if (outcome.trivial) {
      ++trivial;
      continue;
    }
    auto& type = by_type[outcome.type];
    for (auto* figures : {&type, &all}) {
      figures->total += 1;
      figures->ok += outcome.ok ? 1 : 0;
      if (outcome.sim_time >= 0.0) figures->times.push_back(outcome.sim_time);
      if (outcome.oracle_time >= 0.0) figures->oracle_times.push_back(outcome.oracle_time);
    }
    ++counted;
    ok += outcome.ok ? 1 : 0;
    if (!outcome.ok) {
      // The cause without its detail: "fault: grasp_failed" stays, "planner: not_found" stays.
      ++causes[outcome.cause.empty() ? "unknown" : outcome.cause];
    }
  }
  double rate = counted == 0 ? 0.0 : static_cast<double>(ok) / static_cast<double>(counted);
  std::string judged_from = from_parse == 0 ? "expected" : from_parse == outcomes.size() ? "parse" : "expected and parse";
  auto times_of = [](const TypeFigures& figures) {
    return Json{{"p50", percentile(figures.times, 0.5)}, {"p95", percentile(figures.times, 0.95)},
                {"oracle_p50", percentile(figures.oracle_times, 0.5)}, {"oracle_p95", percentile(figures.oracle_times, 0.95)}};
  };
  Json types = Json::object();
  for (const auto& [type, figures] : by_type) {
    types[type] = {{"ok", figures.ok}, {"total", figures.total}};
    const Json times = times_of(figures);
    for (const auto& [key, value] : times.items()) types[type][key] = value;
  }
  Json summary = {{"summary", true}, {"total", counted}, {"ok", ok}, {"rate", rate}, {"trivial", trivial},
                  {"judged_from", judged_from}, {"faults", o.faults}, {"scramble", o.scramble}, {"seconds", seconds},
                  {"time", times_of(all)}, {"by_type", types}, {"causes", causes}};
  report.add(summary);
  report.write();
  if (o.json) {
    std::printf("%s\n", summary.dump().c_str());
  } else {
    std::printf("%-24s %6s %6s %7s %8s %8s %10s\n", "command type", "ok", "total", "rate", "p50 s", "p95 s", "oracle p50");
    auto row = [&](const std::string& name, const TypeFigures& figures) {
      // Without --oracle there is no oracle time to show.
      std::string oracle = figures.oracle_times.empty() ? "-" : fmt::format("{:.1f}", percentile(figures.oracle_times, 0.5));
      std::printf("%-24s %6zu %6zu %6.1f%% %8.1f %8.1f %10s\n", name.c_str(), figures.ok, figures.total,
                  figures.total ? 100.0 * static_cast<double>(figures.ok) / static_cast<double>(figures.total) : 0.0,
                  percentile(figures.times, 0.5), percentile(figures.times, 0.95), oracle.c_str());
    };
    for (const auto& [type, figures] : by_type) row(type, figures);
    row("all", all);
    std::printf("\njudged from %s; faults %s; %s world%s\n", judged_from.c_str(), o.faults.c_str(),
                o.scramble ? "scrambled" : "unscrambled", trivial ? (", " + std::to_string(trivial) + " trivial left out").c_str() : "");
    if (!causes.empty()) {
      std::vector<std::pair<std::size_t, std::string>> ranked;
      for (const auto& [cause, count] : causes) ranked.emplace_back(count, cause);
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
    std::fprintf(stderr, "%zu commands in %.1f s\n", outcomes.size(), seconds);
  }
  return rate + 1e-12 >= o.min_rate ? 0 : 1;
}

int run_eval(const EvalOptions& o) {
  Evaluation evaluation(o);
  std::ifstream in(o.corpus, std::ios::binary);
  if (!in) throw errand::LoadError({o.corpus, 0, 0}, "cannot read the corpus");
  std::vector<CommandOutcome> outcomes;
  std::string line;
  std::size_t line_number = 0;
  auto started = std::chrono::steady_clock::now();
  auto lines = errand::count_lines(o.corpus);
  errand::Progress progress("eval run", o.limit > 0 ? std::min(o.limit, lines) : lines, o.quiet || o.trace);
  errand::report::RunRecorder report(o.report, o.corpus);
  while (std::getline(in, line)) {
    ++line_number;
    if (errand::trim(line).empty()) continue;
    if (o.limit > 0 && outcomes.size() >= o.limit) break;
    auto outcome = evaluation.evaluate(line, line_number);
    // Every command gets its line in --json and in the report, whatever became of it.
    if (o.json || report.enabled()) {
      auto out = line_json(outcome);
      if (o.json) {
        std::printf("%s\n", out.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
        std::fflush(stdout);
      }
      report.add(out);
    }
    progress.step(outcome.ok);
    outcome.line = Json();
    outcomes.push_back(std::move(outcome));
  }
  progress.finish();
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return summarise(o, outcomes, seconds, report);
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
