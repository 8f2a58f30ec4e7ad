#pragma once
// learn: memorises the person (`person`) or object (`object`/`category`) in front of the robot
// under a name: the person's name as said (`person.name`, or `text`), the object's name as said.
// recognize later knows them by it. Fails with not_found (nobody/nothing in view) and
// bad_request (no name to learn). Results: id, learned_name.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class LearnTask : public SimTask {
 public:
  using SimTask::SimTask;

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    learning_person_ = info.object.empty() && info.category.empty();
    name_ = learning_person_ ? (info.person.name.empty() ? info.text : info.person.name)
                             : (info.object.empty() ? info.text : info.object);
    if (learning_person_ && name_.empty()) return fail(tasks::Reason::bad_request, "whose name should I learn?");
    busy_for(2.0 * body().config().perception_time, now);
    set_info("learning " + (name_.empty() ? std::string("it") : name_));
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    std::string id;
    if (learning_person_) {
      tasks::PersonDescription anyone = info().person;
      anyone.name.clear();  // the person is not known by that name yet: that is what is learned
      if (const world::Person* person = nearest_matching_person(body(), "", anyone)) id = person->id;
    } else if (const world::Object* object =
                   body().recognise_object(body().look_at_objects(""), "", info().category)) {
      id = object->id;
      if (name_.empty()) name_ = object->name;
    }
    if (id.empty()) return fail(tasks::Reason::not_found, "there is nothing in front of me to learn");
    body().remember(id, name_);
    set_result("id", id);
    set_result("learned_name", name_);
    succeed("I learned " + name_);
  }

 private:
  bool learning_person_ = true;
  std::string name_;
};

}  // namespace errand::sim
