#include <gtest/gtest.h>

#include "test_tasks.hpp"

namespace errand::tasks {
namespace {

using testing::ScriptedTask;
using testing::start_request;

class StateMachine : public ::testing::Test {
 protected:
  StateMachine() { task.configure(TaskDeclaration{"scripted", ScriptedTask::provided_parameters()}, 10.0); }
  ScriptedTask task{1.0};
};

TEST_F(StateMachine, StartsReadyAndNotStarted) {
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::NOT_STARTED);
  EXPECT_EQ(task.status().type, "scripted");
}

TEST_F(StateMachine, StartRunsThenSucceedsCleansUpAndIsReadyAgain) {
  ASSERT_TRUE(task.start(start_request(7, "scripted"), 0.0));
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_EQ(task.outcome(), Status::RUNNING);
  EXPECT_EQ(task.starts, 1);
  task.update(0.5);
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_NEAR(task.status().progress, 0.5, 1e-9);
  task.update(1.0);
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
  EXPECT_EQ(task.cleanups, 1);
  EXPECT_EQ(task.aborts, 0);
  TaskStatus status = task.status();
  EXPECT_EQ(status.request_id, 7u);
  EXPECT_EQ(status.progress, 1.0);
  EXPECT_EQ(parameter_or(status.results, "answer"), "42");
}

TEST_F(StateMachine, SuccessInsideStartIsReadyAtOnce) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "instant"), 0.0));
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
}

TEST_F(StateMachine, CleanupThatTakesStepsStaysCleaningUp) {
  ScriptedTask slow(1.0, 2);
  slow.configure(TaskDeclaration{"slow", ScriptedTask::provided_parameters()}, 0.0);
  ASSERT_TRUE(slow.start(start_request(1, "slow"), 0.0));
  slow.update(1.0);
  EXPECT_EQ(slow.state(), State::CLEANING_UP);
  EXPECT_EQ(slow.outcome(), Status::SUCCESS);
  slow.update(1.1);
  EXPECT_EQ(slow.state(), State::CLEANING_UP);
  slow.update(1.2);
  EXPECT_EQ(slow.state(), State::READY);
  EXPECT_EQ(slow.cleanups, 3);
}

TEST_F(StateMachine, HoldFinishedStaysFinishedUntilStopped) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "", {{"hold_finished", "true"}}), 0.0));
  task.update(1.0);
  EXPECT_EQ(task.state(), State::FINISHED);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
  EXPECT_EQ(task.cleanups, 0);
  task.stop({0, "scripted"}, 2.0);
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
  EXPECT_EQ(task.cleanups, 1);
}

TEST_F(StateMachine, StartWhileFinishedCleansUpThenStarts) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "", {{"hold_finished", "true"}}), 0.0));
  task.update(1.0);
  ASSERT_TRUE(task.start(start_request(2, "scripted"), 2.0));
  EXPECT_EQ(task.cleanups, 1);
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_EQ(task.status().request_id, 2u);
}

TEST_F(StateMachine, FailureGoesToErrorWithReasonAndHalts) {
  ASSERT_TRUE(task.start(start_request(3, "scripted", "", {{"fail", "grasp_failed"}}), 0.0));
  task.update(1.0);
  EXPECT_EQ(task.state(), State::ERROR);
  EXPECT_EQ(task.outcome(), Status::ERROR);
  EXPECT_EQ(task.reason(), Reason::grasp_failed);
  EXPECT_EQ(task.aborts, 1);
  EXPECT_FALSE(task.status().info.empty());
}

TEST_F(StateMachine, ErrorStaysUntilStopThenReadyKeepingTheReason) {
  ASSERT_TRUE(task.start(start_request(3, "scripted", "", {{"fail", "not_found"}}), 0.0));
  task.update(1.0);
  task.update(5.0);
  EXPECT_EQ(task.state(), State::ERROR);
  task.stop({3, "scripted"}, 6.0);
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.reason(), Reason::not_found);
  EXPECT_EQ(task.cleanups, 1);
}

TEST_F(StateMachine, StartWhileInErrorCleansUpAndStarts) {
  ASSERT_TRUE(task.start(start_request(3, "scripted", "", {{"fail", "not_found"}}), 0.0));
  task.update(1.0);
  ASSERT_TRUE(task.start(start_request(4, "scripted"), 2.0));
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_EQ(task.reason(), Reason::none);
  task.update(3.0);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
}

TEST_F(StateMachine, TimeoutEndsAFrozenTaskInError) {
  ASSERT_TRUE(task.start(start_request(5, "scripted", "", {{"freeze", "true"}}), 0.0));
  task.update(9.9);
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  task.update(10.0);
  EXPECT_EQ(task.state(), State::ERROR);
  EXPECT_EQ(task.reason(), Reason::timeout);
  EXPECT_EQ(task.aborts, 1);
}

TEST_F(StateMachine, RequestTimeoutParameterOverridesConfig) {
  ASSERT_TRUE(task.start(start_request(5, "scripted", "", {{"freeze", "true"}, {"timeout", "2"}}), 0.0));
  task.update(2.0);
  EXPECT_EQ(task.reason(), Reason::timeout);
}

TEST_F(StateMachine, UntimedTaskNeverTimesOut) {
  ScriptedTask untimed;
  untimed.configure(TaskDeclaration{"untimed", ScriptedTask::provided_parameters()}, 0.0);
  ASSERT_TRUE(untimed.start(start_request(1, "untimed", "", {{"freeze", "true"}}), 0.0));
  untimed.update(1e6);
  EXPECT_EQ(untimed.state(), State::PERFORMING_TASK);
}

