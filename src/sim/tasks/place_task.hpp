#pragma once
// place: puts the held object on or in a placeable location (`location`, or parameter "on";
// parameter "relation": on or in, default the location's first volume, "on" preferred).
// Fails with hand_empty, wrong_object (the hand holds something else than `object`/`category`),
// not_found, not_placeable, out_of_reach. Results: object_id, location, relation.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

// Shared by place and deliver: is the held object the one the request speaks of?
inline bool holds_requested(RobotBody& body, const tasks::TaskInfo& info) {
  const world::Object* held = body.world().object(body.held_object());
  return held && body.object_matches(*held, info.object, info.category);
}

class PlaceTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"on", tasks::ParameterType::text, "", "the location to put the object on, when the task has no location"},
            {"relation", tasks::ParameterType::text, "", "on or in; default: what the location allows"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    if (body().held_object().empty()) return fail(tasks::Reason::hand_empty, "my hand is empty");
    if (!holds_requested(body(), info)) {
      return fail(tasks::Reason::wrong_object, "I am holding the " + detail::display_name(body().world(), body().held_object()) +
                                                   ", not " + detail::wanted(info));
    }
    const std::string word = info.location.empty() ? parameter("on") : info.location;
    const world::Location* location = body().world().location(body().place_id(word));
    if (!location) return fail(tasks::Reason::not_found, "there is no place called '" + word + "' to put it on");
    const std::string relation_word = parameter("relation");
    auto relation = relation_word.empty() ? std::optional<world::Relation>() : world::relation_from_string(relation_word);
    if (!relation && !relation_word.empty()) return fail(tasks::Reason::bad_request, "relation must be on or in");
    if (!relation && !location->volumes.empty()) {
      relation = location->has_volume(world::Relation::on) ? world::Relation::on : location->volumes.front();
    }
    if (!relation) relation = world::Relation::on;
    if (!location->placeable || (!location->volumes.empty() && !location->has_volume(*relation))) {
      return fail(tasks::Reason::not_placeable, "nothing can be put " + std::string(world::to_string(*relation)) +
                                                    " the " + location->name);
    }
    if (!body().can_inspect(location->id)) {
      return fail(tasks::Reason::out_of_reach, "the " + location->name + " is out of my reach");
    }
    location_ = location->id;
    relation_ = *relation;
    body().set_arm(ArmState::moving);
    busy_for(body().config().place_time, now);
    set_info("putting it on the " + location->name);
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    const std::string object = body().held_object();
    body().put_held(location_, relation_);
    body().set_arm(ArmState::extended);
    set_result("object_id", object);
    set_result("location", location_);
    set_result("relation", world::to_string(relation_));
    succeed("I put the " + detail::display_name(body().world(), object) + " " + world::to_string(relation_) +
            " the " + detail::display_name(body().world(), location_));
  }

 private:
  std::string location_;
  world::Relation relation_ = world::Relation::on;
};

}  // namespace errand::sim
