#pragma once
// A small world folder and a studio serving it on an ephemeral loopback port, for the API tests.

#include <gtest/gtest.h>
#include <httplib.h>
#include <unistd.h>

#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "errand/studio/studio_server.hpp"
#include "errand/world/world_folder.hpp"
#include "temp_folders.hpp"

namespace errand::studio::testing {

// Two rooms joined by a door, a table with a cup on it and a person, on a 10 x 8 m grid.
inline world::SemanticMap small_home() {
  world::SemanticMap map;
  map.name = "test home";
  map.rooms.push_back({.id = "kitchen", .name = "kitchen", .category = "kitchen",
                       .outline = {{0, 0}, {5, 0}, {5, 8}, {0, 8}}});
  map.rooms.push_back({.id = "living_room", .name = "living room", .category = "living room",
                       .outline = {{5, 0}, {10, 0}, {10, 8}, {5, 8}}});
  map.doors.push_back({.id = "kitchen_door", .name = "kitchen door", .room_a = "kitchen", .room_b = "living_room",
                       .passage = {{5, 3.5}, {5, 4.5}}});
  map.locations.push_back({.id = "table", .name = "table", .category = "table", .room = "kitchen",
                           .footprint = {{1, 1}, {2, 1}, {2, 2}, {1, 2}}, .placeable = true,
                           .volumes = {world::Relation::on}});
  map.objects.push_back({.id = "cup", .name = "cup", .category = "cup",
                         .placement = {.location = "table", .relation = world::Relation::on, .position = std::nullopt}});
  map.people.push_back({.id = "jane", .name = "Jane", .position = {7, 4, 0}, .location = ""});
  return map;
}

inline world::OccupancyGrid small_grid() {
  world::OccupancyGrid grid(200, 160, 0.05, {0, 0, 0}, world::free_cell);
  for (std::size_t x = 0; x < grid.width(); ++x) {
    grid.set_state({x, 0}, world::CellState::occupied);
    grid.set_state({x, grid.height() - 1}, world::CellState::occupied);
  }
  return grid;
}

inline std::filesystem::path fresh_folder(const std::string& name) {
  static int counter = 0;
  auto folder = std::filesystem::temp_directory_path() /
                ("errand_studio_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  errand::testing::remove_at_exit(folder);
  return folder;
}

inline std::filesystem::path write_small_world(const std::string& name) {
  auto folder = fresh_folder(name);
  world::save_world(folder / "world", world::World(small_home(), small_grid()));
  // The arena's own categories, as a real world folder ships them.
  std::ofstream(folder / "world" / world::knowledge_file_name)
      << "version: 1\ncategories:\n  - name: cup\n    parents: [grippable_object]\n";
  return folder / "world";
}

// Runs a StudioServer on its own thread for the lifetime of the object.
class RunningStudio {
 public:
  explicit RunningStudio(StudioOptions options, std::unique_ptr<CommandService> commands = nullptr)
      : server_(std::move(options), std::move(commands)) {
    port_ = server_.bind();
    thread_ = std::thread([this] { server_.run(); });
  }
  ~RunningStudio() {
    server_.stop();
    thread_.join();
  }
  RunningStudio(const RunningStudio&) = delete;
  RunningStudio& operator=(const RunningStudio&) = delete;

  [[nodiscard]] int port() const { return port_; }
  [[nodiscard]] httplib::Client client(const std::string& token = "") const {
    httplib::Client client("127.0.0.1", port_);
    client.set_read_timeout(20);
    if (!token.empty()) client.set_bearer_token_auth(token.c_str());
    return client;
  }

 private:
  StudioServer server_;
  int port_ = 0;
  std::thread thread_;
};

}  // namespace errand::studio::testing