TEST_F(StateMachine, StopWhileRunningAbortsCleansUpAndReportsStopped) {
  ASSERT_TRUE(task.start(start_request(6, "scripted"), 0.0));
  task.update(0.5);
  task.stop({6, "scripted"}, 0.6);
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::ERROR);
  EXPECT_EQ(task.reason(), Reason::stopped);
  EXPECT_EQ(task.aborts, 1);
  EXPECT_EQ(task.cleanups, 1);
  task.update(5.0);
  EXPECT_EQ(task.state(), State::READY);
}

TEST_F(StateMachine, StaleStopForAnotherRequestIsIgnored) {
  ASSERT_TRUE(task.start(start_request(6, "scripted"), 0.0));
  task.stop({5, "scripted"}, 0.1);
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
}

TEST_F(StateMachine, StopWhenReadyChangesNothing) {
  task.stop({0, "scripted"}, 0.0);
  EXPECT_EQ(task.state(), State::READY);
  EXPECT_EQ(task.outcome(), Status::NOT_STARTED);
  EXPECT_EQ(task.cleanups, 0);
}

TEST_F(StateMachine, StartWhileRunningIsRefused) {
  ASSERT_TRUE(task.start(start_request(1, "scripted"), 0.0));
  EXPECT_FALSE(task.start(start_request(2, "scripted"), 0.1));
  EXPECT_EQ(task.status().request_id, 1u);
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
}

TEST_F(StateMachine, RestartRepeatsTheLastRequestFromTheBeginning) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "hello"), 0.0));
  task.update(0.8);
  ASSERT_TRUE(task.restart({9, "scripted"}, 0.9));
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_EQ(task.starts, 2);
  EXPECT_EQ(task.aborts, 1);
  EXPECT_EQ(task.last_text, "hello");
  EXPECT_EQ(task.status().request_id, 9u);
  task.update(1.5);  // the new run started at 0.9: not done yet
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  task.update(2.0);
  EXPECT_EQ(task.outcome(), Status::SUCCESS);
}

TEST_F(StateMachine, RestartAfterErrorAndAfterSuccess) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "", {{"fail", "unreachable"}}), 0.0));
  task.update(1.0);
  ASSERT_TRUE(task.restart({0, "scripted"}, 2.0));
  EXPECT_EQ(task.state(), State::PERFORMING_TASK);
  EXPECT_EQ(task.status().request_id, 1u);
  ScriptedTask other;
  other.configure(TaskDeclaration{"other", ScriptedTask::provided_parameters()}, 0.0);
  ASSERT_TRUE(other.start(start_request(1, "other", "instant"), 0.0));
  ASSERT_TRUE(other.restart({2, "other"}, 1.0));
  EXPECT_EQ(other.starts, 2);
}

TEST_F(StateMachine, RestartWithoutAnyRequestIsRefused) {
  EXPECT_FALSE(task.restart({1, "scripted"}, 0.0));
  EXPECT_EQ(task.state(), State::READY);
}

TEST_F(StateMachine, StartDuringSlowCleanupWaitsForIt) {
  ScriptedTask slow(1.0, 2);
  slow.configure(TaskDeclaration{"slow", ScriptedTask::provided_parameters()}, 0.0);
  ASSERT_TRUE(slow.start(start_request(1, "slow"), 0.0));
  slow.update(1.0);
  ASSERT_TRUE(slow.start(start_request(2, "slow"), 1.05));
  EXPECT_EQ(slow.state(), State::CLEANING_UP);
  EXPECT_TRUE(slow.has_pending_start());
  slow.update(1.1);
  slow.update(1.2);
  EXPECT_EQ(slow.state(), State::PERFORMING_TASK);
  EXPECT_EQ(slow.status().request_id, 2u);
}

TEST_F(StateMachine, StopCancelsAPendingStart) {
  ScriptedTask slow(1.0, 2);
  slow.configure(TaskDeclaration{"slow", ScriptedTask::provided_parameters()}, 0.0);
  ASSERT_TRUE(slow.start(start_request(1, "slow"), 0.0));
  slow.update(1.0);
  ASSERT_TRUE(slow.start(start_request(2, "slow"), 1.05));
  slow.stop({2, "slow"}, 1.06);
  slow.update(1.1);
  slow.update(1.2);
  EXPECT_EQ(slow.state(), State::READY);
  EXPECT_EQ(slow.starts, 1);
}

TEST_F(StateMachine, SkillThatThrowsEndsInErrorNotACrash) {
  ASSERT_TRUE(task.start(start_request(1, "scripted", "throw"), 0.0));
  EXPECT_EQ(task.state(), State::ERROR);
  EXPECT_EQ(task.reason(), Reason::internal_error);
  EXPECT_NE(task.status().info.find("broken skill"), std::string::npos);
}

TEST_F(StateMachine, ChangesAreReportedOnce) {
  EXPECT_FALSE(task.take_changed());
  ASSERT_TRUE(task.start(start_request(1, "scripted"), 0.0));
  EXPECT_TRUE(task.take_changed());
  EXPECT_FALSE(task.take_changed());
  task.update(0.001);  // progress below one percent: nothing to report
  EXPECT_FALSE(task.take_changed());
  task.update(0.5);
  EXPECT_TRUE(task.take_changed());
}

}  // namespace
}  // namespace errand::tasks
