// `errand eval gpsr`: the RoboCup@Home 2026 GPSR test on the simulated robot, scored with the
// rulebook's sheet (docs/gpsr-test.md).
//
//   errand eval gpsr --corpus data/corpora/gpsr-incheon2026-dev-rephrased.jsonl --tests 100 --faults default
//   errand eval gpsr --corpus ... --spoken --voice en-us --noise -45 --json
//   errand eval gpsr --world my_lab --generate --tests 20
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/common/random.hpp"
#include "errand/frames/json.hpp"
#include "errand/gpsr/gpsr_test.hpp"
#include "errand/gpsr/referee_judge.hpp"
#include "errand/language/generator.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/events.hpp"
#include "errand/report/report.hpp"
#include "errand/voice/audio.hpp"
#include "errand/voice/listener.hpp"
#include "errand/voice/synthesizer.hpp"
#include "errand/world/world_folder.hpp"
#include "simulation_run.hpp"

namespace {

using Json = nlohmann::ordered_json;
using errand::gpsr::GpsrCommand;

struct GpsrEvalOptions {
  std::string world;
  std::string corpus;
  std::size_t tests = 10;
  std::uint64_t seed = 1;
  std::string faults = "none";
  bool spoken = false;
  std::string voice = "en-us";
  double noise = 0.0;
  bool noisy = false;
  bool json = false;
  bool generate = false;
  std::string instruction_point;
  bool one_by_one = false;
  bool no_interleave = false;
  bool compare = false;
  bool no_scramble = false;
  bool custom_operator = false;
  std::string config;
  bool quiet = false;
  bool trace = false;
  std::string report;  // HTML report file
};

GpsrEvalOptions& options() {
  static GpsrEvalOptions o;
  return o;
}

// Each command spoken by espeak-ng (with a noise floor when asked) and heard by the voice front
// end, as `errand eval listen` does.
class SpokenFrontEnd final : public errand::gpsr::FrontEnd {
 public:
  SpokenFrontEnd(const std::filesystem::path& world, const GpsrEvalOptions& o)
      : listener_(errand::language::vocabulary_for_world(world),
                  errand::language::load_language_file(errand::language::default_language_file()),
                  listener_options()),
        noise_(o.noisy ? std::optional<double>(o.noise) : std::nullopt) {
    settings_.voice = o.voice;
  }
  errand::gpsr::Attempt hear(const std::string& text, std::uint64_t seed) override {
    auto audio = synthesizer_.synthesize(text, settings_);
    if (noise_) audio = errand::voice::add_noise(audio, *noise_, seed);
    auto understanding = listener_.listen(audio);
    errand::gpsr::Attempt attempt;
    attempt.parse = understanding.parse;
    using Reason = errand::voice::AskBack::Reason;
    attempt.confirm = understanding.ask_back.reason == Reason::unsure_name;
    attempt.ask_back = understanding.ask_back.needed() && !attempt.confirm;
    attempt.heard = understanding.hearing.text;
    return attempt;
  }
  [[nodiscard]] bool bypasses_speech() const override { return false; }

 private:
  static errand::voice::ListenerOptions listener_options() {
    errand::voice::ListenerOptions o;
    o.rewordings = errand::data_dir() / "corpora" / "rewordings.jsonl";
    return o;
  }
  errand::voice::Synthesizer synthesizer_;
  errand::voice::Listener listener_;
  errand::voice::VoiceSettings settings_;
  std::optional<double> noise_;
};

// The generator's commands for the world as a corpus (no rephrasings: the robot gets the
// generator's wording only).
std::vector<GpsrCommand> generated_corpus(const std::filesystem::path& world, std::size_t count,
                                          std::uint64_t seed) {
  errand::language::CommandGenerator generator(
      errand::language::vocabulary_for_world(world),
      errand::language::load_language_file(errand::language::default_language_file()),
      errand::language::load_shape_meanings(errand::language::default_shape_meanings_file()));
  std::vector<GpsrCommand> corpus;
  for (std::size_t i = 0; i < count; ++i) {
    auto generated = generator.generate(seed, i);
    GpsrCommand command;
    command.id = generated.id;
    command.type = generated.type;
    command.text = generated.text;
    command.expected = errand::frames::frames_from_json(nlohmann::json::parse(generated.expected.dump()));
    corpus.push_back(std::move(command));
  }
  return corpus;
}

// Three different commands for each test, the same for the same seed.
std::vector<const GpsrCommand*> draw(const std::vector<GpsrCommand>& corpus, std::uint64_t seed,
                                     std::size_t test) {
  errand::Random random(errand::stable_hash("gpsr:" + std::to_string(seed) + ":" + std::to_string(test)));
  std::vector<const GpsrCommand*> drawn;
  std::set<std::size_t> taken;
  while (drawn.size() < 3) {
    auto i = random.below(corpus.size());
    if (taken.insert(i).second) drawn.push_back(&corpus[i]);
  }
  return drawn;
}

double percentile(std::vector<int> scores, double share) {
  if (scores.empty()) return 0.0;
  std::sort(scores.begin(), scores.end());
  auto at = static_cast<std::size_t>(std::floor(share * static_cast<double>(scores.size() - 1)));
  return scores[at];
}

int run() {
  const auto& o = options();
  auto folder = o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world);
  auto loaded = errand::world::load_world(folder);
  std::vector<GpsrCommand> corpus;
  if (o.generate) {
    corpus = generated_corpus(folder, std::max<std::size_t>(30, o.tests * 3), o.seed);
  } else {
    if (o.corpus.empty()) throw std::invalid_argument("--corpus FILE or --generate is needed");
    corpus = errand::gpsr::load_gpsr_corpus(o.corpus);
  }

