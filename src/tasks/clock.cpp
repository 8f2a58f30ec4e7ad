#include "errand/tasks/clock.hpp"

namespace errand::tasks {

void SimulatedClock::advance(double seconds) {
  if (seconds > 0.0) now_ += seconds;
}

void SimulatedClock::set(double seconds) {
  if (seconds > now_) now_ = seconds;
}

RealTimeClock::RealTimeClock(double speed)
    : start_(std::chrono::steady_clock::now()), speed_(speed > 0.0 ? speed : 1.0) {}

double RealTimeClock::now() const {
  std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start_;
  return elapsed.count() * speed_;
}

}  // namespace errand::tasks
