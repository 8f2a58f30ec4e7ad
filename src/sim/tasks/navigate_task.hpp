#pragma once
// navigate: drives to a room, a location, a person, the operator ("me") or a pose (parameters
// x, y). Results: room, x, y where it stopped.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class NavigateTask : public SimTask {
 public:
  using SimTask::SimTask;

 protected:
  void begin(const tasks::TaskInfo& info, double) override {
    Refusal why;
    auto goal = body().resolve_goal(info, why);
    if (!goal || !body().drive_to(*goal, why)) return refuse(why);
    destination_ = goal->description;
    set_info("going to " + destination_);
  }

  void step(double) override {
    if (body().path_length() > 0.0) set_progress(body().travelled() / body().path_length());
    if (!body().arrived()) return;
    set_result("room", body().room_id());
    set_result("x", std::to_string(body().pose().x));
    set_result("y", std::to_string(body().pose().y));
    succeed("I am at " + destination_);
  }

 private:
  std::string destination_;
};

}  // namespace errand::sim
