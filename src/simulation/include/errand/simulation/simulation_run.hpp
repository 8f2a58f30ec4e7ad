#pragma once
// Carrying out one command in a fresh simulation: the planner and the simulated robot on an
// in-process transport and a simulated clock. Shared by `errand run`, `errand eval run` and the
// web studio, so that the three run a command the same way.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/frame.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/task_planner.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/world/world.hpp"

namespace errand::simulation {

// One command carried out in a fresh simulation.
struct SimulationRequest {
  const world::World* map = nullptr;  // the planner's map (its belief)
  std::shared_ptr<const knowledge::KnowledgeBase> knowledge;
  world::World ground_truth;  // the simulator's world (a referee may have changed it)
  sim::SimOptions sim;
  planner::PlannerConfig planner;
  double speed = 0.0;          // 0: as fast as possible
  double time_limit = 1800.0;  // simulated seconds before the run is stopped
  // Interrupts at simulated times, in order.
  std::vector<std::pair<double, planner::Interrupt>> interrupts;
  // Say CONTINUE when a follow without destination has arrived with its person (what the
  // operator would say), so an open-ended follow ends.
  bool auto_continue = true;
  planner::EventSink sink;
  std::function<void(sim::SimulatedRobot&)> on_speech_setup;
  // What the robot hears when it listens (hear, answer), in order: what the operator says.
  std::vector<std::string> heard;
  // Called after every tick of the simulated clock (the studio samples the robot's pose here).
  std::function<void(const sim::SimulatedRobot&, double now)> on_tick;
  // When it becomes true, the command is stopped as by STOP (a studio page that went away).
  const std::atomic<bool>* cancel = nullptr;
  // Frames whose report to the operator waits until the end (planner::PlanContext).
  std::vector<std::size_t> reports_at_end;
  // Several commands given at once (the studio's command box, a line each): when there are two
  // or more, they are scheduled as one interleaved run from where the robot starts
  // (planner::schedule_commands, straight-line metres on the map) and the frames given are not used.
  std::vector<std::vector<language::Frame>> commands_at_once;
};

struct SimulationResult {
  planner::Report report;
  double sim_time = 0.0;
  bool time_limit_reached = false;
  std::vector<sim::SpeechLine> speech;
  std::string held_object;
  world::Pose2D robot_pose;
  std::unique_ptr<sim::SimulatedRobot> robot;  // kept for referees: ground truth after the run
  std::string order;  // commands given at once: the schedule's order and why, in words
};

SimulationResult run_in_simulation(SimulationRequest request, const std::vector<language::Frame>& frames);

}  // namespace errand::simulation
