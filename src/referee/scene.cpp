// Where the truth was and where the robot looked, for a replay on the map (scene.hpp).
#include "errand/referee/scene.hpp"

#include "set_up_rules.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace errand::referee {

namespace {

using Json = nlohmann::ordered_json;

// The skills that look (SetUpRules::looks): what they report is what the robot saw.
bool looks(const std::string& type) { return setup::set_up_rules_of(type).looks; }

Json whereabouts(const world::World& world, const std::string& id) {
  auto at = world.position_of(id);
  if (!at) return nullptr;
  std::string place;
  if (const auto* object = world.object(id)) place = object->placement.location;
  if (const auto* person = world.person(id)) place = person->location;
  const world::Room* room = world.room_of(id);
  return {{"x", at->x}, {"y", at->y}, {"at", place}, {"room", room == nullptr ? "" : room->id}};
}

std::string name_of(const world::World& world, const std::string& id) {
  if (const auto* object = world.object(id)) return object->name;
  if (const auto* person = world.person(id)) return person->name;
  return id;
}

// What a looking skill reported: "the cup", "Jane", "3 (apple, apple, pear)", or why nothing.
std::string what_was_seen(const sim::SkillRecord& skill) {
  if (!skill.succeeded) return skill.reason.empty() ? "nothing" : "nothing (" + skill.reason + ")";
  if (const auto* count = skill.result("count")) return *count;
  for (const char* key : {"object_name", "name", "person_id", "value"}) {
    if (const auto* value = skill.result(key)) return *value;
  }
  return "done";
}

}  // namespace

Json scene_json(const Scenario& scenario, const simulation::SimulationResult& result) {
  const world::World& before = scenario.truth;
  const world::World* after = result.robot ? &result.robot->ground_truth() : nullptr;
  Json truth = Json::array();
  auto add = [&](const char* kind, const std::string& id) {
    truth.push_back({{"kind", kind},
                     {"id", id},
                     {"name", name_of(before, id)},
                     {"before", whereabouts(before, id)},
                     {"after", after == nullptr ? Json(nullptr) : whereabouts(*after, id)}});
  };
  for (const auto& id : scenario.named_objects) add("object", id);
  for (const auto& id : scenario.named_people) add("person", id);

  Json looked = Json::array();
  if (result.robot) {
    for (const auto& skill : result.robot->skill_log()) {
      if (!looks(skill.info.type)) continue;
      // The planner names places as the map shows them ("dinner table"), not by id.
      std::optional<world::Point2> place;
      if (!skill.info.location.empty()) {
        if (auto found = before.find(skill.info.location)) place = before.position_of(found->id);
      }
      looked.push_back({{"task", skill.info.type},
                        {"time", skill.started},
                        {"at", skill.info.location},
                        {"x", place ? place->x : skill.end_pose.x},
                        {"y", place ? place->y : skill.end_pose.y},
                        {"succeeded", skill.succeeded},
                        {"saw", what_was_seen(skill)}});
    }
  }
  return {{"truth", truth}, {"looked", looked}};
}

}  // namespace errand::referee
