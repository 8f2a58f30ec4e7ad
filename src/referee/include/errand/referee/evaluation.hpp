#pragma once
// One command refereed from start to end: the scenario set up from what was meant, the robot
// run on its own understanding in a fresh simulation (its map the home as annotated, the
// ground truth the scenario's), the verdict, and optionally the same run with the truth as the
// robot's map (the oracle) for the time not knowing the home costs. Shared by `errand eval
// run`, the GPSR test and the tests.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/frame.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/events.hpp"
#include "errand/referee/referee.hpp"
#include "errand/referee/scenario.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/simulation/simulation_run.hpp"
#include "errand/world/world.hpp"

namespace errand::referee {

struct Bench {
  const world::World* map = nullptr;  // the robot's map, as annotated
  std::shared_ptr<const knowledge::KnowledgeBase> knowledge;
  sim::SimOptions sim;  // faults included
  planner::PlannerConfig planner;
  bool scramble = true;
  bool oracle = false;
  planner::EventSink sink;  // the run's events (not the oracle's), may be empty
  // For a run a person watches (the studio): its pace, its pose samples and a way to stop it.
  // The oracle run, if any, gets none of these.
  double speed = 0.0;  // 0: as fast as possible
  std::function<void(sim::SimulatedRobot&)> on_speech_setup;
  std::function<void(const sim::SimulatedRobot&, double now)> on_tick;
  const std::atomic<bool>* cancel = nullptr;
};

struct RefereedCommand {
  Scenario scenario;
  std::optional<Verdict> verdict;  // none when the scenario could not be set up or is trivial
  std::optional<simulation::SimulationResult> result;
  double oracle_time = -1.0;
};

// `seed` makes the scenario and the run; the same seed gives the same verdict.
[[nodiscard]] RefereedCommand referee_command(const Bench& bench, const std::vector<language::Frame>& meant,
                                              const std::vector<language::Frame>& acted_on,
                                              std::uint64_t seed);

}  // namespace errand::referee
