#include "errand/referee/evaluation.hpp"

namespace errand::referee {
namespace {

simulation::SimulationResult simulate(const Bench& bench, const Scenario& scenario, const world::World& map,
                                      const std::vector<language::Frame>& frames, std::uint64_t seed,
                                      planner::EventSink sink, bool watched) {
  simulation::SimulationRequest request;
  request.map = &map;
  request.knowledge = bench.knowledge;
  request.ground_truth = scenario.truth;
  request.sim = bench.sim;
  request.sim.seed = seed;
  request.sim.start_pose = scenario.start_pose;
  request.planner = bench.planner;
  request.heard = scenario.heard;
  request.sink = std::move(sink);
  if (watched) {
    request.speed = bench.speed;
    request.on_speech_setup = bench.on_speech_setup;
    request.on_tick = bench.on_tick;
    request.cancel = bench.cancel;
  }
  return simulation::run_in_simulation(std::move(request), frames);
}

}  // namespace

RefereedCommand referee_command(const Bench& bench, const std::vector<language::Frame>& meant,
                                const std::vector<language::Frame>& acted_on, std::uint64_t seed) {
  RefereeOptions options;
  options.seed = seed * 1000003u + 17u;
  options.scramble = bench.scramble;
  options.reach = bench.sim.config.reach;
  options.sim = bench.sim.config;
  RefereedCommand refereed;
  refereed.scenario = set_up_scenario(*bench.map, meant, options);
  if (!refereed.scenario.problem.empty() || refereed.scenario.trivial) return refereed;
  refereed.result = simulate(bench, refereed.scenario, *bench.map, acted_on, seed * 7919u + 1u, bench.sink, true);
  refereed.verdict = judge(refereed.scenario, meant, acted_on, *refereed.result, options.reach);
  if (bench.oracle) {
    // The same command with the truth as the robot's map: what not knowing the home costs.
    refereed.oracle_time =
        simulate(bench, refereed.scenario, refereed.scenario.truth, acted_on, seed * 7919u + 1u, {}, false).sim_time;
  }
  return refereed;
}

}  // namespace errand::referee
