#pragma once
// recognize: identifies the person (`person`) or object (`object`/`category`) in front of the
// robot: the nearest one in view that matches. A person's name is known only once learned (or
// when the request names them, and they match); an object may be misclassified (faults).
// Fails with not_found. Results: id, name (when known), category, and the person's pose and
// gesture.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class RecognizeTask : public SimTask {
 public:
  using SimTask::SimTask;

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    person_ = info.object.empty() && info.category.empty();
    busy_for(body().config().perception_time, now);
    set_info("looking at what is in front of me");
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    if (person_) {
      const world::Person* person = nearest_matching_person(body(), "", info().person);
      if (!person) return fail(tasks::Reason::not_found, "I do not recognise anybody here");
      for (auto& result : detail::person_results(body(), *person, !info().person.name.empty())) {
        set_result(result.key == "person_id" ? "id" : result.key, result.value);
      }
      const std::string name = tasks::parameter_or(status().results, "name");
      return succeed(name.empty() ? "I see someone I have not learned yet" : "This is " + name);
    }
    const world::Object* object = body().recognise_object(body().look_at_objects(""), info().object, info().category);
    if (!object) return fail(tasks::Reason::not_found, "I do not see " + detail::wanted(info()));
    std::string name = body().learned_name(object->id);
    set_result("id", object->id);
    set_result("name", name.empty() ? object->name : name);
    set_result("category", object->category);
    succeed("This is the " + (name.empty() ? object->name : name));
  }

 private:
  bool person_ = true;
};

}  // namespace errand::sim
