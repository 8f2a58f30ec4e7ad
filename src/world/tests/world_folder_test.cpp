#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "errand/common/atomic_file.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/semantic_file.hpp"
#include "errand/world/world_folder.hpp"
#include "test_support.hpp"

namespace errand::world {
namespace {

std::filesystem::path scratch(const std::string& name) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_world_folder_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  return folder;
}

OccupancyGrid small_grid() {
  OccupancyGrid grid(20, 18, 0.5, {-0.5, -0.5, 0}, free_cell);
  for (std::size_t x = 0; x < 20; ++x) grid.set_state({x, 0}, CellState::occupied);
  grid.set_state({3, 3}, CellState::unknown);
  return grid;
}

TEST(WorldFolder, LoadSaveLoadGivesTheSameWorld) {
  auto folder = scratch("round");
  World world(testing::test_home(), small_grid(), testing::test_knowledge());
  save_world(folder, world);
  EXPECT_TRUE(std::filesystem::exists(folder / "map.yaml"));
  EXPECT_TRUE(std::filesystem::exists(folder / "map.pgm"));
  World loaded = load_world(folder, testing::test_knowledge());
  EXPECT_EQ(loaded.semantic(), world.semantic());
  EXPECT_EQ(loaded.grid(), world.grid());

  auto again = scratch("round_again");
  save_world(again, loaded);
  World reloaded = load_world(again, testing::test_knowledge());
  EXPECT_EQ(reloaded.semantic(), loaded.semantic());
  EXPECT_EQ(reloaded.grid(), loaded.grid());
  EXPECT_EQ(read_file(folder / "semantic.yaml"), read_file(again / "semantic.yaml"));
  std::filesystem::remove_all(folder);
  std::filesystem::remove_all(again);
}

TEST(WorldFolder, LoadsTheDefaultKnowledgeAndTheArenaKnowledge) {
  auto folder = scratch("knowledge");
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / "knowledge.yaml",
                        "version: 1\ncategories:\n  - name: drink\n    parents: [grippable_object]\n"
                        "  - name: cola\n    parents: [drink]\n  - name: juice\n    parents: [drink]\n"
                        "  - name: fabric\n    parents: [grippable_object]\n");
  write_file_atomically(folder / "semantic.yaml", to_semantic_yaml(testing::test_home()));
  LoadedWorld loaded = load_world(folder);
  ASSERT_NE(loaded.knowledge, nullptr);
  EXPECT_TRUE(loaded.knowledge->is_a("cola", "drink"));
  EXPECT_TRUE(loaded.knowledge->find("sofa"));
  EXPECT_EQ(loaded.world.knowledge(), loaded.knowledge);
  EXPECT_EQ(loaded.world.objects({.category = "drink"}).size(), 2u);
  EXPECT_TRUE(loaded.world.grid().empty());  // no map.yaml
  EXPECT_FALSE(has_errors(loaded.world.validate()));
  std::filesystem::remove_all(folder);
}

TEST(WorldFolder, SavingWritesTheMapOnlyWhenItChanged) {
  auto folder = scratch("unchanged");
  World world(testing::test_home(), small_grid(), testing::test_knowledge());
  save_world(folder, world);
  auto written = std::filesystem::last_write_time(folder / "map.pgm");
  std::filesystem::last_write_time(folder / "map.pgm", written - std::chrono::hours(1));
  save_world(folder, world);
  EXPECT_EQ(std::filesystem::last_write_time(folder / "map.pgm"), written - std::chrono::hours(1));
  OccupancyGrid changed = small_grid();
  changed.set_state({5, 5}, CellState::occupied);
  ASSERT_TRUE(world.apply(UpdateRequest().set_grid(changed)).applied);
  save_world(folder, world);
  EXPECT_EQ(load_map(folder / "map.yaml"), changed);
  std::filesystem::remove_all(folder);
}

TEST(WorldFolder, KeepMapLeavesTheMapFilesAsTheyAreWhateverTheyHold) {
  auto folder = scratch("keep_map");
  World world(testing::test_home(), small_grid(), testing::test_knowledge());
  save_world(folder, world);
  write_file_atomically(folder / "map.pgm", "P5\n");  // another program halfway through writing it
  WorldSaveOptions keep;
  keep.keep_map = true;
  save_world(folder, world, keep);
  EXPECT_EQ(read_file(folder / "map.pgm"), "P5\n");
  save_world(folder, world);  // without it an unreadable map is replaced
  EXPECT_EQ(load_map(folder / "map.yaml"), small_grid());
  std::filesystem::remove_all(folder);
}

TEST(WorldFolder, AFailedSaveLeavesTheOldWorld) {
  auto folder = scratch("failed");
  World world(testing::test_home(), small_grid(), testing::test_knowledge());
  save_world(folder, world);
  std::string before = read_file(folder / "semantic.yaml");
  ASSERT_TRUE(world.apply(UpdateRequest().remove("towel_1")).applied);
  // A directory where the temporary file would go... is not possible to force portably;
  // instead make semantic.yaml's folder read-only, so the new file cannot be created.
  std::filesystem::permissions(folder, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  bool failed = false;
  try {
    save_world(folder, world);
  } catch (const std::exception&) {
    failed = true;
  }
  std::filesystem::permissions(folder, std::filesystem::perms::owner_all);
  if (::geteuid() != 0) {  // root writes anyway
    EXPECT_TRUE(failed);
    EXPECT_EQ(read_file(folder / "semantic.yaml"), before);
  }
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  }
  std::filesystem::remove_all(folder);
}

TEST(WorldFolder, ParseErrorsNameTheFileAndLine) {
  auto folder = scratch("errors");
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / "semantic.yaml", "rooms:\n  - id: a\n    outline: nonsense\n");
  try {
    (void)load_world(folder, testing::test_knowledge());
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, (folder / "semantic.yaml").string());
    EXPECT_EQ(error.where().line, 3u);
  }
  EXPECT_THROW((void)load_world(folder / "missing", testing::test_knowledge()), LoadError);
  std::filesystem::remove(folder / "semantic.yaml");
  EXPECT_THROW((void)load_world(folder, testing::test_knowledge()), LoadError);
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace errand::world