  errand::gpsr::GpsrOptions test_options;
  test_options.delivery =
      o.one_by_one ? errand::gpsr::Delivery::one_by_one : errand::gpsr::Delivery::consecutive;
  test_options.interleave = !o.no_interleave;
  test_options.instruction_point = o.instruction_point;
  test_options.sim = errand::sim::default_sim_options(o.faults);
  test_options.planner = errand::app::planner_config_from(o.config);
  test_options.custom_operator = o.custom_operator;
  test_options.measure_one_by_one = o.compare;
  if (o.trace) {
    test_options.sink = [](const errand::planner::PlannerEvent& event) {
      spdlog::info("{}", errand::planner::to_text_line(event));
    };
  }
  if (!o.instruction_point.empty() && !loaded.world.find(o.instruction_point))
    throw std::invalid_argument("unknown instruction point '" + o.instruction_point + "' in " +
                                folder.string());

  std::unique_ptr<errand::gpsr::Judge> judge;
  errand::referee::RefereeOptions referee_options;
  referee_options.scramble = !o.no_scramble;
  referee_options.reach = test_options.sim.config.reach;
  referee_options.sim = test_options.sim.config;
  judge = std::make_unique<errand::gpsr::RefereeJudge>(loaded.world, referee_options);

  std::unique_ptr<errand::language::Parser> parser;
  std::unique_ptr<errand::gpsr::FrontEnd> front_end;
  if (o.spoken) {
    front_end = std::make_unique<SpokenFrontEnd>(folder, o);
  } else {
    parser = std::make_unique<errand::language::Parser>(
        errand::language::vocabulary_for_world(folder),
        errand::language::load_language_file(errand::language::default_language_file()));
    front_end = std::make_unique<errand::gpsr::TextFrontEnd>(*parser);
  }

