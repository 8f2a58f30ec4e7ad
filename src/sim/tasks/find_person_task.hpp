#pragma once
// find_person: looks for a person matching `person` (name, gesture, pose, clothing) at
// `person.at` or `location` (default: the robot's room). The nearest match wins. Results:
// person_id, name (when asked for by name or learned), pose, gesture, room, x, y.

#include <algorithm>

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

// Shared by the person tasks: the nearest person in view that matches, or nullptr.
inline const world::Person* nearest_matching_person(RobotBody& body, const std::string& place,
                                                    const tasks::PersonDescription& description) {
  if (description.me) {
    // The operator is not among the people perception reports; they are known to be "me".
    const world::Person* me = body.world().person("operator");
    return me && body.distance_to_person(*me) <= 3.0 * body.config().reach ? me : nullptr;
  }
  const world::Person* best = nullptr;
  for (const world::Person* person : body.look_at_people(place)) {
    if (!body.person_matches(*person, detail::without_place(description))) continue;
    if (!best || body.distance_to_person(*person) < body.distance_to_person(*best)) best = person;
  }
  return best;
}

// Looks at `place` for the person described, over the perception time; the task's step calls
// look() and gets the person or a failure.
class PersonLookingTask : public SimTask {
 public:
  using SimTask::SimTask;

 protected:
  // Validates where to look and starts looking; false when the task already failed.
  bool start_looking(const tasks::TaskInfo& info, double now) {
    bool unknown = false;
    const std::string& word = !info.person.at.empty() ? info.person.at : info.location;
    place_ = detail::inspected_place(body(), word, unknown);
    if (unknown) {
      fail(tasks::Reason::not_found, "there is no place called '" + word + "'");
      return false;
    }
    if (!body().can_inspect(place_)) {
      fail(tasks::Reason::out_of_reach, "I cannot see the " + body().world().name_of(place_) + " from here");
      return false;
    }
    busy_for(body().config().perception_time, now);
    return true;
  }
  const world::Person* look(const tasks::PersonDescription& description) {
    const world::Person* person = nearest_matching_person(body(), place_, description);
    if (!person) fail(tasks::Reason::not_found, "I did not find the person");
    return person;
  }

 private:
  std::string place_;
};

class FindPersonTask : public PersonLookingTask {
 public:
  using PersonLookingTask::PersonLookingTask;

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    if (start_looking(info, now)) set_info("looking for the person");
  }
  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    const world::Person* person = look(info().person);
    if (!person) return;
    for (auto& result : detail::person_results(body(), *person, !info().person.name.empty())) {
      set_result(result.key, result.value);
    }
    succeed("I found " + (info().person.name.empty() ? std::string("the person") : info().person.name));
  }
};

}  // namespace errand::sim
