#pragma once
// grab: takes an object (`object` or `category`) from a location or the robot's room
// (`location`, or parameter "from"). Looks first (perception time), then grasps (arm time);
// a grasp fails with the fault config's rate ("grasp_failed"). A second grab with a full hand
// is refused ("hand_full"). Parameter "pick" ("heaviest", "smallest", ...) takes the one of
// those seen that the world's weights and sizes make it; "except" never takes an object of that
// name. Results: the object's, as find_object's.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class GrabTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"from", tasks::ParameterType::text, "", "the location to grab from, when the task has no location"},
            {"pick", tasks::ParameterType::text, "", "a property superlative: the heaviest, lightest, biggest, smallest, thinnest one"},
            {"except", tasks::ParameterType::text, "", "an object name never to take"},
            {"not_at", tasks::ParameterType::text, "", "a location whose things are not to be taken (where the thing goes)"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    target_.clear();
    if (!body().held_object().empty()) {
      return fail(tasks::Reason::hand_full, "I am already holding the " +
                                                detail::display_name(body().world(), body().held_object()));
    }
    bool unknown = false;
    const std::string from = info.location.empty() ? parameter("from") : info.location;
    place_ = detail::inspected_place(body(), from, unknown);
    if (unknown) return fail(tasks::Reason::not_found, "there is no place called '" + from + "'");
    if (!body().can_inspect(place_)) {
      return fail(tasks::Reason::out_of_reach, "I cannot reach the " + body().world().name_of(place_) + " from here");
    }
    busy_for(body().config().perception_time, now);
    set_info("looking for " + detail::wanted(info));
  }

  void step(double now) override {
    if (busy(now)) {
      set_progress(target_.empty() ? 0.3 * action_progress(now) : 0.3 + 0.7 * action_progress(now));
      return;
    }
    if (target_.empty()) return choose_object(now);
    if (body().chance(body().faults().grasp_failure_rate)) {
      body().note_fault("grasp_failed", target_);
      body().set_arm(ArmState::extended);
      return fail(tasks::Reason::grasp_failed, "the " + detail::display_name(body().world(), target_) + " slipped");
    }
    const world::Object* object = body().world().object(target_);
    if (object == nullptr) {
      // A false detection: the hand closes on nothing.
      body().set_arm(ArmState::extended);
      return fail(tasks::Reason::not_found, "there was nothing to take where I saw it");
    }
    body().hold(target_);
    body().set_arm(ArmState::extended);
    object = body().world().object(target_);
    for (auto& result : detail::object_results(body().world(), *object)) set_result(result.key, result.value);
    succeed("I have the " + object->name);
  }

 private:
  void choose_object(double now) {
    const world::Object* found =
        detail::chosen_object(body(), body().look_at_objects(place_), info(), parameter("pick"), parameter("except"),
                              parameter("not_at"));
    if (!found) return fail(tasks::Reason::not_found, "I did not find " + detail::wanted(info()));
    if (!body().can_inspect(found->placement.location)) {
      return fail(tasks::Reason::out_of_reach, "the " + found->name + " is out of my reach");
    }
    target_ = found->id;
    body().set_arm(ArmState::moving);
    busy_for(body().config().grasp_time, now);
    set_info("grasping the " + found->name);
  }

  std::string place_;
  std::string target_;
};

}  // namespace errand::sim
