// `errand world new` and `errand world segment`: a world from a recorded map (see
// docs/your-own-home.md).
//
//   errand world new --map ~/maps/flat/map.yaml --segment --out flat
//   errand world segment flat --replace
//
// `new` copies the Nav2 map (map.yaml + its image, read as map_server reads it) into a new world
// folder whose semantic layers start empty; with --segment they start with proposed rooms and
// the doors between them. `segment` proposes the rooms of an existing world. Both print what
// they wrote; exit 0, or 2 on bad input (a missing or unreadable image, a map without free
// space, a folder that already holds a world).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "command_errors.hpp"
#include "command_registry.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/world/room_segmentation.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct NewOptions {
  std::string map;
  std::string out;
  std::string name;
  bool segment = false;
  bool json = false;
  bool quiet = false;
};

struct SegmentOptions {
  std::string world;
  bool replace = false;
  bool json = false;
  bool quiet = false;
};

NewOptions& new_options() {
  static NewOptions shared;
  return shared;
}
SegmentOptions& segment_options() {
  static SegmentOptions shared;
  return shared;
}

// Progress through the work of `new` and `segment` on a large map: loading, the segmentation's
// stages, saving; the stage at hand is shown after the counts.
class StageProgress {
 public:
  StageProgress(const char* label, std::size_t stages, bool quiet) : progress_(label, stages, quiet) {}
  void begin(std::string_view stage) {
    if (started_) progress_.step();
    started_ = true;
    progress_.set_figure(std::string(stage));
  }
  // Segmentation options that report each stage here.
  errand::world::SegmentationOptions segmentation() {
    errand::world::SegmentationOptions options;
    options.on_stage = [this](std::string_view stage) { begin("segment: " + std::string(stage)); };
    return options;
  }
  void finish() {
    progress_.step();
    progress_.set_figure("done");
    progress_.finish();
  }

 private:
  errand::Progress progress_;
  bool started_ = false;
};

double percent(std::size_t part, std::size_t whole) {
  return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
}

void report(const std::string& folder, const errand::world::SemanticMap& map,
            const errand::world::OccupancyGrid& grid, const errand::world::Segmentation* segmentation,
            bool json) {
  if (json) {
    Json out = {
        {"world", folder},
        {"name", map.name},
        {"grid", {{"width", grid.width()}, {"height", grid.height()}, {"resolution", grid.resolution()}}},
        {"rooms", map.rooms.size()},
        {"doors", map.doors.size()}};
    if (segmentation != nullptr) {
      out["free_cells"] = segmentation->free_cells;
      out["free_cells_in_rooms"] = segmentation->free_cells_in_rooms;
      out["reason"] = segmentation->reason;
    }
    std::printf("%s\n", out.dump(2).c_str());
    return;
  }
  std::printf("wrote %s: grid %zu x %zu at %g m, %zu rooms, %zu doors", folder.c_str(), grid.width(),
              grid.height(), grid.resolution(), map.rooms.size(), map.doors.size());
  if (segmentation != nullptr) {
    std::printf(" (the rooms hold %.1f %% of the %zu free cells)",
                percent(segmentation->free_cells_in_rooms, segmentation->free_cells),
                segmentation->free_cells);
  }
  std::printf("\n");
  if (segmentation != nullptr && !segmentation->reason.empty()) {
    spdlog::info("note: {}", segmentation->reason);
  }
}

std::size_t free_cells(const errand::world::OccupancyGrid& grid) {
  std::size_t count = 0;
  for (std::size_t y = 0; y < grid.height(); ++y) {
    for (std::size_t x = 0; x < grid.width(); ++x)
      count += grid.state({x, y}) == errand::world::CellState::free ? 1 : 0;
  }
  return count;
}

// Locations keep standing where they stand: their room is the proposed room under them.
void reassign_rooms(errand::world::World& world) {
  auto map = world.semantic();
  for (auto& location : map.locations) {
    if (location.footprint.empty()) continue;
    auto at = location.footprint.size() >= 3 ? errand::world::interior_point(location.footprint)
                                             : errand::world::centroid(location.footprint);
    location.room.clear();
    for (const auto& room : map.rooms) {
      if (errand::world::covers(room.outline, at)) location.room = room.id;
    }
  }
  world = errand::world::World(std::move(map), world.grid(), world.knowledge());
}

