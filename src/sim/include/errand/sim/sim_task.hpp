#pragma once
// The base of every simulated skill: a tasks::Task bound to the robot's body. It adds the two
// things every sim task shares: the "freeze" fault (a frozen run never reports, so only the
// task's timeout ends it), and a timer for actions that take simulated time (a grasp, a look,
// a sentence). A sim task implements begin() and step() instead of on_start()/on_update();
// on_abort() and on_cleanup() keep their meaning, and by default stop the base, stop the people
// it moved and bring the arm home.

#include <string>

#include "errand/sim/body.hpp"
#include "errand/tasks/task.hpp"

namespace errand::sim {

class SimTask : public tasks::Task {
 public:
  explicit SimTask(RobotBody& body) : body_(body) {}

 protected:
  virtual void begin(const tasks::TaskInfo& info, double now) = 0;
  virtual void step(double now) = 0;

  void on_abort(double now) override;
  bool on_cleanup(double now) override;

  [[nodiscard]] RobotBody& body() { return body_; }
  // Starts an action that takes `seconds`; busy() is true until it is over.
  void busy_for(double seconds, double now) {
    action_start_ = now;
    action_end_ = now + seconds;
  }
  [[nodiscard]] bool busy(double now) const { return now < action_end_; }
  // How far the current action is, 0..1.
  [[nodiscard]] double action_progress(double now) const;
  // Fails with the refusal; a way shut by a closed door names it in result "door", so that
  // the planner can open it (open_door) and try again.
  void refuse(const Refusal& why) {
    if (why.reason == tasks::Reason::unreachable && !body_.door_in_the_way().empty()) {
      set_result("door", body_.door_in_the_way());
    }
    fail(why);
  }
  // Brings the arm home over the config's retract time; true once it is home.
  [[nodiscard]] bool retract_arm(double now);

 private:
  void on_start(const tasks::TaskInfo& info, double now) final;
  void on_update(double now) final;

  RobotBody& body_;
  bool frozen_ = false;
  double action_start_ = 0.0;
  double action_end_ = 0.0;
  double retract_end_ = -1.0;
};

}  // namespace errand::sim
