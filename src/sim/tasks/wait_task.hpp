#pragma once
// wait: stays where it is, for parameter "seconds", or until `person` comes (the operator for
// "me"). In the simulated home people come when they are waited for: after a pause drawn from
// the seed they walk up to the robot, and the wait ends when they stand within reach. Waiting
// for someone who is not in the home lasts until the task's timeout. Results: person_id, waited.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class WaitTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"seconds", tasks::ParameterType::integer, "0",
             "how long to wait when nobody is waited for, 1 to 3600"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    person_.clear();
    walking_ = false;
    began_ = now;
    if (info.person.empty()) {
      auto seconds = parameter<int>("seconds");
      if (!seconds) return refuse(seconds.error());
      if (*seconds < 1 || *seconds > 3600)
        return fail(tasks::Reason::bad_request,
                    "I can wait 1 s to an hour, not " + std::to_string(*seconds) + " s");
      busy_for(*seconds, now);
      set_info("waiting " + std::to_string(*seconds) + " s");
      return;
    }
    // Whoever fits, wherever they are now: the one waited for is not in view yet.
    const auto wanted = detail::without_place(info.person);
    for (const auto& person : body().world().semantic().people) {
      if (body().person_matches(person, wanted)) {
        person_ = person.id;
        break;
      }
    }
    // People take a while to come: from a few seconds to half a minute.
    comes_at_ = now + 5.0 + static_cast<double>(body().pick(26));
    set_info(info.person.me ? std::string("waiting for you")
                            : "waiting for " +
                                  (info.person.name.empty() ? std::string("the person") : info.person.name));
  }

  void step(double now) override {
    if (person_.empty() && info().person.empty()) {
      set_progress(action_progress(now));
      if (!busy(now)) finish(now);
      return;
    }
    // The time waited is the progress a watchdog sees, so a long wait is not taken for a stall.
    set_progress(std::min(0.99, (now - began_) / 600.0));
    const world::Person* person = person_.empty() ? nullptr : body().world().person(person_);
    if (person == nullptr) return;  // nobody like that here: the timeout ends the wait
    if (body().distance_to_person(*person) <= body().config().reach + body().config().goal_tolerance) {
      body().face(person->position.position());
      return finish(now);
    }
    if (!walking_ && now >= comes_at_) {
      auto spot = body().free_point_near(body().pose().position(), body().config().reach, "");
      if (spot && body().walk_person_to(person_, *spot)) walking_ = true;
    }
  }

 private:
  void finish(double now) {
    if (!person_.empty()) set_result("person_id", person_);
    set_result("waited", std::to_string(static_cast<int>(now - began_)));
    succeed(person_.empty() ? "I waited" : detail::display_name(body().world(), person_) + " came");
  }

  std::string person_;
  bool walking_ = false;
  double began_ = 0.0;
  double comes_at_ = 0.0;
};

}  // namespace errand::sim
