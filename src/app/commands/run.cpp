// `errand run`: parse a command, plan it against the robot's map, carry it out on the simulated
// robot and report (docs/planner.md).
//
//   errand run "bring me a drink from the kitchen"
//   errand run --world data/worlds/incheon2026 --faults default --seed 3 "Follow Morgan from the tv stand to the kitchen"
//   errand run --interrupt continue@40 "follow me"
//   errand run --json "Take a plate from the tv stand and deliver it to Robin in the bedroom"
//   errand run --speak-to said.wav --voice en-gb "tell me the time"   (docs/speech.md)
//
// The planner and the simulated robot meet only here (and in `errand eval run`): the planner
// talks task messages through the in-process transport, never to the simulator itself.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "simulation_run.hpp"
#include "speech_options.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/text.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/planner/world_map_view.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/tasks/runner.hpp"
#include "errand/transport/in_process.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::app {

// "stop@12.5" / "continue@40" -> (time, interrupt); throws CLI::ValidationError otherwise.
std::pair<double, planner::Interrupt> parse_interrupt(const std::string& word) {
  auto at = word.find('@');
  if (at == std::string::npos) throw CLI::ValidationError("--interrupt", "expected stop@SECONDS or continue@SECONDS, got '" + word + "'");
  auto kind = to_lower(word.substr(0, at));
  double time = 0.0;
  try {
    std::size_t used = 0;
    time = std::stod(word.substr(at + 1), &used);
    if (used != word.size() - at - 1 || time < 0) throw std::invalid_argument("time");
  } catch (const std::exception&) {
    throw CLI::ValidationError("--interrupt", "'" + word + "': the time must be a number of seconds");
  }
  if (kind == "stop") return {time, planner::Interrupt::stop};
  if (kind == "continue") return {time, planner::Interrupt::continue_task};
  throw CLI::ValidationError("--interrupt", "'" + word + "': expected stop or continue before '@'");
}

std::filesystem::path default_world_folder() { return data_dir() / "worlds" / "incheon2026"; }

planner::PlannerConfig planner_config_from(const std::string& file) {
  return file.empty() ? planner::default_planner_config() : planner::load_planner_config(file);
}

}  // namespace errand::app

namespace {

using errand::app::SimulationRequest;
using Json = nlohmann::ordered_json;

struct RunOptions {
  std::string world;
  std::uint64_t seed = 1;
  std::string faults = "none";
  double speed = 0.0;
  bool json = false;
  std::vector<std::string> interrupts;
  std::string config;
  double time_limit = 1800.0;
  std::string command;
  std::vector<std::string> heard;
  errand::app::SpeechOptions speech;  // docs/speech.md
};

RunOptions& options() {
  static RunOptions shared;
  return shared;
}

int run_command(const RunOptions& o) {
  auto speaker = errand::app::make_speaker(o.speech);
  auto folder = o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world);
  auto loaded = errand::world::load_world(folder);
  errand::language::Parser parser(errand::language::vocabulary_for_world(folder),
                                  errand::language::load_language_file(errand::language::default_language_file()));
  auto parsed = parser.parse(o.command);
  std::vector<std::pair<double, errand::planner::Interrupt>> interrupts;
  for (const auto& word : o.interrupts) interrupts.push_back(errand::app::parse_interrupt(word));
  std::stable_sort(interrupts.begin(), interrupts.end(), [](auto& a, auto& b) { return a.first < b.first; });

  if (!parsed.ok) {
    if (o.json) {
      Json line = {{"event", "not_understood"}, {"text", o.command}, {"error", parsed.error}};
      if (!parsed.question.empty()) line["question"] = parsed.question;
      std::printf("%s\n", line.dump().c_str());
    } else {
      std::printf("I did not understand: %s\n", parsed.error.c_str());
      if (!parsed.question.empty()) std::printf("%s\n", parsed.question.c_str());
    }
    errand::app::speak_line(speaker, parsed.question.empty() ? "I did not understand: " + parsed.error : parsed.question);
    return 2;
  }
  if (!o.json) {
    std::printf("Command: %s\nUnderstood:\n%s\n", o.command.c_str(), errand::language::to_text(parsed).c_str());
    for (const auto& correction : parsed.corrections) {
      std::printf("  (took '%s' for '%s')\n", correction.heard.c_str(), correction.taken_for.c_str());
    }
  }

