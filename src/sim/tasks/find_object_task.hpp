#pragma once
// find_object: looks for an object (`object`: name or id) or any object of a `category` on a
// location or in a room (`location`, default: the robot's room). Parameters "pick" (the
// heaviest, ... of those seen) and "except" (an object name never reported) as for grab.
// Results: object_id, object_name, category, location, relation, room, x, y.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class FindObjectTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"pick", tasks::ParameterType::text, "", "a property superlative: the heaviest, lightest, biggest, smallest, thinnest one"},
            {"except", tasks::ParameterType::text, "", "an object name never to report"},
            {"not_at", tasks::ParameterType::text, "", "a location whose things are not to be reported (where the thing goes)"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    bool unknown = false;
    place_ = detail::inspected_place(body(), info.location, unknown);
    if (unknown) return fail(tasks::Reason::not_found, "there is no place called '" + info.location + "'");
    if (!body().can_inspect(place_)) {
      return fail(tasks::Reason::out_of_reach, "I cannot see the " + body().world().name_of(place_) + " from here");
    }
    busy_for(body().config().perception_time, now);
    set_info("looking for " + detail::wanted(info));
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    const world::Object* found =
        detail::chosen_object(body(), body().look_at_objects(place_), info(), parameter("pick"), parameter("except"),
                              parameter("not_at"));
    if (!found) return fail(tasks::Reason::not_found, "I did not find " + detail::wanted(info()));
    for (auto& result : detail::object_results(body().world(), *found)) set_result(result.key, result.value);
    succeed("I found the " + found->name);
  }

 private:
  std::string place_;
};

}  // namespace errand::sim
