#pragma once
// find_person: looks for a person matching `person` (name, gesture, pose, clothing) at
// `person.at` or `location` (default: the robot's room). The nearest match wins; the robot then
// goes up to them and faces them, as one meets a person. A person who walked off meanwhile is
// looked for once more from there. Results: person_id, name (when asked for by name or
// learned), pose, gesture, room, x, y.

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
    if (!person_id_.empty()) return approach(now);
    set_progress(0.5 * action_progress(now));
    if (busy(now)) return;
    const world::Person* person = look(info().person);
    if (!person) return;
    person_id_ = person->id;
    looks_ = 1;
    start_approach();
  }

  void on_abort(double now) override {
    person_id_.clear();
    PersonLookingTask::on_abort(now);
  }

 private:
  void start_approach() {
    const world::Person* person = body().world().person(person_id_);
    if (person == nullptr) {
      person_id_.clear();
      return fail(tasks::Reason::person_lost, "the person is gone");
    }
    if (auto going = body().approach_person(*person); !going) {
      person_id_.clear();
      return refuse(going.error());
    }
    set_info("going up to the person");
  }

  void approach(double) {
    set_progress(0.5 + 0.5 * (body().path_length() > 0.0 ? body().travelled() / body().path_length() : 1.0));
    if (!body().arrived()) return;
    const world::Person* person = body().world().person(person_id_);
    if (person != nullptr && body().distance_to_person(*person) <= body().config().reach + 0.3) {
      body().face(person->position.position());
      for (auto& result : detail::person_results(body(), *person, !info().person.name.empty())) {
        set_result(result.key, result.value);
      }
      person_id_.clear();
      return succeed("I found " + (info().person.name.empty() ? std::string("the person") : info().person.name));
    }
    // They walked on: look around once more from here and go after them when in sight.
    if (person != nullptr && looks_ < 3 && body().in_sight(person->position.position(), body().config().person_sight_range, 0.3) &&
        body().person_matches(*person, detail::without_place(info().person))) {
      ++looks_;
      return start_approach();
    }
    person_id_.clear();
    fail(tasks::Reason::person_lost, "the person walked away before I got to them");
  }

  std::string person_id_;
  int looks_ = 0;
};

}  // namespace errand::sim