int run_new(const NewOptions& options) {
  fs::path out = options.out;
  for (const char* file : {errand::world::semantic_file_name, errand::world::map_file_name}) {
    if (fs::exists(out / file)) {
      throw errand::LoadError(
          {(out / file).string(), 0, 0},
          "the folder already holds a world; choose another --out (errand never overwrites a world)");
    }
  }
  StageProgress progress("world new", 2 + (options.segment ? errand::world::segmentation_stages : 0), options.quiet);
  progress.begin("load the map");
  fs::path map_file = options.map;
  auto grid = errand::world::load_map(map_file);
  if (free_cells(grid) == 0) {
    throw errand::LoadError(
        {map_file.string(), 0, 0},
        "the map has no free space: no pixel is light enough to be floor (check negate and "
        "free_thresh, or that the image is the map and not its negative)");
  }
  errand::world::SemanticMap map;
  map.name = options.name.empty() ? fs::absolute(map_file).parent_path().filename().string() : options.name;
  std::optional<errand::world::Segmentation> segmentation;
  if (options.segment) {
    segmentation = errand::world::segment_rooms(grid, progress.segmentation());
    map.rooms = segmentation->rooms;
    map.doors = segmentation->doors;
  }
  errand::world::World world(std::move(map), std::move(grid));
  errand::world::WorldSaveOptions save;
  save.force_map = true;
  progress.begin("save");
  errand::world::save_world(out, world, save);
  progress.finish();
  report(out.string(), world.semantic(), world.grid(), segmentation ? &*segmentation : nullptr, options.json);
  return 0;
}

int run_segment(const SegmentOptions& options) {
  StageProgress progress("world segment", 2 + errand::world::segmentation_stages, options.quiet);
  progress.begin("load the world");
  auto loaded = errand::world::load_world(options.world);
  auto& world = loaded.world;
  if (world.grid().empty()) {
    throw errand::LoadError({(fs::path(options.world) / errand::world::map_file_name).string(), 0, 0},
                            "the world has no map to segment");
  }
  if (!world.semantic().rooms.empty() && !options.replace) {
    throw errand::LoadError({(fs::path(options.world) / errand::world::semantic_file_name).string(), 0, 0},
                            "the world already has " + std::to_string(world.semantic().rooms.size()) +
                                " rooms; give --replace to replace them and their doors with proposals");
  }
  auto segmentation = errand::world::segment_rooms(world.grid(), progress.segmentation());
  auto map = world.semantic();
  errand::world::avoid_taken_ids(segmentation, map);
  map.rooms = segmentation.rooms;
  map.doors = segmentation.doors;
  world = errand::world::World(std::move(map), world.grid(), loaded.knowledge);
  reassign_rooms(world);
  progress.begin("save");
  errand::world::save_world(options.world, world);
  progress.finish();
  report(options.world, world.semantic(), world.grid(), &segmentation, options.json);
  return 0;
}

void setup(CLI::App& root, int& exit_code) {
  CLI::App& group =
      errand::app::subcommand_group(root, "world", "Check, describe and build worlds (semantic maps)");

  auto* create = group.add_subcommand(
      "new", "Start a world from a Nav2 map (map.yaml + image); the semantic layers start empty");
  auto& no = new_options();
  create->add_option("--map", no.map, "The map's yaml file; its image path is read as map_server reads it")
      ->required();
  create->add_option("--out", no.out, "World folder to write (must not hold a world yet)")->required();
  create->add_option("--name", no.name, "The world's display name (default: the map's folder name)");
  create->add_flag("--segment", no.segment, "Propose rooms and the doors between them");
  create->add_flag("--json", no.json, "Print the report as JSON");
  create->add_flag("--quiet", no.quiet, "No progress on standard error");
  create->callback([&exit_code] { errand::app::guarded(exit_code, [] { return run_new(new_options()); }); });

  auto* segment = group.add_subcommand(
      "segment", "Propose the rooms of a world from its map (room_1, room_2 ... and doors)");
  auto& so = segment_options();
  segment->add_option("world", so.world, "World folder")->required();
  segment->add_flag("--replace", so.replace, "Replace the rooms and doors the world has");
  segment->add_flag("--json", so.json, "Print the report as JSON");
  segment->add_flag("--quiet", so.quiet, "No progress on standard error");
  segment->callback(
      [&exit_code] { errand::app::guarded(exit_code, [] { return run_segment(segment_options()); }); });
}

}  // namespace

ERRAND_COMMAND(world_new, setup);
