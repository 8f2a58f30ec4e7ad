// The planner's rules for open_door: "open the door to the kitchen" ({"task": "open_door", "at":
// "kitchen"}), "open the door" (no place: the door of the room the robot stands in, when that
// room has only one), or a door by its name. The robot drives to the door, then opens it; the
// door is then open in the robot's belief. When a closed door is found in the way, the task
// planner inserts the step `opens_door` makes (open_door_in_the_way), if the type is served.
// Compiled into errand_planner (src/planner/CMakeLists.txt, from src/task_types/*/planning.cpp).
#include <algorithm>
#include <string>
#include <vector>

#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "open_door";

bool joins(const DoorInfo& door, const std::string& room) {
  return !room.empty() && (same_name(door.room_a, room) || same_name(door.room_b, room));
}

std::vector<DoorInfo> doors_of(const MapView& map, const std::string& room) {
  std::vector<DoorInfo> doors;
  for (auto& door : map.doors())
    if (joins(door, room)) doors.push_back(std::move(door));
  return doors;
}

std::string names_of(const std::vector<DoorInfo>& doors) {
  std::string names;
  for (std::size_t i = 0; i < doors.size(); ++i) {
    names += (i == 0 ? "the " : i + 1 == doors.size() ? " or the " : ", the ") + doors[i].name;
  }
  return names;
}

// The one door the frame means; otherwise refuses and returns nothing.
std::optional<DoorInfo> the_door(const language::Frame& frame, FramePlanning& planning) {
  const auto& map = planning.map();
  const auto& here = planning.belief().room;
  std::vector<DoorInfo> doors;
  if (!frame.at.empty()) {
    auto place = map.place(frame.at);
    if (!place) {
      planning.refuse(type, "unknown_place", "I do not know where the " + frame.at + " is");
      return std::nullopt;
    }
    if (place->kind == PlaceKind::location) {
      planning.refuse(type, "not_a_door", "the " + place->name + " is not a door I can open");
      return std::nullopt;
    }
    if (place->kind == PlaceKind::door) {
      for (auto& door : map.doors())
        if (same_name(door.name, place->name)) doors.push_back(std::move(door));
      if (doors.empty()) doors.push_back({place->name, "", ""});
    } else {
      doors = doors_of(map, place->name);
      // "The door to the kitchen" seen from the living room is the one between the two.
      std::vector<DoorInfo> on_the_way;
      std::copy_if(doors.begin(), doors.end(), std::back_inserter(on_the_way),
                   [&](const DoorInfo& door) { return joins(door, here) && !same_name(here, place->name); });
      if (!on_the_way.empty()) doors = on_the_way;
      if (doors.empty()) {
        planning.refuse(type, "no_door", "the " + place->name + " has no door I know of");
        return std::nullopt;
      }
    }
  } else {
    if (here.empty()) {
      planning.refuse(type, "which_door",
                      "I do not know which door you mean: I do not know which room I am in");
      return std::nullopt;
    }
    doors = doors_of(map, here);
    if (doors.empty()) {
      planning.refuse(type, "no_door", "there is no door in the " + here + " I know of");
      return std::nullopt;
    }
  }
  if (doors.size() > 1) {
    planning.refuse(type, "which_door", "which door do you mean: " + names_of(doors) + "?");
    return std::nullopt;
  }
  return doors.front();
}

// The step that opens that door, planned when asked and inserted when it shuts the robot's way.
tasks::TaskInfo open(const std::string& door) {
  tasks::TaskInfo info;
  info.type = type;
  info.location = door;
  return info;
}

void plan(const language::Frame& frame, FramePlanning& planning) {
  auto door = the_door(frame, planning);
  if (!door) return;
  if (!planning.go_to(door->name, "to open it", type)) return;
  planning.add_step(open(door->name));
  planning.belief().opened_doors.push_back(door->name);
}

std::string describe_frame(const language::Frame& frame) {
  return frame.at.empty() ? std::string("open the door here") : "open the door to the " + frame.at;
}

std::string describe(const tasks::TaskInfo& info) {
  return info.location.empty() ? std::string("open the door here") : "open the " + info.location;
}

void succeeded(const tasks::TaskInfo& info, const tasks::TaskStatus& status, RobotBelief& belief) {
  std::string door = info.location;
  for (const auto& [key, value] : status.results)
    if (key == "door" && door.empty()) door = value;
  if (!door.empty() && std::none_of(belief.opened_doors.begin(), belief.opened_doors.end(),
                                    [&](const std::string& known) { return same_name(known, door); }))
    belief.opened_doors.push_back(door);
}


}  // namespace

TaskRules open_door_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .succeeded = succeeded,
          .opens_door = open};
}

}  // namespace errand::planner::rules
