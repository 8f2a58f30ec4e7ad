#pragma once
// Runs sim tasks one at a time on a SimulatedRobot, stepping simulated time by 0.1 s.

#include <gtest/gtest.h>

#include "errand/transport/in_process.hpp"
#include "test_home.hpp"

namespace errand::sim::testing {

inline tasks::TaskInfo task(std::string type) {
  tasks::TaskInfo info;
  info.type = std::move(type);
  return info;
}

inline tasks::TaskInfo with(tasks::TaskInfo info, std::string key, std::string value) {
  info.parameters.push_back({std::move(key), std::move(value)});
  return info;
}

class Harness {
 public:
  explicit Harness(SimOptions options = quiet_options(), world::World world = home_world())
      : robot(std::move(world), std::move(options)) {}

  // Starts the task and steps until its run is over (READY, ERROR or FINISHED); returns the
  // final status.
  tasks::TaskStatus run(const tasks::TaskInfo& info, double limit = 900.0) {
    start(info);
    return finish(info.type, limit);
  }

  void start(const tasks::TaskInfo& info) { robot.server().handle(tasks::StartTask{++last_id, info}, now); }

  tasks::TaskStatus finish(const std::string& type, double limit = 900.0) {
    const double end = now + limit;
    while (now < end) {
      step();
      tasks::TaskStatus status = robot.server().status_of(type);
      if (status.state == tasks::State::READY || status.state == tasks::State::ERROR ||
          status.state == tasks::State::FINISHED) {
        return status;
      }
    }
    return robot.server().status_of(type);
  }

  void step(double dt = 0.1) {
    now += dt;
    robot.update(now);
  }
  void run_for(double seconds) {
    const double end = now + seconds - 1e-9;
    while (now < end) step();
  }

  // Drives to a place and expects success.
  void go(const std::string& place) {
    auto info = task("navigate");
    info.location = place;
    auto status = run(info);
    ASSERT_EQ(status.status, tasks::Status::SUCCESS) << status.reason << ": " << status.info;
  }

  [[nodiscard]] std::string room() const {
    const world::Room* room = robot.ground_truth().room_at(robot.robot_pose().position());
    return room ? room->id : "";
  }

  SimulatedRobot robot;
  double now = 0.0;
  std::uint64_t last_id = 0;
};

// The quiet options with these faults.
inline SimOptions with_faults(FaultConfig faults, std::uint64_t seed = 7) {
  SimOptions options = quiet_options(seed);
  options.faults = std::move(faults);
  return options;
}

inline std::string result(const tasks::TaskStatus& status, std::string_view key) {
  return tasks::parameter_or(status.results, key);
}

}  // namespace errand::sim::testing
