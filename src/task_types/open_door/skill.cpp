// open_door: opens the closed door named in `location` (its id or name; empty: the nearest
// door within reach). The robot must stand at it (out_of_reach otherwise). An open door
// succeeds at once. A door the fault config locked the robot cannot open: it asks aloud for
// someone to open it and waits (doors.help_wait); for some doors someone comes (the fault
// config's door_help_rate, drawn once per door) and opens it after doors.help_time, else the
// task fails "unreachable" (and the robot's later ways go round that door).
// Results: door, opened_by ("robot", "someone", or "" when it was open already).
// Compiled into errand_sim (src/sim/CMakeLists.txt, from src/task_types/*/skill.cpp).

#include "errand/sim/sim_task.hpp"
#include "errand/sim/simulated_robot.hpp"

namespace errand::sim {
namespace {

class OpenDoorTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() { return {}; }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    const world::Door* door = body().door_named(info.location);
    if (door == nullptr) {
      return fail(tasks::Reason::not_found, info.location.empty()
                                                ? "there is no door near me"
                                                : "there is no door called '" + info.location + "'");
    }
    door_ = door->id;
    name_ = "the " + body().world().name_of(door_);
    set_result("door", door_);
    if (door->open) {
      set_result("opened_by", "");
      return succeed(name_ + " is open");
    }
    if (!body().at_door(*door)) return fail(tasks::Reason::out_of_reach, "I am not at " + name_);
    if (!body().door_locked(door_)) {
      opener_ = "robot";
      busy_for(body().config().door_open_time, now);
      set_info("opening " + name_);
      return;
    }
    // Locked: only a person can open it. The robot asks whoever is around, then waits.
    const std::string plea = "I cannot open " + name_ + ". Could someone open it for me, please?";
    body().say(plea);
    const bool someone_comes = body().someone_opens(door_);
    opener_ = someone_comes ? "someone" : "";
    busy_for(body().speech_duration(plea) +
                 (someone_comes ? body().config().door_help_time : body().config().door_help_wait),
             now);
    set_info("waiting for someone to open " + name_);
  }

  void step(double now) override {
    set_progress(action_progress(now));
    if (busy(now)) return;
    if (opener_.empty()) {
      body().note_fault("door_closed", door_);
      body().mark_found_locked(door_);
      return fail(tasks::Reason::unreachable, name_ + " is locked and nobody came to open it");
    }
    body().set_door_open(door_, true);
    body().note_fault(opener_ == "robot" ? "door_opened" : "door_opened_by_someone", door_);
    set_result("opened_by", opener_);
    succeed(opener_ == "robot" ? "I opened " + name_ : "someone opened " + name_ + " for me");
  }

 private:
  std::string door_;
  std::string name_;
  std::string opener_;
};

}  // namespace

void add_open_door_skill(tasks::TaskRegistry& registry, RobotBody& body) {
  registry.add<OpenDoorTask>("open_door", body);
}

}  // namespace errand::sim
