// `errand world import-robocup` and `errand world generate`: build world folders from
// RoboCup@Home arena data or procedurally (see docs/arena-import.md).
//
//   errand world import-robocup data/arenas/incheon2026 --rooms data/arenas/incheon2026/location_rooms.json --out my_world
//   errand world generate --rooms 1000 --seed 7 --objects 5000 --people 50 --out big_home
//
// Both print what they wrote and the notes on what was repaired or inferred (stderr), validate
// the result and exit 0 when it is valid, 1 when validation found errors, 2 on bad input.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "command_registry.hpp"
#include "errand/arena/home_generator.hpp"
#include "errand/arena/robocup_import.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/room_segmentation.hpp"
#include "errand/world/world.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using Json = nlohmann::ordered_json;

struct ImportOptions {
  std::string arena;
  std::string rooms_file;
  std::string out;
  std::string map;    // a recorded Nav2 map: the arena's entities go onto it unplaced
  bool segment = false;
  bool json = false;
};

struct GenerateCommandOptions {
  std::size_t rooms = 8;
  std::uint64_t seed = 1;
  std::optional<std::size_t> objects;
  std::optional<std::size_t> people;
  std::string out;
  bool json = false;
  bool quiet = false;
};

ImportOptions& import_options() {
  static ImportOptions shared;
  return shared;
}
GenerateCommandOptions& generate_options() {
  static GenerateCommandOptions shared;
  return shared;
}

// Validates against the default knowledge base plus the home's own categories, writes the
// folder, and reports. Returns the exit code.
int write_and_report(const errand::arena::HomeWorld& home, const std::string& out, bool json,
                     errand::Progress* progress = nullptr) {
  auto stage = [progress](const char* name) {
    if (progress == nullptr) return;
    progress->step();
    progress->set_figure(name);
  };
  stage("check");
  auto knowledge = std::make_shared<const errand::knowledge::KnowledgeBase>(
      errand::knowledge::KnowledgeBase::load_default().extended(home.categories));
  auto diagnostics = errand::world::validate(home.map, knowledge.get());
  stage("write");
  errand::arena::write_home_world(out, home);
  if (progress != nullptr) {
    progress->step();
    progress->set_figure("done");
    progress->finish();
  }
  std::size_t errors = 0;
  for (const auto& d : diagnostics) errors += d.severity == errand::Severity::error ? 1 : 0;
  const auto& map = home.map;
  if (json) {
    Json notes = Json::array();
    for (const auto& n : home.notes) {
      notes.push_back({{"entity", n.entity}, {"code", n.code}, {"message", n.message}, {"where", n.where.to_string()}});
    }
    Json problems = Json::array();
    for (const auto& d : diagnostics) {
      problems.push_back({{"severity", errand::to_string(d.severity)}, {"entity", d.entity}, {"code", d.code}, {"message", d.message}});
    }
    Json report = {{"world", out},
                   {"name", map.name},
                   {"rooms", map.rooms.size()},
                   {"doors", map.doors.size()},
                   {"locations", map.locations.size()},
                   {"objects", map.objects.size()},
                   {"people", map.people.size()},
                   {"unplaced", {{"rooms", map.unplaced.rooms.size()}, {"locations", map.unplaced.locations.size()},
                                 {"objects", map.unplaced.objects.size()}}},
                   {"categories", home.categories.size()},
                   {"grid", {{"width", home.grid.width()}, {"height", home.grid.height()}, {"resolution", home.grid.resolution()}}},
                   {"notes", notes},
                   {"diagnostics", problems}};
    std::printf("%s\n", report.dump(2).c_str());
  } else {
    for (const auto& n : home.notes) {
      std::string where = n.where.file.empty() ? std::string() : n.where.to_string() + ": ";
      spdlog::info("note: {}{}", where, n.message);
    }
    for (const auto& d : diagnostics) {
      spdlog::info("{} {} {}: {}", errand::to_string(d.severity), d.entity.empty() ? "-" : d.entity, d.code,
                   d.message);
    }
    std::printf("wrote %s: %zu rooms, %zu doors, %zu locations, %zu objects, %zu people, %zu categories; grid %zu x %zu at %g m\n",
                out.c_str(), map.rooms.size(), map.doors.size(), map.locations.size(), map.objects.size(),
                map.people.size(), home.categories.size(), home.grid.width(), home.grid.height(), home.grid.resolution());
    if (!map.unplaced.empty()) {
      std::printf("unplaced, to place in the studio: %zu rooms, %zu locations, %zu objects\n", map.unplaced.rooms.size(),
                  map.unplaced.locations.size(), map.unplaced.objects.size());
    }
  }
  return errors > 0 ? 1 : 0;
}

