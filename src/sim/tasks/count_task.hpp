#pragma once
// count: counts what perception sees at `location` (default: the robot's room): parameter
// "what" = objects (filtered by `category` or `object`) or persons (filtered by `person`).
// The answer is the count of the ground truth as perceived (misses count as missing) and is
// said. Results: count, and one "id" per counted entity (and one "name" per counted object).

#include "errand/sim/sim_task.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

// "drinks", "objects", "persons": the plural the robot says, from the knowledge base.
inline std::string plural_of(const world::World& world, const std::string& category, bool persons) {
  if (category.empty()) return persons ? "people" : "objects";
  if (const auto& knowledge = world.knowledge()) {
    if (auto id = knowledge->find(category)) return knowledge->plural(*id);
  }
  return category;
}

class CountTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"what", tasks::ParameterType::text, "", "objects or persons; default: persons when a person is described, else objects"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    const std::string what = normalize_name(parameter("what", info.person.empty() ? "objects" : "persons"));
    persons_ = what == "persons" || what == "people" || what == "person";
    if (!persons_ && what != "objects" && what != "object") {
      return fail(tasks::Reason::bad_request, "I can count objects or persons, not '" + what + "'");
    }
    bool unknown = false;
    place_ = detail::inspected_place(body(), info.location.empty() ? info.person.at : info.location, unknown);
    if (unknown) return fail(tasks::Reason::not_found, "there is no place called '" + info.location + "'");
    if (!body().can_inspect(place_)) {
      return fail(tasks::Reason::out_of_reach, "I cannot see the " + body().world().name_of(place_) + " from here");
    }
    busy_for(body().config().perception_time, now);
    set_info("counting");
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    std::vector<std::string> counted;
    std::vector<std::string> names;
    if (persons_) {
      for (const world::Person* person : body().look_at_people(place_)) {
        if (body().person_matches(*person, detail::without_place(info().person))) counted.push_back(person->id);
      }
    } else {
      for (const world::Object* object : body().look_at_objects(place_)) {
        if (!body().object_matches(*object, info().object, info().category)) continue;
        counted.push_back(object->id);
        names.push_back(object->name);
      }
    }
    set_result("count", std::to_string(counted.size()));
    for (const auto& id : counted) add_result("id", id);
    for (const auto& name : names) add_result("name", name);
    std::string things = plural_of(body().world(), persons_ ? std::string() : info().category, persons_);
    if (!persons_ && !info().object.empty()) things = info().object;
    std::string sentence = "I counted " + std::to_string(counted.size()) + " " + things;
    if (!place_.empty()) sentence += " at the " + detail::display_name(body().world(), place_);
    body().say(sentence + ".");
    set_result("said", sentence + ".");
    succeed(sentence);
  }

 private:
  bool persons_ = false;
  std::string place_;
};

}  // namespace errand::sim
