#include "errand/referee/scenario.hpp"

#include "scenario_builder.hpp"

namespace errand::referee {

namespace setup {

std::string ScenarioBuilder::set_up(const Frame& frame) {
  const auto& rules = set_up_rules_of(frame.task);
  auto unchecked = [&](const std::string& part) {
    leave_unchecked(frame, part);
    return std::string();
  };
  if (frame.quantity == Frame::all && !rules.checks_quantities) return unchecked("'all' of a kind is not checked yet");
  if (!frame.pick.empty() && !rules.checks_choice) return unchecked("finding the " + frame.pick + " is not checked yet");
  if (!frame.except.empty() && !rules.checks_choice)
    return unchecked("leaving out the " + frame.except + " is not checked yet");
  if (rules.set_up_by != nullptr) return rules.set_up_by(*this, frame);
  if (rules.set_up == nullptr) return unchecked("no check for this task");
  return (this->*(rules.set_up))(frame);
}

}  // namespace setup

Scenario set_up_scenario(const world::World& map, const std::vector<language::Frame>& frames,
                         const RefereeOptions& options) {
  return setup::ScenarioBuilder(map, options).build(frames);
}

}  // namespace errand::referee
