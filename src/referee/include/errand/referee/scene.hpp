#pragma once
// What a replay of a refereed run shows on the map besides the robot's path (the studio's
// Results panel): where the things and people the command is about really were, in the
// scenario's ground truth before the robot moved and when it stopped, and where the robot looked
// for something and what it reported seeing there. A failure is read off the map: the robot
// searched the kitchen table while the cup stood on the dishwasher.

#include <nlohmann/json.hpp>

#include "errand/referee/scenario.hpp"
#include "errand/simulation/simulation_run.hpp"

namespace errand::referee {

// {"truth": [{"kind": "object"|"person", "id", "name", "before": {"x", "y", "at", "room"} | null,
//             "after": {...} | null}],
//  "looked": [{"task", "time", "at", "x", "y", "succeeded", "saw"}]}
// `looked` lists the perception skills the robot ran (find_object, find_person, count, describe),
// placed at the place they looked at, or where the robot stood when no place was named.
[[nodiscard]] nlohmann::ordered_json scene_json(const Scenario& scenario, const simulation::SimulationResult& result);

}  // namespace errand::referee
