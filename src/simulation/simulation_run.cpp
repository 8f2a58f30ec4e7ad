// One command in a fresh simulation (see simulation_run.hpp).

#include "errand/simulation/simulation_run.hpp"

#include "errand/planner/world_map_view.hpp"
#include "errand/tasks/runner.hpp"
#include "errand/transport/in_process.hpp"

namespace errand::simulation {

namespace {
constexpr int stop_ticks = 200;  // ticks allowed for a STOP at the time limit to be confirmed
}  // namespace

SimulationResult run_in_simulation(SimulationRequest request, const std::vector<language::Frame>& frames) {
  SimulationResult result;
  result.robot = std::make_unique<sim::SimulatedRobot>(std::move(request.ground_truth), request.sim);
  auto& robot = *result.robot;
  if (request.on_speech_setup) request.on_speech_setup(robot);
  if (!request.heard.empty()) robot.script_answers(request.heard);
  transport::InProcessTransport transport;
  robot.connect(transport);
  auto endpoint = transport.planner_endpoint();
  planner::WorldMapView view(*request.map, request.knowledge);
  planner::TaskPlanner task_planner(*endpoint, view, request.planner);
  if (request.sink) task_planner.set_event_sink(request.sink);

  planner::PlanContext context;
  auto start = robot.robot_pose();
  if (auto room = view.room_at(start.x, start.y)) {
    context.robot.room = *room;
    context.operator_place = *room;  // the operator gives the command where the robot starts
  }
  context.reports_at_end = request.reports_at_end;
  std::vector<language::Frame> scheduled;
  if (request.commands_at_once.size() > 1) {
    planner::InterleaveOptions interleaving;
    interleaving.distance = planner::straight_line_distances(*request.map, start.position());
    auto at_once = planner::schedule_commands(request.commands_at_once, view, context.robot.room, interleaving);
    scheduled = std::move(at_once.frames);
    context.reports_at_end = std::move(at_once.reports_at_end);
    result.order = at_once.schedule.why + ": " + at_once.order;
  }
  const auto& to_run = request.commands_at_once.size() > 1 ? scheduled : frames;
  tasks::RunOptions options;
  options.speed = request.speed;
  options.time_limit = request.time_limit;
  tasks::Runner runner(options);
  std::size_t next_interrupt = 0;
  bool continue_sent_for_follow = false;
  runner.add([&](double now) { robot.update(now); });
  bool stop_sent = false;
  runner.add([&](double now) {
    task_planner.step(now);
    if (request.cancel != nullptr && *request.cancel && !stop_sent) {
      stop_sent = true;
      task_planner.interrupt(planner::Interrupt::stop, now);
    }
    while (next_interrupt < request.interrupts.size() && request.interrupts[next_interrupt].first <= now) {
      task_planner.interrupt(request.interrupts[next_interrupt].second, now);
      ++next_interrupt;
    }
    if (request.auto_continue && task_planner.running()) {
      // The follow task reports the room once it stands with the person who stopped walking.
      auto status = robot.server().status_of("follow");
      bool arrived = status.state == tasks::State::PERFORMING_TASK && tasks::find_parameter(status.results, "room") &&
                     tasks::parameter_or(status.results, "room") != "";
      if (arrived && !continue_sent_for_follow) {
        continue_sent_for_follow = true;
        task_planner.interrupt(planner::Interrupt::continue_task, now);
      }
      if (status.state != tasks::State::PERFORMING_TASK) continue_sent_for_follow = false;
    }
    if (request.on_tick) request.on_tick(robot, now);
  });
  task_planner.start(to_run, context, 0.0);
  auto outcome = runner.run_until([&] { return task_planner.finished(); });
  if (!outcome.done) {
    // Out of time: stop cleanly, as an operator would, and let the stop be confirmed.
    result.time_limit_reached = true;
    task_planner.interrupt(planner::Interrupt::stop, runner.clock().now());
    for (int i = 0; i < stop_ticks && !task_planner.finished(); ++i) runner.tick();
  }
  result.report = task_planner.report();
  result.sim_time = runner.clock().now();
  result.speech = robot.speech_log();
  result.held_object = robot.held_object();
  result.robot_pose = robot.robot_pose();
  return result;
}

}  // namespace errand::simulation
