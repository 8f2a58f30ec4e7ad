#pragma once
// navigate: drives to a room, a location, a door, a person, an object (to where it stands),
// the operator ("me") or a pose (parameters x, y); succeeds at once when the robot is already
// in that room or within reach of that location. Results: room, x, y where it stopped.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"

namespace errand::sim {

class NavigateTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"x", tasks::ParameterType::number, "", "a map pose to drive to, metres (with y), instead of a location"},
            {"y", tasks::ParameterType::number, "", "a map pose to drive to, metres (with x)"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double) override {
    auto goal = body().resolve_goal(info);
    if (!goal) return refuse(goal.error());
    // Rooms are areas, not points (thesis 3.2.3): a robot already in the room, or already
    // within reach of the location, is there.
    const bool room = body().world().room(goal->target_id) != nullptr;
    const bool location = body().world().location(goal->target_id) != nullptr;
    if ((room && body().room_id() == goal->target_id) || (location && body().can_inspect(goal->target_id))) {
      body().stop_base();
      set_result("room", body().room_id());
      return succeed("I am already at " + goal->description);
    }
    if (!room && !location && body().world().person(goal->target_id) != nullptr &&
        world::distance(goal->point, body().pose().position()) <= body().config().goal_tolerance) {
      body().stop_base();
      body().face_target(*goal);
      return succeed("I am already with " + goal->description);
    }
    if (auto driving = body().drive_to(*goal); !driving) return refuse(driving.error());
    goal_ = *goal;
    destination_ = goal->description;
    set_info("going to " + destination_);
  }

  void step(double) override {
    if (body().path_length() > 0.0) set_progress(body().travelled() / body().path_length());
    if (!body().arrived()) return;
    body().face_target(goal_);  // one turns to the person one went to
    set_result("room", body().room_id());
    set_result("x", std::to_string(body().pose().x));
    set_result("y", std::to_string(body().pose().y));
    succeed("I am at " + destination_);
  }

 private:
  std::string destination_;
  NavigationGoal goal_;
};

}  // namespace errand::sim
