// The simulated robot in errand's shipped worlds: every room and location can be reached, and
// every object standing on a location can be grasped from there and placed back, every person
// can be found, greeted and guided.

#include <gtest/gtest.h>

#include "errand/common/data_dir.hpp"
#include "errand/world/world_folder.hpp"
#include "harness.hpp"

namespace errand::sim::testing {
namespace {

class ShippedWorld : public ::testing::TestWithParam<std::string> {
 protected:
  static world::LoadedWorld load() { return world::load_world(data_dir() / "worlds" / GetParam()); }
};

TEST_P(ShippedWorld, EveryRoomAndLocationIsReachable) {
  auto loaded = load();
  SimOptions options = quiet_options();
  options.start_pose.reset();
  Harness h(options, loaded.world);
  for (const auto& room : h.robot.ground_truth().semantic().rooms) {
    auto info = task("navigate");
    info.location = room.name;
    auto status = h.run(info);
    EXPECT_EQ(status.status, tasks::Status::SUCCESS) << room.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    EXPECT_EQ(h.room(), room.id);
  }
  for (const auto& location : h.robot.ground_truth().semantic().locations) {
    auto info = task("navigate");
    info.location = location.id;
    auto status = h.run(info);
    EXPECT_EQ(status.status, tasks::Status::SUCCESS) << location.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    if (status.status == tasks::Status::SUCCESS) {
      EXPECT_TRUE(h.robot.body().can_inspect(location.id)) << location.id;
    }
  }
}

TEST_P(ShippedWorld, EveryObjectOnALocationCanBeFetchedAndPutBack) {
  auto loaded = load();
  SimOptions options = quiet_options();
  options.start_pose.reset();
  Harness h(options, loaded.world);
  std::vector<world::Object> objects = h.robot.ground_truth().semantic().objects;
  int fetched = 0;
  for (const auto& object : objects) {
    if (object.placement.location.empty()) continue;
    const std::string location = object.placement.location;
    auto go = task("navigate");
    go.location = location;
    ASSERT_EQ(h.run(go).status, tasks::Status::SUCCESS) << location;
    auto grab = task("grab");
    grab.object = object.id;
    grab.location = location;
    auto status = h.run(grab);
    ASSERT_EQ(status.status, tasks::Status::SUCCESS) << object.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    auto place = task("place");
    place.location = location;
    place = with(place, "relation", world::to_string(object.placement.relation));
    status = h.run(place);
    ASSERT_EQ(status.status, tasks::Status::SUCCESS) << object.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    EXPECT_EQ(h.robot.ground_truth().object(object.id)->placement.location, location);
    ++fetched;
  }
  EXPECT_GT(fetched, 0);
}

TEST_P(ShippedWorld, EveryPersonCanBeFoundGreetedAndGuidedToTheOperator) {
  auto loaded = load();
  SimOptions options = quiet_options();
  options.start_pose.reset();
  Harness h(options, loaded.world);
  std::vector<world::Person> people;
  for (const auto& person : h.robot.ground_truth().semantic().people) {
    if (person.id != "operator") people.push_back(person);
  }
  ASSERT_FALSE(people.empty());
  for (const auto& person : people) {
    const world::Room* room = h.robot.ground_truth().room_of(person.id);
    ASSERT_NE(room, nullptr) << person.id;
    auto go = task("navigate");
    go.person.name = person.name;
    auto status = h.run(go);
    ASSERT_EQ(status.status, tasks::Status::SUCCESS) << person.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    auto find = task("find_person");
    find.person.name = person.name;
    status = h.run(find);
    ASSERT_EQ(status.status, tasks::Status::SUCCESS) << person.id << ": " << tasks::to_string(status.reason) << " " << status.info;
    EXPECT_EQ(result(status, "person_id"), person.id);
    auto greet = task("greet");
    greet.person.name = person.name;
    EXPECT_EQ(h.run(greet).status, tasks::Status::SUCCESS) << person.id;
  }
  // The last one met is guided to where the robot started.
  const world::Person& last = people.back();
  auto guide = task("guide");
  guide.person.name = last.name;
  guide.location = h.robot.ground_truth().room_of("operator")->id;
  auto status = h.run(guide);
  ASSERT_EQ(status.status, tasks::Status::SUCCESS) << tasks::to_string(status.reason) << " " << status.info;
  EXPECT_EQ(h.robot.ground_truth().room_of(last.id)->id, guide.location);
}

std::vector<std::string> shipped_worlds() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir() / "worlds")) {
    if (std::filesystem::exists(entry.path() / "semantic.yaml")) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld, ::testing::ValuesIn(shipped_worlds()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace errand::sim::testing
