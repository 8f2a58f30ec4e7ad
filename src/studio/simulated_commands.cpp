// The studio's commands through errand's own parser and errand_simulation (the planner and the
// simulated robot, as `errand run` runs them), stepped on the simulated clock at a speed a person
// can watch, with the robot's pose sampled into the event stream.
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "errand/common/text.hpp"
#include "errand/frames/json.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/events.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/referee/corpus.hpp"
#include "errand/referee/evaluation.hpp"
#include "errand/referee/scene.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/simulation/simulation_run.hpp"
#include "errand/studio/command_service.hpp"

namespace errand::studio {

namespace {

using nlohmann::json;

// How far the robot must move, or turn, or how long pass, before the page hears of it again.
constexpr double robot_report_distance = 0.1;  // metres
constexpr double robot_report_turn = 0.2;      // radians
constexpr double robot_report_interval = 1.0;  // simulated seconds
constexpr double run_time_limit = 1800.0;      // simulated seconds, as `errand run`

json event_json(const planner::PlannerEvent& event) {
  return {{"time", event.time},       {"step", event.step},     {"task", event.task},
          {"message", event.message}, {"reason", event.reason}, {"progress", event.progress}};
}

// A corpus evaluated in its own copy of the world with errand's parser, as `errand eval run`
// evaluates one (errand::referee::CorpusEvaluator), oracle runs included.
class SimulatedEvaluation final : public CorpusEvaluation {
 public:
  SimulatedEvaluation(const world::World& world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge,
                      const EvaluationOptions& options)
      : world_(world),
        parser_(language::vocabulary_from_world(world_, *knowledge),
                language::load_language_file(language::default_language_file())),
        evaluator_(bench(world_, std::move(knowledge), options), &parser_, settings(options)),
        settings_(settings(options)),
        scramble_(options.scramble) {}

  [[nodiscard]] CorpusShape line_shape() const override { return referee::CorpusEvaluator::line_shape(); }

  nlohmann::ordered_json evaluate(const CorpusLine& line) override {
    auto outcome = evaluator_.evaluate(line);
    tally_.add(outcome);
    return outcome.record();
  }

  nlohmann::ordered_json summary(double seconds) const override { return tally_.summary(settings_, scramble_, seconds); }

 private:
  static referee::Bench bench(const world::World& world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge,
                              const EvaluationOptions& options) {
    referee::Bench made;
    made.map = &world;
    made.knowledge = std::move(knowledge);
    made.sim = sim::default_sim_options(options.faults);
    made.planner = planner::default_planner_config();
    made.scramble = options.scramble;
    made.oracle = true;
    return made;
  }
  static referee::CorpusSettings settings(const EvaluationOptions& options) {
    referee::CorpusSettings made;
    made.faults = options.faults;
    made.seed = options.seed;
    return made;
  }

  world::World world_;  // the bench points at it: declared first, it outlives the evaluator
  language::Parser parser_;
  referee::CorpusEvaluator evaluator_;
  referee::CorpusTally tally_;
  referee::CorpusSettings settings_;
  bool scramble_;
};

void check_faults(const std::string& faults) {
  if (faults != "none" && faults != "default" && faults != "rough") {
    throw std::invalid_argument("faults: expected none, default or rough, not \"" + faults + "\"");
  }
}

class SimulatedCommands final : public CommandService {
 public:
  explicit SimulatedCommands(double speed) : speed_(speed) {}

  json parse(const std::string& text, const world::World& world) const override {
    return language::to_json(parser_for(world).parse(text));
  }

  void check(const RunOptions& options) const override {
    check_faults(options.faults);
    if (options.expected.is_null()) return;
    if (!options.judge) throw std::invalid_argument("expected: only a judged run (\"judge\": true) uses expected frames");
    try {
      (void)frames::frames_from_json(options.expected);
    } catch (const std::exception& error) {
      throw std::invalid_argument(std::string("expected: ") + error.what());
    }
  }

  std::unique_ptr<CorpusEvaluation> evaluate_corpus(const world::World& world,
                                                    const EvaluationOptions& options) const override {
    check_faults(options.faults);
    return std::make_unique<SimulatedEvaluation>(world, knowledge_of(world), options);
  }

