#pragma once
// wave: raises the arm and waves (parameter "times", default 3, one second each), then the
// cleanup brings the arm home. Refused with a full hand. The worked example of
// docs/adding-a-task.md.

#include "errand/sim/sim_task.hpp"

namespace errand::sim {

class WaveTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"times", tasks::ParameterType::integer, "3", "how many times to wave, 1 to 20 (one second each)"}};
  }

 protected:
  void begin(const tasks::TaskInfo&, double now) override {
    if (!body().held_object().empty()) return fail(tasks::Reason::hand_full, "I cannot wave while holding something");
    auto times = parameter<int>("times");
    if (!times) return refuse(times.error());
    if (*times < 1 || *times > 20) return fail(tasks::Reason::bad_request, "times must be 1 to 20");
    body().set_arm(ArmState::extended);
    busy_for(*times * 1.0, now);
  }
  void step(double now) override {
    set_progress(action_progress(now));
    if (!busy(now)) succeed("I waved");
  }
};

}  // namespace errand::sim
