#include "errand/world/world_folder.hpp"

#include <algorithm>
#include <system_error>

#include "errand/common/atomic_file.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/semantic_file.hpp"

namespace errand::world {

namespace {

void require_folder(const std::filesystem::path& folder) {
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw LoadError({folder.string(), 0, 0}, "not a world folder (expected a folder with semantic.yaml and map.yaml)");
  }
}

World load_layers(const std::filesystem::path& folder, std::shared_ptr<const knowledge::KnowledgeBase> knowledge) {
  require_folder(folder);
  std::filesystem::path semantic_path = folder / semantic_file_name;
  std::error_code error;
  if (!std::filesystem::exists(semantic_path, error)) {
    throw LoadError({semantic_path.string(), 0, 0}, "the world folder has no semantic.yaml");
  }
  SemanticMap map = parse_semantic_yaml(read_file(semantic_path), semantic_path.string());
  OccupancyGrid grid;
  std::filesystem::path map_path = folder / map_file_name;
  if (std::filesystem::exists(map_path, error)) grid = load_map(map_path);
  return World(std::move(map), std::move(grid), std::move(knowledge));
}

// Trinary keeps exactly what a grid of free/occupied/unknown cells says; grids with
// intermediate values are written raw, which keeps every value.
MapMode lossless_mode(const OccupancyGrid& grid) {
  bool trinary = std::all_of(grid.cells().begin(), grid.cells().end(), [&](std::int8_t v) {
    return v == unknown_cell || v == free_cell || v == occupied_cell;
  });
  return trinary ? MapMode::trinary : MapMode::raw;
}

bool folder_holds_grid(const std::filesystem::path& map_path, const OccupancyGrid& grid) {
  std::error_code error;
  if (!std::filesystem::exists(map_path, error)) return false;
  try {
    return load_map(map_path) == grid;
  } catch (const LoadError&) {
    return false;  // an unreadable map is replaced
  }
}

}  // namespace

LoadedWorld load_world(const std::filesystem::path& folder) {
  require_folder(folder);
  auto knowledge_base = knowledge::KnowledgeBase::load_default();
  std::filesystem::path arena_knowledge = folder / knowledge_file_name;
  std::error_code error;
  if (std::filesystem::exists(arena_knowledge, error)) knowledge_base = knowledge_base.extended({arena_knowledge});
  auto knowledge = std::make_shared<const knowledge::KnowledgeBase>(std::move(knowledge_base));
  World world = load_layers(folder, knowledge);
  return LoadedWorld{std::move(knowledge), std::move(world)};
}

World load_world(const std::filesystem::path& folder, std::shared_ptr<const knowledge::KnowledgeBase> knowledge) {
  return load_layers(folder, std::move(knowledge));
}

std::string save_world(const std::filesystem::path& folder, const World& world, const WorldSaveOptions& options) {
  std::filesystem::create_directories(folder);
  const OccupancyGrid& grid = world.grid();
  std::filesystem::path map_path = folder / map_file_name;
  if (!grid.empty() && !options.keep_map && (options.force_map || !folder_holds_grid(map_path, grid))) {
    save_map(grid, map_path, MapSaveOptions{lossless_mode(grid), "map.pgm"});
  }
  std::string semantic = to_semantic_yaml(world.semantic());
  write_file_atomically(folder / semantic_file_name, semantic);
  return semantic;
}

}  // namespace errand::world
