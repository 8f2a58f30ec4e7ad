#pragma once
// Steps errand's components on one clock (the contract's "Time" section). A run alternates the
// components in the order they were added (e.g. the skill host, then the planner) at fixed steps
// of simulated time. With speed 0 (the default) simulated time runs as fast as the machine
// allows; with speed F > 0 the runner sleeps so that simulated time runs F times real time.
// `errand run`, `errand eval run` and the tests all use this one runner.

#include <functional>
#include <vector>

#include "errand/tasks/clock.hpp"

namespace errand::tasks {

struct RunOptions {
  double step = 0.1;          // seconds of simulated time per tick
  double speed = 0.0;         // 0: as fast as possible; F > 0: F times real time
  double time_limit = 600.0;  // seconds of simulated time after which the run gives up
};

struct RunOutcome {
  bool done = false;      // the `done` condition became true
  double sim_time = 0.0;  // simulated seconds at the end of the run
  long ticks = 0;
};

class Runner {
 public:
  explicit Runner(RunOptions options = {});

  // A component stepped on every tick with the simulated time of that tick.
  void add(std::function<void(double now)> component);

  // Ticks until `done()` is true (checked after every tick) or the time limit is reached.
  RunOutcome run_until(const std::function<bool()>& done);
  // One tick: advances the clock by one step and steps every component.
  void tick();

  [[nodiscard]] const SimulatedClock& clock() const { return clock_; }
  [[nodiscard]] const RunOptions& options() const { return options_; }

 private:
  RunOptions options_;
  SimulatedClock clock_;
  std::vector<std::function<void(double)>> components_;
};

}  // namespace errand::tasks
