#pragma once
// Small helpers the sim tasks share: names for sentences, and the results that describe an
// object or a person the robot saw.

#include <string>
#include <vector>

#include "errand/common/text.hpp"
#include "errand/sim/body.hpp"
#include "errand/tasks/messages.hpp"
#include "errand/world/object_measure.hpp"

namespace errand::sim::detail {

inline std::string display_name(const world::World& world, const std::string& id) {
  std::string name = world.name_of(id);
  return name.empty() ? id : name;
}

// "the cup" / "a drink" / "something": how the robot speaks of what it was asked for.
inline std::string wanted(const tasks::TaskInfo& info) {
  if (!info.object.empty()) return "the " + info.object;
  if (!info.category.empty()) return "a " + info.category;
  return "something";
}

inline std::vector<tasks::Parameter> object_results(const world::World& world, const world::Object& object) {
  std::vector<tasks::Parameter> results{{"object_id", object.id}, {"object_name", object.name},
                                        {"category", object.category}};
  if (!object.placement.location.empty()) {
    results.push_back({"location", object.placement.location});
    results.push_back({"relation", world::to_string(object.placement.relation)});
  }
  if (const world::Room* room = world.room_of(object.id)) results.push_back({"room", room->id});
  if (auto where = world.position_of(object.id)) {
    results.push_back({"x", std::to_string(where->x)});
    results.push_back({"y", std::to_string(where->y)});
  }
  return results;
}

inline std::vector<tasks::Parameter> person_results(const RobotBody& body, const world::Person& person,
                                                    bool name_known) {
  std::vector<tasks::Parameter> results{{"person_id", person.id}};
  std::string name = body.learned_name(person.id);
  if (name.empty() && name_known) name = person.name;
  if (!name.empty()) results.push_back({"name", name});
  if (!person.pose.empty()) results.push_back({"pose", person.pose});
  if (!person.gesture.empty()) results.push_back({"gesture", person.gesture});
  if (const world::Room* room = body.world().room_of(person.id)) results.push_back({"room", room->id});
  results.push_back({"x", std::to_string(person.position.x)});
  results.push_back({"y", std::to_string(person.position.y)});
  return results;
}

// The person description without its place: used once the robot already looks at that place.
inline tasks::PersonDescription without_place(tasks::PersonDescription description) {
  description.at.clear();
  return description;
}

// Where to look: the task's location, else the person's `at`, resolved to an id; `unknown` is
// set when a place was given that the world does not know.
inline std::string inspected_place(const RobotBody& body, const std::string& word, bool& unknown) {
  unknown = false;
  if (word.empty() || same_name(word, "here")) return {};
  std::string id = body.place_id(word);
  unknown = id.empty();
  return id;
}

// Of what is seen, the object meant: `except` (a name) and whatever stands at `not_at` (a
// location's id or name: where the thing is to go) left out, `pick` ("heaviest", ...) compared by
// the world's measure, else the first match (perception may take a wrong one for it).
inline const world::Object* chosen_object(RobotBody& body, std::vector<const world::Object*> seen,
                                          const tasks::TaskInfo& info, const std::string& pick_said,
                                          const std::string& except, const std::string& not_at = {}) {
  if (!except.empty()) {
    std::erase_if(seen, [&](const world::Object* object) { return same_name(object->name, except); });
  }
  if (!not_at.empty()) {
    const auto place = body.world().find(not_at, world::EntityKind::location);
    const std::string id = place ? place->id : not_at;
    std::erase_if(seen, [&](const world::Object* object) { return object->placement.location == id; });
  }
  const std::string pick = normalize_name(pick_said);
  if (pick.empty()) return body.recognise_object(seen, info.object, info.category);
  if (!world::is_measured_property(pick)) return nullptr;
  const world::Object* best = nullptr;
  double best_value = 0.0;
  for (const world::Object* object : seen) {
    if (!body.object_matches(*object, info.object, info.category)) continue;
    auto value = world::measure_for(pick, *object);
    if (!value) continue;
    if (!best || (world::largest_wins(pick) ? *value > best_value : *value < best_value)) {
      best = object;
      best_value = *value;
    }
  }
  return best;
}

}  // namespace errand::sim::detail