  json run(const std::string& text, const world::World& world, const RunOptions& options, const RunEmitter& emit,
           const std::atomic<bool>& cancelled) const override {
    // A line a command: several lines are several commands given at once (as in the GPSR test).
    auto lines = non_blank_lines(text);
    if (lines.size() > 1) return run_at_once(lines, world, options, emit, cancelled);
    auto parsed = parser_for(world).parse(text);
    emit({"parse", language::to_json(parsed)});
    if (!parsed.ok) {
      std::string message = "I did not understand: " + parsed.error;
      if (!parsed.question.empty()) message += " " + parsed.question;
      return {{"carried_out", false}, {"message", message}};
    }
    RobotReporter reporter(world, emit);
    auto request = watched_request(world, options, cancelled, emit, reporter);
    if (options.judge) {
      // Refereed as `errand eval run` referees one line: the scene set from what was meant, the
      // robot on its own parse, the outcome judged against the truth (docs/evaluation.md).
      referee::Bench bench;
      bench.map = &world;
      bench.knowledge = knowledge_of(world);
      bench.sim = sim::default_sim_options(options.faults);
      bench.planner = planner::default_planner_config();
      bench.scramble = options.scramble;
      bench.sink = request.sink;
      bench.speed = speed_;
      bench.on_speech_setup = request.on_speech_setup;
      bench.on_tick = request.on_tick;
      bench.cancel = &cancelled;
      const auto meant = options.expected.is_null() ? parsed.steps : frames::frames_from_json(options.expected);
      auto refereed = referee::referee_command(bench, meant, parsed.steps, options.seed);
      if (refereed.result) reporter.report(*refereed.result->robot, refereed.result->sim_time, true);
      return judged_json(refereed, options, cancelled.load());
    }

    request.ground_truth = world;
    auto outcome = simulation::run_in_simulation(std::move(request), parsed.steps);
    reporter.report(*outcome.robot, outcome.sim_time, true);
    return result_json(outcome);
  }

 private:
  // Several commands at once: each parsed, then scheduled and carried out as one run, the order
  // said in a "schedule" event. Not judged: the referee judges one command at a time here.
  json run_at_once(const std::vector<std::string>& lines, const world::World& world, const RunOptions& options,
                   const RunEmitter& emit, const std::atomic<bool>& cancelled) const {
    if (options.judge) {
      return {{"carried_out", false},
              {"message", "I judge one command at a time: give one line with \"Judge it\" ticked, or untick it"}};
    }
    auto parser = parser_for(world);
    std::vector<std::vector<language::Frame>> commands;
    json all = json::array();
    for (std::size_t i = 0; i < lines.size(); ++i) {
      auto parsed = parser.parse(lines[i]);
      if (!parsed.ok) {
        emit({"parse", language::to_json(parsed)});
        std::string message = "I did not understand line " + std::to_string(i + 1) + " (\"" + lines[i] + "\"): " + parsed.error;
        if (!parsed.question.empty()) message += " " + parsed.question;
        return {{"carried_out", false}, {"message", message}};
      }
      const auto understood = language::to_json(parsed);  // named: the loop reads into it
      for (const auto& step : understood["steps"]) all.push_back(json::parse(step.dump()));
      commands.push_back(std::move(parsed.steps));
    }
    emit({"parse", {{"text", lines.front()}, {"ok", true}, {"steps", all}, {"commands", lines.size()}}});
    RobotReporter reporter(world, emit);
    auto request = watched_request(world, options, cancelled, emit, reporter);
    request.ground_truth = world;
    request.commands_at_once = std::move(commands);
    auto outcome = simulation::run_in_simulation(std::move(request), {});
    reporter.report(*outcome.robot, outcome.sim_time, true);
    emit({"schedule", {{"commands", lines.size()}, {"order", outcome.order}}});
    auto result = result_json(outcome);
    result["order"] = outcome.order;
    return result;
  }

  static json result_json(const simulation::SimulationResult& outcome) {
    const auto& report = outcome.report;
    json result = json::parse(report.to_json());
    result["message"] = report.to_text();
    result["carried_out"] = report.carried_out;
    result["sim_time"] = outcome.sim_time;
    result["time_limit_reached"] = outcome.time_limit_reached;
    json said = json::array();
    for (const auto& line : outcome.speech) {
      said.push_back({{"time", line.time}, {"text", line.text}, {"to", line.addressee}});
    }
    result["said"] = said;
    return result;
  }

