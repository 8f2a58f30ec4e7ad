#include "errand/tasks/runner.hpp"

#include <chrono>
#include <thread>

namespace errand::tasks {

Runner::Runner(RunOptions options) : options_(options) {
  if (!(options_.step > 0.0)) options_.step = 0.1;
  if (!(options_.speed >= 0.0)) options_.speed = 0.0;
}

void Runner::add(std::function<void(double now)> component) {
  components_.push_back(std::move(component));
}

void Runner::tick() {
  clock_.advance(options_.step);
  for (auto& component : components_) component(clock_.now());
}

RunOutcome Runner::run_until(const std::function<bool()>& done) {
  RunOutcome outcome;
  const double start = clock_.now();
  const auto wall_start = std::chrono::steady_clock::now();
  while (clock_.now() - start < options_.time_limit) {
    tick();
    ++outcome.ticks;
    if (done()) {
      outcome.done = true;
      break;
    }
    if (options_.speed > 0.0) {
      // Sleep until the wall clock has caught up with simulated time / speed, so slow
      // components make the run late rather than drift ever further behind.
      auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>((clock_.now() - start) / options_.speed));
      std::this_thread::sleep_until(due);
    }
  }
  outcome.sim_time = clock_.now();
  return outcome;
}

}  // namespace errand::tasks
