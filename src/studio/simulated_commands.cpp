// The studio's commands through errand's own parser, task planner and simulated robot: the same
// pieces `errand run` puts together (src/app/commands/run.cpp), stepped on the simulated clock at
// a speed a person can watch, with the robot's pose sampled into the event stream.
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/events.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/planner/world_map_view.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/studio/command_service.hpp"
#include "errand/tasks/runner.hpp"
#include "errand/transport/in_process.hpp"

namespace errand::studio {

namespace {

using nlohmann::json;

// How far the robot must move, or turn, or how long pass, before the page hears of it again.
constexpr double robot_report_distance = 0.1;  // metres
constexpr double robot_report_turn = 0.2;      // radians
constexpr double robot_report_interval = 1.0;  // simulated seconds
constexpr double run_time_limit = 1800.0;      // simulated seconds, as `errand run`
constexpr int stop_ticks = 200;                // ticks allowed for a STOP to be confirmed

json event_json(const planner::PlannerEvent& event) {
  return {{"time", event.time},       {"step", event.step},     {"task", event.task},
          {"message", event.message}, {"reason", event.reason}, {"progress", event.progress}};
}

class SimulatedCommands final : public CommandService {
 public:
  explicit SimulatedCommands(double speed) : speed_(speed) {}

  json parse(const std::string& text, const world::World& world) const override {
    return language::to_json(parser_for(world).parse(text));
  }

  json run(const std::string& text, const world::World& world, const RunEmitter& emit,
           const std::atomic<bool>& cancelled) const override {
    auto parsed = parser_for(world).parse(text);
    emit({"parse", language::to_json(parsed)});
    if (!parsed.ok) {
      std::string message = "I did not understand: " + parsed.error;
      if (!parsed.question.empty()) message += " " + parsed.question;
      return {{"carried_out", false}, {"message", message}};
    }

    sim::SimOptions sim_options = sim::default_sim_options("none");
    sim::SimulatedRobot robot(world, sim_options);
    transport::InProcessTransport transport;
    robot.connect(transport);
    auto endpoint = transport.planner_endpoint();
    planner::WorldMapView view(world, world.knowledge());
    planner::TaskPlanner task_planner(*endpoint, view, planner::default_planner_config());
    task_planner.set_event_sink([&emit](const planner::PlannerEvent& event) {
      emit({std::string(planner::to_string(event.kind)), event_json(event)});
    });

    planner::PlanContext context;
    const auto start = robot.robot_pose();
    if (auto room = view.room_at(start.x, start.y)) {
      context.robot.room = *room;
      context.operator_place = *room;  // the operator gives the command where the robot starts
    }

    RobotReporter reporter(world, emit);
    reporter.report(robot, 0.0, true);
    tasks::RunOptions options;
    options.speed = speed_;
    options.time_limit = run_time_limit;
    tasks::Runner runner(options);
    bool continue_sent_for_follow = false;
    bool stop_sent = false;
    runner.add([&](double now) { robot.update(now); });
    runner.add([&](double now) {
      task_planner.step(now);
      if (cancelled && !stop_sent) {
        stop_sent = true;
        task_planner.interrupt(planner::Interrupt::stop, now);
      }
      continue_open_follow(robot, task_planner, continue_sent_for_follow, now);
      reporter.report(robot, now, false);
    });
    task_planner.start(parsed.steps, context, 0.0);
    auto outcome = runner.run_until([&] { return task_planner.finished(); });
    if (!outcome.done) {
      // Out of time: stop cleanly, as an operator would, and let the stop be confirmed.
      task_planner.interrupt(planner::Interrupt::stop, runner.clock().now());
      for (int i = 0; i < stop_ticks && !task_planner.finished(); ++i) runner.tick();
    }
    reporter.report(robot, runner.clock().now(), true);

    const auto& report = task_planner.report();
    json result = json::parse(report.to_json());
    result["message"] = report.to_text();
    result["carried_out"] = report.carried_out;
    result["sim_time"] = runner.clock().now();
    result["time_limit_reached"] = !outcome.done;
    json said = json::array();
    for (const auto& line : robot.speech_log()) said.push_back({{"time", line.time}, {"text", line.text}});
    result["said"] = said;
    return result;
  }

 private:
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

  // A follow without a destination ends when the operator says CONTINUE; the studio says it once
  // the robot stands with the person who stopped walking, as `errand run` does.
  static void continue_open_follow(sim::SimulatedRobot& robot, planner::TaskPlanner& task_planner, bool& sent,
                                   double now) {
    if (!task_planner.running()) return;
    auto status = robot.server().status_of("follow");
    const bool arrived = status.state == tasks::State::PERFORMING_TASK && tasks::find_parameter(status.results, "room") &&
                         tasks::parameter_or(status.results, "room") != "";
    if (arrived && !sent) {
      sent = true;
      task_planner.interrupt(planner::Interrupt::continue_task, now);
    }
    if (status.state != tasks::State::PERFORMING_TASK) sent = false;
  }

  language::Parser parser_for(const world::World& world) const {
    auto knowledge = world.knowledge() ? world.knowledge()
                                       : std::make_shared<const knowledge::KnowledgeBase>(knowledge::KnowledgeBase::load_default());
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
