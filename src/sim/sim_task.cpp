#include "errand/sim/sim_task.hpp"

#include <algorithm>

namespace errand::sim {

void SimTask::on_start(const tasks::TaskInfo& info, double now) {
  action_start_ = action_end_ = now;
  retract_end_ = -1.0;
  frozen_ = body_.freezes(type());
  if (frozen_) return;  // never reports: exercises the planner's and the task's timeouts
  begin(info, now);
}

void SimTask::on_update(double now) {
  if (!frozen_) step(now);
}

void SimTask::on_abort(double) {
  body_.stop_base();
  body_.stop_people();
}

bool SimTask::on_cleanup(double now) { return retract_arm(now); }

bool SimTask::retract_arm(double now) {
  if (body_.arm() == ArmState::home) {
    retract_end_ = -1.0;
    return true;
  }
  if (retract_end_ < 0.0) {
    retract_end_ = now + body_.config().retract_time;
    body_.set_arm(ArmState::moving);
  }
  if (now < retract_end_) return false;
  body_.set_arm(ArmState::home);
  retract_end_ = -1.0;
  return true;
}

double SimTask::action_progress(double now) const {
  if (action_end_ <= action_start_) return 1.0;
  return std::clamp((now - action_start_) / (action_end_ - action_start_), 0.0, 1.0);
}

}  // namespace errand::sim
