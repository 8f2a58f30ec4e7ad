#pragma once
// deliver: brings the held object to a person (`person`; `me` for the operator) or a place
// (`location`: a placeable location, or a room, where it goes on the floor). Drives there when
// not already within reach, then hands it over (the person holds it) or puts it down.
// Fails with hand_empty, wrong_object, not_found, unreachable, not_placeable, person_lost.
// Results: object_id, and person_id or location.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/place_task.hpp"

namespace errand::sim {

class DeliverTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"x", tasks::ParameterType::number, "", "a map pose to deliver to, metres (with y), instead of a location"},
            {"y", tasks::ParameterType::number, "", "a map pose to deliver to, metres (with x)"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double) override {
    phase_ = Phase::driving;
    person_.clear();
    location_.clear();
    keep_in_hand_ = false;
    if (body().held_object().empty()) return fail(tasks::Reason::hand_empty, "my hand is empty");
    if (!holds_requested(body(), info)) {
      return fail(tasks::Reason::wrong_object, "I am holding the " +
                                                   detail::display_name(body().world(), body().held_object()) +
                                                   ", not " + detail::wanted(info));
    }
    tasks::TaskInfo where = info;
    if (!info.person.empty()) {
      where.location.clear();
    } else {
      const world::Location* location = body().world().location(body().place_id(info.location));
      // "bring it to the exit": carried there; with nothing to put it on, it stays in the hand.
      keep_in_hand_ = location && !location->placeable;
      if (location && !keep_in_hand_) location_ = location->id;
    }
    auto goal = body().resolve_goal(where);
    if (!goal) return refuse(goal.error());
    if (auto driving = body().drive_to(*goal); !driving) return refuse(driving.error());
    if (!info.person.empty()) person_ = goal->target_id.empty() ? "operator" : goal->target_id;
    destination_ = goal->description;
    set_info("bringing it to " + destination_);
  }

  void step(double now) override {
    if (phase_ == Phase::driving) {
      if (body().path_length() > 0.0) set_progress(0.8 * body().travelled() / body().path_length());
      if (!body().arrived()) return;
      const world::Person* person = body().world().person(person_);
      if (person && body().distance_to_person(*person) > body().config().reach + body().config().goal_tolerance) {
        return fail(tasks::Reason::person_lost, person->name + " is no longer here");
      }
      if (keep_in_hand_) {
        set_result("object_id", body().held_object());
        set_result("kept_in_hand", "true");
        return succeed("I brought the " + detail::display_name(body().world(), body().held_object()) + " to " +
                       destination_ + "; nothing can be put there, so I keep it in my hand");
      }
      phase_ = Phase::handing;
      body().set_arm(ArmState::moving);
      busy_for(body().config().place_time, now);
      return;
    }
    set_progress(0.8 + 0.2 * action_progress(now));
    if (busy(now)) return;
    const std::string object = body().held_object();
    set_result("object_id", object);
    if (!person_.empty()) {
      body().hand_held_to(person_);
      set_result("person_id", person_);
    } else {
      body().put_held(location_, world::Relation::on);
      if (!location_.empty()) set_result("location", location_);
    }
    body().set_arm(ArmState::extended);
    succeed("I brought the " + detail::display_name(body().world(), object) + " to " + destination_);
  }

 private:
  enum class Phase { driving, handing };
  Phase phase_ = Phase::driving;
  std::string person_;
  std::string location_;
  std::string destination_;
  bool keep_in_hand_ = false;
};

}  // namespace errand::sim
