#pragma once
// Time for errand's stepped components. Planner and skills never read the system clock
// themselves: they are stepped with `now` from one of these clocks, so a simulated run goes as
// fast as the machine allows and is the same on every run, and a real robot runs on real time.

#include <chrono>

namespace errand::tasks {

// Seconds since the clock's start.
class Clock {
 public:
  virtual ~Clock() = default;
  [[nodiscard]] virtual double now() const = 0;
};

// Time that moves only when told to.
class SimulatedClock final : public Clock {
 public:
  explicit SimulatedClock(double start = 0.0) : now_(start) {}
  [[nodiscard]] double now() const override { return now_; }
  // Moves time forward by `seconds`; negative steps are ignored (time never runs backwards).
  void advance(double seconds);
  // Sets the time, but never earlier than it already is.
  void set(double seconds);

 private:
  double now_;
};

// The system's steady clock, scaled: with speed 2 one real second is two clock seconds.
class RealTimeClock final : public Clock {
 public:
  // speed <= 0 is taken as 1.
  explicit RealTimeClock(double speed = 1.0);
  [[nodiscard]] double now() const override;
  [[nodiscard]] double speed() const { return speed_; }

 private:
  std::chrono::steady_clock::time_point start_;
  double speed_;
};

}  // namespace errand::tasks