  SimulationRequest request;
  request.map = &loaded.world;
  request.knowledge = loaded.knowledge;
  request.ground_truth = loaded.world;
  request.sim = errand::sim::default_sim_options(o.faults);
  request.sim.seed = o.seed;
  request.planner = errand::app::planner_config_from(o.config);
  request.speed = o.speed;
  request.time_limit = o.time_limit;
  request.heard = o.heard;
  request.interrupts = interrupts;
  bool printed_plan_header = false;
  bool printed_run_header = false;
  request.sink = [&](const errand::planner::PlannerEvent& event) {
    if (o.json) {
      std::printf("%s\n", errand::planner::to_json_line(event).c_str());
      return;
    }
    if (event.kind == errand::planner::EventKind::plan) {
      if (!printed_plan_header) std::printf("Plan:\n");
      printed_plan_header = true;
      std::printf("  %2d. %s%s\n", event.step + 1, event.message.c_str(),
                  event.reason == "command" ? "" : (" [" + event.reason + "]").c_str());
      return;
    }
    if (event.kind == errand::planner::EventKind::report) {
      std::printf("Report:\n%s\n", event.message.c_str());
      return;
    }
    if (!printed_run_header && printed_plan_header) std::printf("Running:\n");
    printed_run_header = printed_plan_header;
    std::printf("%s\n", errand::planner::to_text_line(event).c_str());
    std::fflush(stdout);
  };
  if (!o.json || speaker) {
    request.on_speech_setup = [&o, &speaker](errand::sim::SimulatedRobot& robot) {
      robot.set_speech_output([&o, &speaker](const errand::sim::SpeechLine& line) {
        if (!o.json) {
          std::printf("[%7.1f s] robot says: \"%s\"\n", line.time, line.text.c_str());
          std::fflush(stdout);  // the line is on screen while it is being spoken
        }
        errand::app::speak_line(speaker, line.text);
      });
    };
  }
  auto result = errand::app::run_in_simulation(std::move(request), parsed.steps);
  if (o.json) {
    Json final_state;
    final_state["event"] = "final";
    final_state["carried_out"] = result.report.carried_out;
    final_state["sim_time"] = result.sim_time;
    final_state["time_limit_reached"] = result.time_limit_reached;
    final_state["robot"] = {{"x", result.robot_pose.x}, {"y", result.robot_pose.y}, {"yaw", result.robot_pose.yaw},
                            {"holding", result.held_object}};
    Json said = Json::array();
    for (const auto& line : result.speech) said.push_back({{"time", line.time}, {"text", line.text}});
    final_state["said"] = said;
    final_state["report"] = Json::parse(result.report.to_json());
    std::printf("%s\n", final_state.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
  } else if (result.time_limit_reached) {
    std::printf("(stopped after %.0f s of simulated time: the time limit)\n", result.sim_time);
  }
  return result.report.carried_out ? 0 : 1;
}

void setup(CLI::App& root, int& exit_code) {
  auto& o = options();
  auto* command = root.add_subcommand("run", "Carry out a command on the simulated robot and report what happened");
  command->add_option("command", o.command, "What the robot should do, in words")->required();
  command->add_option("--world", o.world, "World folder (default: data/worlds/incheon2026)");
  command->add_option("--seed", o.seed, "Seed of the simulation's chance (faults, choices)");
  command->add_option("--faults", o.faults, "none, default, or a fault file")->default_val("none");
  command->add_option("--speed", o.speed, "Simulated time runs F times real time (0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  command->add_flag("--json", o.json, "Write the event log as JSON lines, then the final state");
  command->add_option("--interrupt", o.interrupts, "stop@SECONDS or continue@SECONDS (simulated time); repeatable");
  command->add_option("--config", o.config, "Planner config file (default: data/config/planner.yaml)");
  command->add_option("--hear", o.heard, "What the operator says when the robot listens (hear next task), in order; repeatable");
  command->add_option("--time-limit", o.time_limit, "Simulated seconds after which the run is stopped")
      ->check(CLI::PositiveNumber);
  errand::app::add_speech_options(command, o.speech);
  command->callback([&exit_code] { exit_code = run_command(options()); });
}

}  // namespace

ERRAND_COMMAND(run, setup);