  errand::Progress progress("eval gpsr", o.tests, o.quiet || o.trace);
  errand::report::RunRecorder report(o.report, o.generate ? "generated for " + folder.string() : o.corpus);
  std::vector<int> scores;
  long long score_total = 0;
  double cpu_total = 0.0, ratio_total = 0.0, max_possible = 0.0;
  std::size_t ratios = 0, out_of_time = 0, bonus = 0, bonus_longer = 0;
  for (std::size_t t = 0; t < o.tests; ++t) {
    auto commands = draw(corpus, o.seed, t);
    if (o.trace) spdlog::info("== test {}", t + 1);
    std::clock_t cpu_start = std::clock();
    auto result = errand::gpsr::run_gpsr_test(loaded.world, loaded.knowledge, commands, *front_end, *judge,
                                              test_options, o.seed * 1000 + t);
    double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    cpu_total += cpu;
    scores.push_back(result.sheet.total);
    score_total += result.sheet.total;
    max_possible = result.sheet.max_possible;
    out_of_time += result.time_ran_out ? 1 : 0;
    if (result.one_by_one_time > 0) {
      ratio_total += result.run_time / result.one_by_one_time;
      ++ratios;
    }
    if (result.sheet.items.back().item == "interleave" && result.sheet.items.back().points > 0) {
      ++bonus;
      bonus_longer += result.run_time >= result.one_by_one_time ? 1 : 0;
    }
    if (o.json || report.enabled()) {
      auto line = errand::gpsr::to_json(result);
      line["test"] = t + 1;
      line["cpu_seconds"] = cpu;
      if (o.json) std::printf("%s\n", line.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
      report.add(line);
    }
    if (!o.json) {
      // The table goes to standard output; the progress line on standard error is redrawn after it.
      std::printf("%s\n", errand::gpsr::to_table(result, t + 1).c_str());
    }
    std::fflush(stdout);
    progress.set_figure(fmt::format("mean {:.0f}", static_cast<double>(score_total) / static_cast<double>(scores.size())));
    progress.step();
  }
  progress.finish();
  double mean = 0.0;
  for (int s : scores) mean += s;
  mean = scores.empty() ? 0.0 : mean / static_cast<double>(scores.size());
  double p10 = percentile(scores, 0.1);
  double worst = scores.empty() ? 0.0 : *std::min_element(scores.begin(), scores.end());
  {
    Json summary = {
        {"summary", true},
        {"tests", scores.size()},
        {"mean", mean},
        {"p10", p10},
        {"worst", worst},
        {"max_possible", max_possible},
        {"spoken", o.spoken},
        {"faults", o.faults},
        {"delivery", o.one_by_one ? "one_by_one" : "consecutive"},
        {"bonus_claimed", bonus},
        {"bonus_but_not_faster", bonus_longer},
        {"time_ratio_to_one_by_one",
         ratios ? Json(ratio_total / static_cast<double>(ratios)) : Json(nullptr)},
        {"out_of_time", out_of_time},
        {"cpu_seconds_per_test", scores.empty() ? 0.0 : cpu_total / static_cast<double>(scores.size())}};
    report.add(summary);
    report.write();
    if (o.json) std::printf("%s\n", summary.dump().c_str());
  }
  if (!o.json) {
    std::printf(
        "%zu tests: mean %.0f, p10 %.0f, worst %.0f of %.0f; %zu ran out of time; %zu claimed the "
        "interleaving bonus",
        scores.size(), mean, p10, worst, max_possible, out_of_time, bonus);
    if (ratios > 0)
      std::printf("; run time %.0f%% of one by one", 100.0 * ratio_total / static_cast<double>(ratios));
    std::printf("; %.2f s CPU per test\n",
                scores.empty() ? 0.0 : cpu_total / static_cast<double>(scores.size()));
  }
  return 0;
}

void setup(CLI::App& root, int& exit_code) {
  auto& o = options();
  auto& group = errand::app::eval_group(root);
  auto* command = group.add_subcommand(
      "gpsr", "Run RoboCup@Home GPSR tests (three commands each) on the simulated robot and score them");
  command->add_option("--world", o.world, "World folder (default: data/worlds/incheon2026)");
  command->add_option("--corpus", o.corpus,
                      "JSON lines with text, expected frames and optionally rephrasings");
  command->add_flag("--generate", o.generate, "Draw the tests from errand generate's commands for the world");
  command->add_option("--tests", o.tests, "Number of tests (default 10)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{100000}));
  command->add_option("--seed", o.seed, "Seed of the draw, the referee and the simulation");
  command->add_option("--faults", o.faults, "none, default, or a fault file")->default_val("none");
  command->add_flag("--spoken", o.spoken,
                    "Speak each command (espeak-ng) and hear it with the voice front end");
  command->add_option("--voice", o.voice, "espeak-ng voice with --spoken (default en-us)");
  command->add_option("--noise", o.noise, "White noise floor in dBFS with --spoken, e.g. -45")
      ->each([&](const std::string&) { options().noisy = true; });
  command->add_option("--instruction-point", o.instruction_point,
                      "Room or location (default: the referee picks one per test)");
  command->add_flag("--one-by-one", o.one_by_one,
                    "Ask for the commands one by one, returning to the operator after each");
  command->add_flag("--no-interleave", o.no_interleave, "Run consecutive commands in the order given");
  command->add_flag("--compare", o.compare, "Also measure every test's commands one by one (time saved)");
  command->add_flag("--no-scramble", o.no_scramble, "Leave the rest of the home as the map has it");
  command->add_flag("--custom-operator", o.custom_operator, "Score as given by the team's own operator");
  command->add_option("--config", o.config, "Planner config file (default: data/config/planner.yaml)");
  command->add_flag("--json", o.json, "One JSON line per test, then a summary line");
  command->add_flag("--quiet", o.quiet, "No progress on standard error");
  command->add_flag("--trace", o.trace, "Print each test's event log (plan, steps, decisions) to stderr");
  command->add_option("--report", o.report, "Also write an HTML report (one self-contained file) of the tests");
  command->callback([&exit_code] {
    try {
      exit_code = run();
    } catch (const errand::LoadError& e) {
      spdlog::error("error: {}", e.what());
      exit_code = 2;
    } catch (const std::invalid_argument& e) {
      spdlog::error("error: {}", e.what());
      exit_code = 2;
    } catch (const std::runtime_error& e) {
      spdlog::error("error: {}", e.what());
      exit_code = 2;
    }
  });
}

}  // namespace

ERRAND_COMMAND(eval_gpsr, setup);