  // The report of a judged run with the referee's verdict; `stopped`: the run did not end, so it
  // is not judged.
  static json judged_json(const referee::RefereedCommand& refereed, const RunOptions& options, bool stopped) {
    json verdict = {{"judged_from", options.expected.is_null() ? "parse" : "expected"},
                    {"faults", options.faults},
                    {"scramble", options.scramble},
                    {"seed", options.seed}};
    const auto& scenario = refereed.scenario;
    if (!scenario.problem.empty() || scenario.trivial) {
      // Nothing was run: say why, as eval run does (cause "setup" or "trivial").
      verdict["judged"] = false;
      verdict["cause"] = scenario.trivial ? "trivial" : "setup";
      verdict["reason"] = scenario.trivial ? "trivial: " + scenario.trivial_because
                                           : "the referee could not set the world up: " + scenario.problem;
      return {{"carried_out", false}, {"message", verdict["reason"]}, {"verdict", verdict}};
    }
    json result = result_json(*refereed.result);
    const auto& judged = *refereed.verdict;
    verdict["judged"] = !stopped;
    verdict["solved"] = judged.solved && !stopped;
    verdict["cause"] = stopped ? "stopped" : judged.solved ? "" : judged.cause;
    verdict["reason"] = stopped ? "the run was stopped before it ended" : judged.reason;
    verdict["checks"] = json(referee::checks_json(judged));
    verdict["faults_seen"] = judged.faults;
    verdict["scene"] = json(referee::scene_json(scenario, *refereed.result));
    result["verdict"] = verdict;
    return result;
  }

  // Sends the robot's pose when it has changed enough to be seen on the map.
  class RobotReporter {
   public:
    RobotReporter(const world::World& world, const RunEmitter& emit) : world_(world), emit_(emit) {}

    void report(const sim::SimulatedRobot& robot, double now, bool always) {
      const auto pose = robot.robot_pose();
      const std::string& holding = robot.held_object();
      const bool moved = std::hypot(pose.x - last_.x, pose.y - last_.y) >= robot_report_distance ||
                         std::abs(pose.yaw - last_.yaw) >= robot_report_turn;
      if (!always && !moved && holding == holding_ && now - last_time_ < robot_report_interval) return;
      last_ = pose;
      last_time_ = now;
      holding_ = holding;
      const world::Room* room = world_.room_at({pose.x, pose.y});
      emit_({"robot",
             {{"time", now}, {"x", pose.x}, {"y", pose.y}, {"yaw", pose.yaw}, {"holding", holding},
              {"room", room == nullptr ? "" : room->id}}});
    }

   private:
    const world::World& world_;
    const RunEmitter& emit_;
    world::Pose2D last_;
    double last_time_ = -1.0;
    std::string holding_;
  };

  // A run at the studio's pace, its events and the robot's pose going to the page. The ground
  // truth is the caller's to set: the home as the map has it, or (judged) the referee's scene.
  simulation::SimulationRequest watched_request(const world::World& world, const RunOptions& options,
                                                const std::atomic<bool>& cancelled, const RunEmitter& emit,
                                                RobotReporter& reporter) const {
    simulation::SimulationRequest request;
    request.map = &world;
    request.knowledge = world.knowledge();
    request.sim = sim::default_sim_options(options.faults);
    request.sim.seed = options.seed;
    request.planner = planner::default_planner_config();
    request.speed = speed_;
    request.time_limit = run_time_limit;
    request.cancel = &cancelled;
    request.sink = [&emit](const planner::PlannerEvent& event) {
      emit({std::string(planner::to_string(event.kind)), event_json(event)});
    };
    request.on_speech_setup = [&reporter](sim::SimulatedRobot& robot) { reporter.report(robot, 0.0, true); };
    request.on_tick = [&reporter](const sim::SimulatedRobot& robot, double now) { reporter.report(robot, now, false); };
    return request;
  }

  static std::shared_ptr<const knowledge::KnowledgeBase> knowledge_of(const world::World& world) {
    return world.knowledge() ? world.knowledge()
                             : std::make_shared<const knowledge::KnowledgeBase>(knowledge::KnowledgeBase::load_default());
  }

  language::Parser parser_for(const world::World& world) const {
    auto knowledge = knowledge_of(world);
    return language::Parser(language::vocabulary_from_world(world, *knowledge),
                            language::load_language_file(language::default_language_file()));
  }

  double speed_;
};

}  // namespace

std::unique_ptr<CommandService> make_simulated_command_service(double speed) {
  return std::make_unique<SimulatedCommands>(speed);
}

}  // namespace errand::studio
