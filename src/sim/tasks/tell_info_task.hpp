#pragma once
// tell_info: finds the person described by `person` (the "about" of the frame; at
// `person.at` or `location`) and tells their name, pose, gesture or location (the room they are
// in; parameter "info"). The
// robot asks a person their name, so names are always known. The recipient (parameters
// to_person_*, or "me") is where the planner takes the robot before or after; the sentence is
// said here. Results: person_id, info, value, said.

#include "tasks/find_person_task.hpp"

namespace errand::sim {

class TellInfoTask : public PersonLookingTask {
 public:
  using PersonLookingTask::PersonLookingTask;
  static tasks::ParameterList provided_parameters() {
    return {{"info", tasks::ParameterType::text, "", "what to tell about the person found: name, pose, gesture or location"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    what_ = normalize_name(parameter("info"));
    if (what_ != "name" && what_ != "pose" && what_ != "gesture" && what_ != "location") {
      return fail(tasks::Reason::bad_request, "I can tell a name, a pose, a gesture or a location, not '" + what_ + "'");
    }
    if (start_looking(info, now)) set_info("looking at the person");
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    const world::Person* person = look(info().person);
    if (!person) return;
    std::string value = what_ == "name" ? person->name : what_ == "pose" ? person->pose : person->gesture;
    if (what_ == "location") {
      const world::Room* room = body().world().room_at(person->position.position());
      value = room != nullptr ? room->name : std::string();
    }
    std::string sentence;
    if (what_ == "name") sentence = "The person's name is " + value + ".";
    else if (what_ == "location") sentence = value.empty() ? "The person is outside every room." : "The person is in the " + value + ".";
    else if (value.empty()) sentence = "The person is not making any " + what_ + ".";
    else sentence = "The person is " + normalize_name(value) + ".";
    body().say(sentence);
    set_result("person_id", person->id);
    set_result("info", what_);
    set_result("value", value);
    set_result("said", sentence);
    succeed(sentence);
  }

 private:
  std::string what_;
};

}  // namespace errand::sim
