#pragma once
// What the `errand` commands share about running a command in a simulation: the runner itself
// lives in errand_simulation (src/simulation), which the web studio uses too.

#include <filesystem>
#include <string>

#include "errand/planner/config.hpp"
#include "errand/simulation/simulation_run.hpp"

namespace errand::app {

using simulation::run_in_simulation;
using simulation::SimulationRequest;
using simulation::SimulationResult;

std::filesystem::path default_world_folder();
planner::PlannerConfig planner_config_from(const std::string& file);

}  // namespace errand::app
