#pragma once
// A world folder: map.yaml + its image (Nav2 map_server format), semantic.yaml, and an optional
// knowledge.yaml with the arena's own categories, loaded on top of errand's default knowledge
// base. See docs/world-format.md.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/error.hpp"
#include "errand/world/world.hpp"

namespace errand::world {

inline constexpr const char* map_file_name = "map.yaml";
inline constexpr const char* semantic_file_name = "semantic.yaml";
inline constexpr const char* knowledge_file_name = "knowledge.yaml";

struct LoadedWorld {
  std::shared_ptr<const knowledge::KnowledgeBase> knowledge{};  // default + the folder's knowledge.yaml
  World world{};                                                // already linked to `knowledge`
};

// Loads a world folder. Files that do not parse throw LoadError (file, line, reason); what the
// content means is left to World::validate(). A folder without map.yaml has an empty grid.
[[nodiscard]] LoadedWorld load_world(const std::filesystem::path& folder);

// Loads with the given knowledge base instead of the default + knowledge.yaml.
[[nodiscard]] World load_world(const std::filesystem::path& folder,
                               std::shared_ptr<const knowledge::KnowledgeBase> knowledge);

struct WorldSaveOptions {
  // Write map.yaml and its image even when the folder already holds the same grid.
  bool force_map = false;
  // Leave map.yaml and its image as they are, whatever they hold (the studio saving layers
  // without painted cells: a map being rewritten by map_saver meanwhile is not overwritten).
  bool keep_map = false;
};

// Writes semantic.yaml and, when the grid is not empty and differs from the folder's map (or the
// folder has none), map.yaml with a trinary PGM like Nav2's map_saver; each file atomically, so
// a crash leaves every file either old or new, never half-written. Creates the folder.
// Returns the text written to semantic.yaml (the studio compares it with what the file holds next).
std::string save_world(const std::filesystem::path& folder, const World& world, const WorldSaveOptions& options = {});

}  // namespace errand::world
