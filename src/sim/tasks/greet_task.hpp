#pragma once
// greet: finds the person described (as find_person) and says hello to them. Results:
// person_id, said.

#include "tasks/find_person_task.hpp"

namespace errand::sim {

class GreetTask : public PersonLookingTask {
 public:
  using PersonLookingTask::PersonLookingTask;

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    greeted_ = false;
    if (start_looking(info, now)) set_info("looking for the person to greet");
  }
  void step(double now) override {
    set_progress(greeted_ ? 0.5 + 0.5 * action_progress(now) : 0.5 * action_progress(now));
    if (busy(now)) return;
    if (greeted_) return succeed("I greeted them");
    const world::Person* person = look(info().person);
    if (!person) return;
    std::string name = body().learned_name(person->id);
    if (name.empty()) name = info().person.name;
    const std::string greeting = name.empty() ? "Hello, nice to meet you." : "Hello " + name + ", nice to meet you.";
    body().face(person->position.position());  // one greets the person one looks at
    body().say(greeting);
    set_result("person_id", person->id);
    set_result("said", greeting);
    greeted_ = true;
    busy_for(body().speech_duration(greeting), now);
  }

 private:
  bool greeted_ = false;
};

}  // namespace errand::sim
