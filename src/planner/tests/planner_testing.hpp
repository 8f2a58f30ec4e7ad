#pragma once
// What the planner's tests share beyond the fake robot: where a plan is built from, the types of
// its steps, and a planner run against the fake skills. Used by the module's tests and by the
// planning tests in the task types' own folders (src/task_types/<type>/tests/planner_test.cpp).

#include <memory>
#include <string>
#include <vector>

#include "errand/planner/plan.hpp"
#include "errand/planner/task_planner.hpp"
#include "fake_robot.hpp"

namespace errand::planner::testing {

// A plan built with the robot in `room` (at `location`), the operator in the living room.
inline PlanContext context_in(const std::string& room, const std::string& location = "") {
  PlanContext context;
  context.robot.room = room;
  context.robot.location = location;
  context.operator_place = "living room";
  return context;
}

inline std::vector<std::string> types_of(const Plan& plan) {
  std::vector<std::string> types;
  for (const auto& step : plan.steps) types.push_back(step.info.type);
  return types;
}

// A planner carrying out frames on the fake skills, the robot in the kitchen.
struct Fixture {
  FakeMap map;
  FakeSkills skills{map};
  PlannerConfig config;
  std::unique_ptr<TaskPlanner> planner;

  Fixture() {
    config.max_retries = 2;
    config.watchdog_timeout = 5.0;
    skills.set_robot(7, 2);  // in the kitchen
  }

  const Report& run_frames(const std::vector<language::Frame>& frames,
                           std::vector<std::size_t> reports_at_end = {}) {
    planner = std::make_unique<TaskPlanner>(skills, map, config);
    PlanContext context;
    context.operator_place = "living room";
    context.reports_at_end = std::move(reports_at_end);
    planner->start(frames, context, 0.0);
    run(skills, *planner);
    return planner->report();
  }

  [[nodiscard]] bool has_decision(const std::string& reason) const {
    for (const auto& event : planner->events()) {
      if (event.kind == EventKind::decision && event.reason == reason) return true;
    }
    return false;
  }
};

}  // namespace errand::planner::testing
