// The worlds shipped in data/worlds/ are what the importer makes of data/arenas/ today: each is
// imported again into a temporary folder and compared file by file. When this fails after a
// change to the importer, regenerate them (docs/arena-import.md, "Shipped worlds"), for example
// by running this test with ERRAND_UPDATE_SHIPPED_WORLDS=1, which rewrites them instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "errand/arena/robocup_import.hpp"
#include "errand/common/atomic_file.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::arena {
namespace {

const std::filesystem::path data = std::filesystem::path(ERRAND_SOURCE_DIR) / "data";

void expect_in_sync(const std::string& arena) {
  auto source = data / "arenas" / arena;
  auto shipped = data / "worlds" / arena;
  auto fresh = std::filesystem::temp_directory_path() / ("errand_arena_sync_" + arena + "_" + std::to_string(::getpid()));
  if (const char* update = std::getenv("ERRAND_UPDATE_SHIPPED_WORLDS"); update != nullptr && std::string(update) == "1") {
    std::filesystem::remove_all(shipped);
    write_home_world(shipped, import_robocup(source, source / "location_rooms.json"));
  }
  std::filesystem::remove_all(fresh);
  write_home_world(fresh, import_robocup(source, source / "location_rooms.json"));
  for (const char* file : {"map.yaml", "map.pgm", "semantic.yaml", "knowledge.yaml"}) {
    ASSERT_TRUE(std::filesystem::exists(shipped / file)) << (shipped / file) << " is missing";
    EXPECT_TRUE(read_file(fresh / file) == read_file(shipped / file))
        << (shipped / file) << " differs from what the importer makes of " << source;
  }
  std::size_t shipped_files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shipped)) shipped_files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(shipped_files, 4u) << shipped << " holds files the importer does not write";
  auto loaded = world::load_world(shipped);
  auto diagnostics = loaded.world.validate();
  EXPECT_FALSE(has_errors(diagnostics));
  std::filesystem::remove_all(fresh);
}

TEST(ShippedWorlds, Incheon2026IsInSyncWithTheImporter) { expect_in_sync("incheon2026"); }
TEST(ShippedWorlds, OakridgeCareHomeIsInSyncWithTheImporter) { expect_in_sync("oakridge_care_home"); }
TEST(ShippedWorlds, ThesisLabIsInSyncWithTheImporter) { expect_in_sync("thesis_lab"); }

}  // namespace
}  // namespace errand::arena
