// The planner's rules for place: "put the cup on the table", "release it in the kitchen" (on a
// surface of that room, where such things are kept if one of them is there). What a search just
// found is taken first.
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "place";


// The surface of `room` to put `thing` on: where such things are usually kept, else the first.
std::string surface_in_room(const MapView& map, const std::string& room, const std::string& thing) {
  for (const auto& usual : map.usual_places(thing)) {
    auto place = map.place(usual);
    if (place && place->kind == PlaceKind::location && same_name(place->room, room)) return place->name;
  }
  auto surfaces = map.surfaces_in(room);
  return surfaces.empty() ? std::string{} : surfaces.front();
}

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (frame.on.empty()) {
    planning.refuse(type, "no_destination", "I was not told where to put " + with_article(named_thing(frame)));
    return;
  }
  planning.take_what_was_found(frame, type);
  auto on = frame.on;
  std::string note;
  if (auto place = planning.map().place(on); place && place->kind == PlaceKind::room) {
    auto surface = surface_in_room(planning.map(), place->name, named_thing(frame));
    if (!surface.empty()) {
      note = "in the " + place->name + ": on the " + surface;
      on = surface;
    }
  }
  if (!planning.go_to(on, "the place needs the robot at the " + on, type)) return;
  tasks::TaskInfo info;
  info.type = type;
  info.object = frame.object;
  info.category = frame.category;
  info.location = on;
  planning.add_step(std::move(info), StepOrigin::command, note);
  planning.belief().holding.clear();
}

std::string describe_frame(const language::Frame& frame) {
  return "put " + thing_of(frame.object, frame.category) + place_phrase("on", frame.on);
}

std::string describe(const tasks::TaskInfo& info) {
  return "put " + thing_of(info.object, info.category) + place_phrase("on", info.location);
}

std::string puts_at(const language::Frame& frame) { return frame.on; }

}  // namespace

TaskRules place_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .hand = Hand::puts_down,
          .puts_at = puts_at,
          .carries_quantities = true,
          .doing = "putting"};
}

}  // namespace errand::planner::rules

namespace errand::planner {

tasks::TaskInfo inserted::put_on(const std::string& object, const std::string& place) {
  tasks::TaskInfo info;
  info.type = rules::type;
  info.object = object;
  info.location = place;
  return info;
}

}  // namespace errand::planner
