#pragma once
// The referee of `errand eval run` (errand::referee) as the judge of GPSR tests: it sets the arena
// up from the three commands' expected frames (the ground truth differs from the robot's map) and
// checks every frame against the ground truth and the robot's own record, never against the
// planner's verdict.

#include "errand/gpsr/gpsr_test.hpp"
#include "errand/referee/referee.hpp"
#include "errand/referee/scenario.hpp"

namespace errand::gpsr {

class RefereeJudge final : public Judge {
 public:
  RefereeJudge(const world::World& map, referee::RefereeOptions options)
      : map_(map), options_(std::move(options)) {}

  std::unique_ptr<Scenario> set_up(const std::vector<language::Frame>& expected, std::uint64_t seed) override;
  std::vector<FrameCheck> judge(const Scenario& scenario, const std::vector<language::Frame>& expected,
                                const std::vector<language::Frame>& acted_on,
                                const simulation::SimulationResult& result) override;

 private:
  const world::World& map_;
  referee::RefereeOptions options_;
};

}  // namespace errand::gpsr
