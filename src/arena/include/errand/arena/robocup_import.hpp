#pragma once
// `errand world import-robocup`: a world folder from the arena data a RoboCup@Home competition
// publishes (see robocup_files.hpp and docs/arena-import.md). What the files do not say is
// inferred and reported as notes: the category of each location from its name, the room of
// each location (from the rooms file, else from its name and the knowledge base's usual places),
// a floor plan, furniture footprints, object sizes and weights, and where people stand.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "errand/arena/home_builder.hpp"
#include "errand/arena/property_table.hpp"
#include "errand/arena/robocup_files.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/entities.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::arena {

// A home ready to be written as a world folder.
struct HomeWorld {
  world::SemanticMap map;
  world::OccupancyGrid grid;
  std::vector<knowledge::CategorySpec> categories;  // the arena's own categories: knowledge.yaml
  std::vector<Diagnostic> notes;                    // what was repaired or inferred (warnings)
};

// The recipe the arena's files describe, before any layout; exposed so that tests and tools can
// see what was inferred. `knowledge` is the default knowledge base plus `categories`.
struct ArenaRecipe {
  HomeRecipe recipe;
  std::vector<knowledge::CategorySpec> categories;
  std::vector<Diagnostic> notes;
};
[[nodiscard]] ArenaRecipe arena_recipe(const ArenaSource& source, const knowledge::KnowledgeBase& default_knowledge,
                                       const PropertyTable& properties);

// The knowledge-base category of a location from its name: the longest run of last words that
// names a piece of furniture, an appliance or a container ("kitchen trash bin" -> trash_bin),
// else surface_artifact when objects may be placed on it and other_furniture otherwise.
[[nodiscard]] std::string location_category(std::string_view name, bool placeable,
                                            const knowledge::KnowledgeBase& knowledge);

[[nodiscard]] HomeWorld import_robocup(const ArenaSource& source, const knowledge::KnowledgeBase& default_knowledge,
                                       const PropertyTable& properties);

// Reads the folder (and the rooms file) and imports it with errand's default knowledge base and
// data/arenas/properties.yaml. Throws LoadError for bad input.
[[nodiscard]] HomeWorld import_robocup(const std::filesystem::path& folder,
                                       const std::optional<std::filesystem::path>& rooms_file);

// The imported arena on a map the robot recorded: its rooms, furniture and objects become
// unplaced entities (names, categories, rooms, sizes, usual places kept; no geometry), to be
// placed in the studio. The invented floor plan and the people standing in it are dropped.
[[nodiscard]] HomeWorld onto_recorded_map(HomeWorld home, world::OccupancyGrid grid);

// Writes map.yaml + map.pgm, semantic.yaml and knowledge.yaml into `folder`, each atomically.
void write_home_world(const std::filesystem::path& folder, const HomeWorld& home);

}  // namespace errand::arena
