#pragma once
// The world differs from the map: objects and people a command does not name are moved (mostly
// to where the knowledge base says such things usually are, some anywhere), some objects the map
// lists are gone, and some it does not list appear. The planner keeps its stale map and must
// search.

#include <random>
#include <string>
#include <vector>

#include "errand/referee/scenario.hpp"
#include "errand/world/world.hpp"

namespace errand::referee {

struct ScrambleReport {
  int moved_objects = 0;
  int gone_objects = 0;
  int added_objects = 0;
  int moved_people = 0;
};

// `keep_objects` and `keep_people` are left where they are (what the command is about);
// nothing is moved onto or into `closed_places` (rooms or locations whose contents a command
// counts or compares); no person is moved to a room or location in `described_places` (where a
// command describes someone: "the person at the sofa" must stay one person).
ScrambleReport scramble(world::World& truth, const std::vector<std::string>& keep_objects,
                        const std::vector<std::string>& keep_people,
                        const std::vector<std::string>& closed_places,
                        const std::vector<std::string>& described_places, const ScrambleOptions& options,
                        std::mt19937_64& random);

// Moves one object to a placeable location: one of its category's usual places when there is
// one (and `usual` is true), else any. Returns false when no location can take it.
bool move_object_somewhere(world::World& truth, const std::string& object_id, bool usual,
                           std::mt19937_64& random, const std::vector<std::string>& closed_places = {});

}  // namespace errand::referee