// The arena's entities unplaced on a recorded map, with the map's proposed rooms when asked.
errand::arena::HomeWorld on_recorded_map(errand::arena::HomeWorld home, const std::string& map_file, bool segment) {
  auto grid = errand::world::load_map(map_file);
  std::optional<errand::world::Segmentation> proposal;
  if (segment) proposal = errand::world::segment_rooms(grid);
  home = errand::arena::onto_recorded_map(std::move(home), std::move(grid));
  if (proposal) {
    errand::world::avoid_taken_ids(*proposal, home.map);
    home.map.rooms = std::move(proposal->rooms);
    home.map.doors = std::move(proposal->doors);
    if (!proposal->reason.empty()) home.notes.push_back({errand::Severity::warning, "", "segmentation", proposal->reason, {}});
  }
  return home;
}

void setup(CLI::App& root, int& exit_code) {
  CLI::App& group = errand::app::subcommand_group(root, "world", "Check, describe and build worlds (semantic maps)");

  auto* import = group.add_subcommand("import-robocup", "Build a world folder from RoboCup@Home arena data (names.md, maps/, objects/)");
  auto& io = import_options();
  import->add_option("arena", io.arena, "Arena folder with names/names.md, maps/room_names.md, maps/location_names.md, objects/objects.md")
      ->required();
  import->add_option("--rooms", io.rooms_file, "JSON file {\"rooms\": {\"kitchen\": [\"sink\", ...]}}: which room each location is in");
  import->add_option("--out", io.out, "World folder to write")->required();
  import->add_option("--map", io.map,
                     "A map the robot recorded (Nav2 map.yaml): the arena's rooms, furniture and objects go onto it "
                     "unplaced, to be placed in the studio");
  import->add_flag("--segment", io.segment, "With --map: propose the map's rooms and doors too");
  import->add_flag("--json", io.json, "Print the report as JSON");
  import->callback([&exit_code] {
    const auto& options = import_options();
    std::optional<std::filesystem::path> rooms;
    if (!options.rooms_file.empty()) rooms = options.rooms_file;
    if (options.segment && options.map.empty()) throw CLI::ValidationError("--segment", "needs --map");
    auto home = errand::arena::import_robocup(options.arena, rooms);
    if (!options.map.empty()) home = on_recorded_map(std::move(home), options.map, options.segment);
    exit_code = write_and_report(home, options.out, options.json);
  });

  auto* generate = group.add_subcommand("generate", "Generate a procedural home (tests, benchmarks), the same for the same seed");
  auto& go = generate_options();
  generate->add_option("--rooms", go.rooms, "Number of rooms (1 to 10000)")->required()->check(CLI::Range(std::size_t{1}, errand::arena::max_generated_rooms));
  generate->add_option("--seed", go.seed, "Seed; the same seed gives the same home");
  generate->add_option("--objects", go.objects, "Number of objects (default 3 per room, at most 100000)")
      ->check(CLI::Range(std::size_t{0}, errand::arena::max_generated_objects));
  generate->add_option("--people", go.people, "Number of people (default one per 4 rooms)")
      ->check(CLI::Range(std::size_t{0}, errand::arena::max_generated_people));
  generate->add_option("--out", go.out, "World folder to write")->required();
  generate->add_flag("--json", go.json, "Print the report as JSON");
  generate->add_flag("--quiet", go.quiet, "No progress on standard error");
  generate->callback([&exit_code] {
    const auto& options = generate_options();
    errand::arena::GenerateOptions generate_options{options.rooms, options.seed, options.objects, options.people};
    // Three stages: generate, check, write (a home of 10 000 rooms takes a few seconds).
    errand::Progress progress("world generate", 3, options.quiet);
    progress.set_figure("generate");
    exit_code = write_and_report(errand::arena::generate_home(generate_options), options.out, options.json, &progress);
  });
}

}  // namespace

ERRAND_COMMAND(world_import, setup);
