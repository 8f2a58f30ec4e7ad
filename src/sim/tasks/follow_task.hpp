#pragma once
// follow: follows the person described (who must be in view: in the robot's room or at
// `person.at`/"from") as they walk to parameter "to" (a room or location), keeping the people
// follow distance. Without "to" the person walks to a room of their own choosing (seeded) and
// the robot stays with them until the planner stops the task (CONTINUE). Fails with not_found,
// unreachable, person_lost. Results: person_id, room.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class FollowTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"from", tasks::ParameterType::text, "", "room or location where the person to follow is"},
            {"to", tasks::ParameterType::text, "", "where the person walks; empty: until told to stop"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    person_.clear();
    open_ended_ = false;
    const world::Person* person = nearest_matching_person(body(), body().place_id(parameter("from")), info.person);
    if (!person) person = nearest_matching_person(body(), "", info.person);
    if (!person) return fail(tasks::Reason::not_found, "I do not see the person to follow");
    person_ = person->id;
    std::string to = parameter("to");
    if (to.empty()) to = choose_room(person->id);
    open_ended_ = parameter("to").empty();
    tasks::TaskInfo destination;
    destination.location = to;
    if (!to.empty()) {
      auto goal = body().resolve_goal(destination);
      if (!goal) return refuse(goal.error());
      if (auto walking = body().walk_person_to(person_, goal->point); !walking) return refuse(walking.error());
      // The fault draw for this run.
      if (auto driving = body().drive_to(*goal); !driving) return refuse(driving.error());
    }
    body().stop_base();
    last_plan_ = now - 10.0;
    set_result("person_id", person_);
    set_info("following " + detail::display_name(body().world(), person_));
  }

  void step(double now) override {
    const world::Person* person = body().world().person(person_);
    if (!person) return fail(tasks::Reason::person_lost, "I lost the person");
    const double gap = body().distance_to_person(*person);
    if (gap > 10.0) return fail(tasks::Reason::person_lost, "I lost " + detail::display_name(body().world(), person_));
    const bool walking = body().person_walking(person_);
    if (!walking && gap <= body().config().follow_distance + body().config().reach) {
      body().stop_base();
      set_result("room", body().room_id());
      if (open_ended_) {
        set_info("with " + detail::display_name(body().world(), person_) + "; waiting to be told to stop");
        return;
      }
      return succeed("I followed " + detail::display_name(body().world(), person_));
    }
    // Re-plan once a second towards a spot behind the person, as a person tracker would.
    if (now - last_plan_ >= 1.0 && gap > body().config().follow_distance) {
      last_plan_ = now;
      tasks::TaskInfo target;
      target.person.name = person_;  // by id: the person tracker knows whom it tracks
      // Faults are drawn once, when following starts; the tracker's re-plans are not new tries.
      if (auto goal = body().resolve_goal(target)) (void)body().drive_to(*goal, false);
    }
    if (gap <= body().config().follow_distance) body().stop_base();
  }

 private:
  // A room for the person to walk to when nobody said where: seeded, never their own room.
  std::string choose_room(const std::string& person_id) {
    const world::Room* here = body().world().room_of(person_id);
    std::vector<std::string> rooms;
    for (const auto& room : body().world().semantic().rooms) {
      if (!here || room.id != here->id) rooms.push_back(room.id);
    }
    return rooms.empty() ? std::string() : rooms[body().pick(rooms.size())];
  }

  std::string person_;
  bool open_ended_ = false;
  double last_plan_ = 0.0;
};

}  // namespace errand::sim
