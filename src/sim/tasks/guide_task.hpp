#pragma once
// guide: takes the person described (who must be in view: in the robot's room, or at
// `person.at`/"from") to `location` (or parameter "to"); the person walks behind the robot and
// arrives with it. Fails with not_found, unreachable. Results: person_id, room.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class GuideTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"from", tasks::ParameterType::text, "", "room or location where the person to guide is"},
            {"to", tasks::ParameterType::text, "", "where to guide them, when the task has no location"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double) override {
    const world::Person* person = nearest_matching_person(body(), body().place_id(parameter("from")), info.person);
    if (!person) person = nearest_matching_person(body(), "", info.person);
    if (!person) return fail(tasks::Reason::not_found, "I do not see the person to guide");
    person_ = person->id;
    // One guides someone who stands beside one, not someone across the home.
    if (body().distance_to_person(*person) > body().door_radius()) {
      return fail(tasks::Reason::person_lost, detail::display_name(body().world(), person_) + " is not with me");
    }
    tasks::TaskInfo destination;
    destination.location = info.location.empty() ? parameter("to") : info.location;
    auto goal = body().resolve_goal(destination);
    if (!goal) return refuse(goal.error());
    if (auto driving = body().drive_to(*goal); !driving) return refuse(driving.error());
    body().escort(person_);
    destination_ = goal->description;
    set_result("person_id", person_);
    set_info("guiding " + detail::display_name(body().world(), person_) + " to " + destination_);
  }

  void step(double) override {
    if (body().path_length() > 0.0) set_progress(body().travelled() / body().path_length());
    if (!body().arrived()) return;
    body().escort("");  // the base placed them beside the robot when it arrived
    set_result("room", body().room_id());
    succeed("I brought " + detail::display_name(body().world(), person_) + " to " + destination_);
  }

 private:
  std::string person_;
  std::string destination_;
};

}  // namespace errand::sim
