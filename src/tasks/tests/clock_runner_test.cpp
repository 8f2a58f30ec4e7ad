#include <gtest/gtest.h>

#include "errand/tasks/clock.hpp"
#include "errand/tasks/runner.hpp"

namespace errand::tasks {
namespace {

TEST(SimulatedClock, MovesOnlyForward) {
  SimulatedClock clock(1.0);
  clock.advance(0.5);
  EXPECT_EQ(clock.now(), 1.5);
  clock.advance(-3.0);
  clock.set(1.0);
  EXPECT_EQ(clock.now(), 1.5);
  clock.set(4.0);
  EXPECT_EQ(clock.now(), 4.0);
}

TEST(RealTimeClock, NonPositiveSpeedMeansRealTime) {
  EXPECT_EQ(RealTimeClock(0.0).speed(), 1.0);
  EXPECT_EQ(RealTimeClock(-2.0).speed(), 1.0);
  EXPECT_EQ(RealTimeClock(3.0).speed(), 3.0);
  EXPECT_GE(RealTimeClock().now(), 0.0);
}

TEST(Runner, StepsComponentsInOrderOnOneClock) {
  Runner runner({0.25, 0.0, 10.0});
  std::vector<std::string> calls;
  runner.add([&](double now) { calls.push_back("skills@" + std::to_string(now)); });
  runner.add([&](double now) { calls.push_back("planner@" + std::to_string(now)); });
  RunOutcome outcome = runner.run_until([&] { return calls.size() >= 4; });
  EXPECT_TRUE(outcome.done);
  EXPECT_EQ(outcome.ticks, 2);
  EXPECT_DOUBLE_EQ(outcome.sim_time, 0.5);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_EQ(calls[0].rfind("skills@0.25", 0), 0u);
  EXPECT_EQ(calls[1].rfind("planner@0.25", 0), 0u);
}

TEST(Runner, GivesUpAtTheTimeLimit) {
  Runner runner({0.1, 0.0, 5.0});
  RunOutcome outcome = runner.run_until([] { return false; });
  EXPECT_FALSE(outcome.done);
  EXPECT_NEAR(outcome.sim_time, 5.0, 0.11);
}

TEST(Runner, RealTimeSpeedStillReachesTheCondition) {
  Runner runner({0.1, 100.0, 1.0});  // 100x real time: a tenth of a second of sleeping at most
  int ticks = 0;
  runner.add([&](double) { ++ticks; });
  RunOutcome outcome = runner.run_until([&] { return ticks == 3; });
  EXPECT_TRUE(outcome.done);
  EXPECT_EQ(outcome.ticks, 3);
}

}  // namespace
}  // namespace errand::tasks
