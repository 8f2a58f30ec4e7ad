// STOP and CONTINUE at any moment always leave the robot in a clean state.

#include <gtest/gtest.h>

#include "errand/planner/task_planner.hpp"
#include "fake_robot.hpp"

namespace errand::planner {
namespace {

using language::Frame;
using language::PersonRef;
using namespace testing;

std::vector<Frame> long_command() {
  return {Frame{.task = "grab", .object = "plate", .from = "tv stand"},
          Frame{.task = "follow", .person = PersonRef{.name = "jane"}},
          Frame{.task = "deliver", .object = "plate", .to_person = PersonRef{.me = true}}};
}

class InterruptAt : public ::testing::TestWithParam<std::tuple<Interrupt, double>> {};

TEST_P(InterruptAt, LeavesTheRobotCleanAndTheReportTrue) {
  auto [kind, at] = GetParam();
  FakeMap map;
  FakeSkills skills(map);
  skills.set_robot(7, 2);
  skills.script("follow", {run_until_stopped()});
  PlannerConfig config;
  TaskPlanner planner(skills, map, config);
  PlanContext context;
  context.operator_place = "living room";
  planner.start(long_command(), context, 0.0);
  double now = 0.0;
  bool interrupted = false;
  std::size_t starts_at_interrupt = 0;
  while (!planner.finished() && now < 500.0) {
    now += 0.1;
    skills.update(now);
    planner.step(now);
    if (!interrupted && now >= at) {
      interrupted = true;
      starts_at_interrupt = skills.starts().size();
      planner.interrupt(kind, now);
    }
    // The follow runs until told: a CONTINUE arrives late when the test's own one came early.
    if (now > at + 60.0 && now < at + 60.15 && !planner.finished()) planner.interrupt(Interrupt::continue_task, now);
  }
  ASSERT_TRUE(planner.finished()) << "the planner must never hang";
  EXPECT_TRUE(skills.idle()) << "every task was stopped or finished";
  const auto& report = planner.report();
  if (kind == Interrupt::stop) {
    EXPECT_TRUE(report.stopped);
    EXPECT_FALSE(report.carried_out);
    EXPECT_EQ(skills.starts().size(), starts_at_interrupt) << "nothing starts after a STOP";
  } else {
    EXPECT_FALSE(report.stopped);
  }
  for (const auto& event : planner.events()) {
    if (event.kind == EventKind::decision) {
      EXPECT_FALSE(event.reason.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ManyMoments, InterruptAt,
                         ::testing::Combine(::testing::Values(Interrupt::stop, Interrupt::continue_task),
                                            ::testing::Values(0.0, 0.05, 0.1, 0.5, 1.0, 1.55, 2.0, 2.5, 3.0, 4.0, 6.0,
                                                              10.0, 30.0)));

TEST(Interrupts, ContinueEndsAFollowAndGoesOn) {
  FakeMap map;
  FakeSkills skills(map);
  skills.set_robot(7, 2);
  skills.script("follow", {run_until_stopped()});
  TaskPlanner planner(skills, map);
  PlanContext context;
  context.operator_place = "living room";
  planner.start({Frame{.task = "follow", .person = PersonRef{.me = true}}, Frame{.task = "talk", .text = "done"}}, context, 0.0);
  double now = 0.0;
  while (now < 20.0) {
    now += 0.1;
    skills.update(now);
    planner.step(now);
  }
  EXPECT_FALSE(planner.finished());
  planner.interrupt(Interrupt::continue_task, now);
  run(skills, planner, now, now + 100.0);
  ASSERT_TRUE(planner.finished());
  EXPECT_TRUE(planner.report().carried_out) << planner.report().to_text();
  EXPECT_EQ(planner.report().frames[0].outcome, Outcome::ended);
  EXPECT_EQ(skills.started_types().back(), "talk");
  EXPECT_GE(skills.count<tasks::StopTask>(), 1);
}

TEST(Interrupts, StopWaitsForTheTaskToConfirm) {
  FakeMap map;
  FakeSkills skills(map);
  skills.script("navigate", {run_until_stopped()});
  TaskPlanner planner(skills, map);
  PlanContext context;
  planner.start({Frame{.task = "navigate", .to = "bedroom"}}, context, 0.0);
  skills.update(0.1);
  planner.step(0.1);
  planner.interrupt(Interrupt::stop, 0.1);
  EXPECT_FALSE(planner.finished()) << "waits for the stopped status";
  EXPECT_EQ(skills.count<tasks::StopTask>(), 1);
  run(skills, planner, 0.1, 10.0);
  EXPECT_TRUE(planner.finished());
  EXPECT_TRUE(planner.report().stopped);
  EXPECT_EQ(planner.report().frames[0].outcome, Outcome::stopped);
}

TEST(Interrupts, StopOfAFrozenSkillEndsAfterTheStopTimeout) {
  FakeMap map;
  FakeSkills skills(map);
  skills.script("navigate", {freeze()});
  PlannerConfig config;
  config.stop_timeout = 2.0;
  TaskPlanner planner(skills, map, config);
  planner.start({Frame{.task = "navigate", .to = "bedroom"}}, PlanContext{}, 0.0);
  skills.update(0.1);
  planner.step(0.1);
  planner.interrupt(Interrupt::stop, 0.1);
  run(skills, planner, 0.1, 10.0);
  EXPECT_TRUE(planner.finished());
  EXPECT_LT(planner.report().ended, 3.0);
}

TEST(Interrupts, AnInterruptWhenNothingRunsIsHarmless) {
  FakeMap map;
  FakeSkills skills(map);
  TaskPlanner planner(skills, map);
  planner.interrupt(Interrupt::stop, 0.0);
  EXPECT_FALSE(planner.running());
  ASSERT_FALSE(planner.events().empty());
  EXPECT_EQ(planner.events().back().reason, "nothing_running");
}

}  // namespace
}  // namespace errand::planner
