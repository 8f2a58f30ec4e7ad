// The referee's set-up for open_door: the door is shut in the truth first, so the check cannot
// hold before the robot moves; it must be open at the end. Compiled into errand_referee
// (src/referee/CMakeLists.txt, from src/task_types/*/set_up.cpp).
#include "scenario_builder.hpp"

namespace errand::referee::setup {
namespace {

// "Open the door to the kitchen": the door between the room the robot is in and the kitchen,
// or the kitchen's only door; "open the door": the only door of the room the robot is in. The
// door is closed in the ground truth first, so the check cannot hold before the run. Which
// door is meant must be clear: otherwise the frame is reported as not checked.
std::string set_up(ScenarioBuilder& builder, const Frame& frame) {
  auto& truth = builder.ground_truth();
  const auto here = builder.robot_room();
  const auto at = builder.place_id_of(frame.at);
  std::vector<const world::Door*> doors;
  auto joins = [](const world::Door& door, const std::string& room) {
    return !room.empty() && (door.room_a == room || door.room_b == room);
  };
  if (const world::Door* door = truth.door(at)) {
    doors.push_back(door);
  } else if (!frame.at.empty() && truth.room(at) == nullptr) {
    return "'" + frame.at + "' is not a door or a room";
  } else {
    const std::string room = frame.at.empty() ? here : at;
    for (const auto& door : truth.semantic().doors)
      if (joins(door, room)) doors.push_back(&door);
    if (!frame.at.empty() && at != here) {
      std::vector<const world::Door*> on_the_way;
      for (const auto* door : doors)
        if (joins(*door, here)) on_the_way.push_back(door);
      if (!on_the_way.empty()) doors = on_the_way;
    }
  }
  if (doors.size() != 1) {
    builder.leave_unchecked(frame, doors.empty() ? "no door there" : "which door is meant is not clear");
    return {};
  }
  const std::string id = doors.front()->id;  // the update below rebuilds the doors
  const std::string name = truth.name_of(id);
  world::UpdateRequest update;
  update.set_door_open(id, false);
  if (!truth.apply(update).applied) return "the " + name + " cannot be closed";
  builder.check_that(CheckKind::door_opened, frame, "the " + name).place_id = id;
  builder.robot_goes_to(name);
  return {};
}

}  // namespace

SetUpRules open_door_set_up() { return {.type = "open_door", .set_up_by = set_up, .evidence = door_opened}; }

}  // namespace errand::referee::setup
