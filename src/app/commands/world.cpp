// `errand world ...`: check and describe world folders (map.yaml + image + semantic.yaml +
// optional knowledge.yaml, see docs/world-format.md).
//
//   errand world check data/worlds/home     (prints "error|warning <id> <code>: message"; exit 1 on errors)
//   errand world info data/worlds/home      (a readable summary)
//   errand world info --json data/worlds/home
//
// Other command files add more subcommands to the same `world` group.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "command_registry.hpp"
#include "errand/common/error.hpp"
#include "errand/world/room_categories.hpp"
#include "errand/world/world_folder.hpp"

namespace {

using errand::world::World;
using Json = nlohmann::ordered_json;

struct WorldOptions {
  std::string folder;
  bool json = false;
};

WorldOptions& check_options() {
  static WorldOptions shared;
  return shared;
}
WorldOptions& info_options() {
  static WorldOptions shared;
  return shared;
}

std::string room_name(const World& world, const std::string& id) {
  const errand::world::Room* room = world.room_of(id);
  return room == nullptr ? std::string() : room->id;
}

int run_check(const WorldOptions& options) {
  auto loaded = errand::world::load_world(options.folder);
  auto diagnostics = loaded.world.validate();
  std::size_t errors = 0;
  for (const auto& d : diagnostics) errors += d.severity == errand::Severity::error ? 1 : 0;
  // What the furniture says about rooms whose category does not say it: hints, not problems.
  auto suggestions = errand::world::suggest_room_categories(loaded.world);
  if (options.json) {
    Json list = Json::array();
    for (const auto& d : diagnostics) {
      list.push_back({{"severity", errand::to_string(d.severity)}, {"entity", d.entity}, {"code", d.code}, {"message", d.message}});
    }
    Json hints = Json::array();
    for (const auto& s : suggestions) hints.push_back({{"room", s.room}, {"category", s.category}, {"because", s.because}});
    Json out = {{"world", options.folder},   {"errors", errors}, {"warnings", diagnostics.size() - errors},
                {"diagnostics", list},        {"suggestions", hints}};
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    for (const auto& d : diagnostics) {
      std::printf("%s %s %s: %s\n", errand::to_string(d.severity).c_str(), d.entity.empty() ? "-" : d.entity.c_str(),
                  d.code.c_str(), d.message.c_str());
    }
    for (const auto& s : suggestions) {
      std::string because;
      for (const auto& id : s.because) because += (because.empty() ? "" : ", ") + id;
      std::printf("hint %s room_category: its furniture (%s) says %s\n", s.room.c_str(), because.c_str(), s.category.c_str());
    }
    spdlog::warn("{}: {} errors, {} warnings", options.folder, errors, diagnostics.size() - errors);
  }
  return errors > 0 ? 1 : 0;
}

Json points_json(const std::vector<errand::world::Point2>& points) {
  Json list = Json::array();
  for (const auto& p : points) list.push_back({p.x, p.y});
  return list;
}

Json info_json(const World& world) {
  const auto& map = world.semantic();
  Json out;
  out["name"] = map.name;
  out["revision"] = world.revision();
  if (world.grid().empty()) {
    out["grid"] = nullptr;
  } else {
    const auto& grid = world.grid();
    out["grid"] = {{"width", grid.width()}, {"height", grid.height()}, {"resolution", grid.resolution()},
                   {"origin", {grid.origin().x, grid.origin().y, grid.origin().yaw}}};
  }
  Json rooms = Json::array();
  for (const auto& r : map.rooms) {
    rooms.push_back({{"id", r.id}, {"name", r.name}, {"category", r.category}, {"synonyms", r.synonyms},
                     {"area", errand::world::area(r.outline)}, {"outline", points_json(r.outline)}});
  }
  Json doors = Json::array();
  for (const auto& d : map.doors) {
    doors.push_back({{"id", d.id}, {"name", d.name}, {"category", d.category}, {"rooms", {d.room_a, d.room_b}},
                     {"open", d.open}, {"passage", points_json(d.passage)}});
  }
  Json locations = Json::array();
  for (const auto& l : map.locations) {
    Json volumes = Json::array();
    for (auto v : l.volumes) volumes.push_back(errand::world::to_string(v));
    locations.push_back({{"id", l.id}, {"name", l.name}, {"category", l.category}, {"synonyms", l.synonyms},
                         {"room", room_name(world, l.id)}, {"placeable", l.placeable}, {"volumes", volumes}});
  }
  Json objects = Json::array();
  for (const auto& o : map.objects) {
    Json object = {{"id", o.id}, {"name", o.name}, {"category", o.category}, {"room", room_name(world, o.id)}};
    if (!o.placement.location.empty()) {
      object["location"] = o.placement.location;
      object["relation"] = errand::world::to_string(o.placement.relation);
    }
    if (auto at = world.position_of(o.id)) object["position"] = {at->x, at->y};
    if (o.size) object["size"] = {o.size->length, o.size->width, o.size->height};
    if (o.weight) object["weight"] = *o.weight;
    objects.push_back(object);
  }
  Json people = Json::array();
  for (const auto& p : map.people) {
    Json clothing = Json::array();
    for (const auto& c : p.clothing) clothing.push_back({{"color", c.color}, {"garment", c.garment}});
    Json person = {{"id", p.id}, {"name", p.name}, {"category", p.category}, {"room", room_name(world, p.id)},
                   {"pose", p.pose}, {"gesture", p.gesture}, {"clothing", clothing},
                   {"position", {p.position.x, p.position.y, p.position.yaw}}};
    if (!p.location.empty()) person["location"] = p.location;
    people.push_back(person);
  }
  out["rooms"] = rooms;
  out["doors"] = doors;
  out["locations"] = locations;
  out["objects"] = objects;
  out["people"] = people;
  return out;
}

void print_info(const World& world, const std::string& folder) {
  const auto& map = world.semantic();
  std::printf("world %s%s%s (revision %llu)\n", folder.c_str(), map.name.empty() ? "" : ": ", map.name.c_str(),
              static_cast<unsigned long long>(world.revision()));
  if (world.grid().empty()) {
    std::printf("grid: none\n");
  } else {
    const auto& g = world.grid();
    std::printf("grid: %zu x %zu cells at %.3g m, origin (%g, %g, %g)\n", g.width(), g.height(), g.resolution(),
                g.origin().x, g.origin().y, g.origin().yaw);
  }
  std::printf("%zu rooms, %zu doors, %zu locations, %zu objects, %zu people\n", map.rooms.size(), map.doors.size(),
              map.locations.size(), map.objects.size(), map.people.size());
  for (const auto& room : map.rooms) {
    std::printf("\n%s [%s] (%s, %.1f m2)\n", room.name.c_str(), room.id.c_str(), room.category.c_str(),
                errand::world::area(room.outline));
    for (const auto& link : world.room_links(room.id)) {
      std::printf("  door %s to %s%s\n", link.door.c_str(), link.room.c_str(), link.open ? "" : " (closed)");
    }
    for (const auto* location : world.locations({.room = room.id})) {
      std::printf("  %s [%s] %s%s\n", location->name.c_str(), location->id.c_str(), location->category.c_str(),
                  location->placeable ? " (placeable)" : "");
      for (const auto* object : world.objects({.location = location->id})) {
        std::printf("    %s %s [%s] %s\n", errand::world::to_string(object->placement.relation), object->name.c_str(),
                    object->id.c_str(), object->category.c_str());
      }
    }
    for (const auto* object : world.objects({.room = room.id})) {
      if (object->placement.location.empty()) {
        std::printf("  object %s [%s] %s on the floor\n", object->name.c_str(), object->id.c_str(), object->category.c_str());
      }
    }
    for (const auto* person : world.people({.room = room.id})) {
      std::printf("  person %s [%s]%s%s%s%s\n", person->name.c_str(), person->id.c_str(), person->pose.empty() ? "" : " ",
                  person->pose.c_str(), person->gesture.empty() ? "" : " ", person->gesture.c_str());
    }
  }
  bool header = false;
  for (const auto& location : map.locations) {
    if (world.room_of(location.id) != nullptr) continue;
    if (!header) std::printf("\noutside the rooms\n");
    header = true;
    std::printf("  %s [%s] %s\n", location.name.c_str(), location.id.c_str(), location.category.c_str());
  }
}

void setup(CLI::App& root, int& exit_code) {
  CLI::App& group = errand::app::subcommand_group(root, "world", "Check, describe and build worlds (semantic maps)");

  auto* check = group.add_subcommand("check", "Validate a world folder: prints 'error|warning <id> <code>: message', exit 1 on errors");
  check->add_option("world", check_options().folder, "World folder")->required();
  check->add_flag("--json", check_options().json, "Print JSON instead of lines");
  check->callback([&exit_code] { exit_code = run_check(check_options()); });

  auto* info = group.add_subcommand("info", "Summarize a world folder: rooms, doors, locations, objects, people");
  info->add_option("world", info_options().folder, "World folder")->required();
  info->add_flag("--json", info_options().json, "Print JSON instead of a summary");
  info->callback([&exit_code] {
    auto loaded = errand::world::load_world(info_options().folder);
    if (info_options().json) std::printf("%s\n", info_json(loaded.world).dump(2).c_str());
    else print_info(loaded.world, info_options().folder);
    exit_code = 0;
  });
}

}  // namespace

ERRAND_COMMAND(world, setup);
