// GPSR tests judged by errand's referee (see referee_judge.hpp).
#include "errand/gpsr/referee_judge.hpp"

namespace errand::gpsr {
namespace {

struct RefereeScenario final : Scenario {
  referee::Scenario set_up;
};

}  // namespace

std::unique_ptr<Scenario> RefereeJudge::set_up(const std::vector<language::Frame>& expected,
                                               std::uint64_t seed) {
  auto options = options_;
  options.seed = seed;
  auto scenario = std::make_unique<RefereeScenario>();
  scenario->set_up = referee::set_up_scenario(map_, expected, options);
  scenario->truth = scenario->set_up.truth;
  scenario->heard = scenario->set_up.heard;
  scenario->problem = scenario->set_up.problem;
  scenario->start_pose = scenario->set_up.start_pose;
  return scenario;
}

std::vector<FrameCheck> RefereeJudge::judge(const Scenario& scenario,
                                            const std::vector<language::Frame>& expected,
                                            const std::vector<language::Frame>& acted_on,
                                            const simulation::SimulationResult& result) {
  const auto& set_up = dynamic_cast<const RefereeScenario&>(scenario).set_up;
  auto verdict = referee::judge(set_up, expected, acted_on, result, options_.reach, scenario.command_starts);
  std::vector<FrameCheck> checks(expected.size(), FrameCheck{false, false, "not checked"});
  for (const auto& frame : verdict.frames) {
    if (frame.frame >= checks.size()) continue;
    checks[frame.frame] = {frame.done, frame.checked,
                           frame.done ? std::string{} : (frame.failure.empty() ? frame.what : frame.failure)};
  }
  return checks;
}

}  // namespace errand::gpsr
