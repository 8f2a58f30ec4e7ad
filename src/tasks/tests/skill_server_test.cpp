#include "errand/tasks/skill_server.hpp"

#include <gtest/gtest.h>

#include "test_tasks.hpp"

namespace errand::tasks {
namespace {

using testing::start_request;

class Server : public ::testing::Test {
 protected:
  static TaskRegistry make_registry() {
    TaskRegistry registry;
    registry.add<testing::ScriptedTask>("navigate", 1.0);
    registry.add<testing::ScriptedTask>("talk", 0.5);
    return registry;
  }
  static TaskConfig make_config() {
    TaskConfig config;
    config.default_timeout = 30.0;
    config.timeouts["talk"] = 3.0;
    return config;
  }
  TaskRegistry registry = make_registry();
  SkillServer server{registry, make_config()};
};

TEST_F(Server, ServesTheRegisteredTypesWithTheirTimeouts) {
  EXPECT_EQ(server.served_types(), (std::vector<TaskType>{"navigate", "talk"}));
  EXPECT_TRUE(server.serves("talk"));
  EXPECT_FALSE(server.serves("fly"));
  EXPECT_EQ(server.task("navigate")->timeout(), 30.0);
  EXPECT_EQ(server.task("talk")->timeout(), 3.0);
}

TEST_F(Server, UnknownTypeIsAnsweredWithUnknownTask) {
  server.handle(start_request(11, "fly"));
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].request_id, 11u);
  EXPECT_EQ(statuses[0].type, "fly");
  EXPECT_EQ(statuses[0].status, Status::ERROR);
  EXPECT_EQ(statuses[0].reason, Reason::unknown_task);
  server.handle(StopTask{12, "fly"});
  server.handle(CheckTaskStatus{"fly"});
  statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_EQ(statuses[1].reason, Reason::unknown_task);
}

TEST_F(Server, StartIsAnsweredAndProgressPublishedUntilSuccess) {
  server.update(0.0);
  server.handle(start_request(1, "navigate"));
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].status, Status::RUNNING);
  EXPECT_EQ(statuses[0].state, State::PERFORMING_TASK);
  server.update(0.5);
  statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_NEAR(statuses[0].progress, 0.5, 1e-9);
  EXPECT_EQ(statuses[0].stamp, 0.5);
  server.update(1.0);
  statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].status, Status::SUCCESS);
  EXPECT_EQ(statuses[0].state, State::READY);
  server.update(2.0);
  EXPECT_TRUE(server.take_statuses().empty());  // nothing changed, nothing published
}

TEST_F(Server, CheckStatusWithTypeAnswersThatTask) {
  server.handle(CheckTaskStatus{"talk"});
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].type, "talk");
  EXPECT_EQ(statuses[0].status, Status::NOT_STARTED);
  EXPECT_EQ(statuses[0].state, State::READY);
}

TEST_F(Server, CheckStatusWithoutTypeMakesEveryTaskAnswerEvenIdle) {
  server.handle(start_request(1, "navigate"));
  (void)server.take_statuses();
  server.handle(CheckTaskStatus{});
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_EQ(statuses[0].type, "navigate");
  EXPECT_EQ(statuses[0].status, Status::RUNNING);
  EXPECT_EQ(statuses[1].type, "talk");
  EXPECT_EQ(statuses[1].status, Status::NOT_STARTED);
}

TEST_F(Server, BusyTaskRefusesASecondStartAndKeepsTheFirst) {
  server.handle(start_request(1, "navigate"));
  (void)server.take_statuses();
  server.handle(start_request(2, "navigate"));
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].request_id, 2u);
  EXPECT_EQ(statuses[0].reason, Reason::busy);
  EXPECT_EQ(server.status_of("navigate").request_id, 1u);
  EXPECT_EQ(server.status_of("navigate").status, Status::RUNNING);
}

TEST_F(Server, StopIsAnsweredWithStopped) {
  server.handle(start_request(1, "navigate"));
  server.handle(StopTask{1, "navigate"});
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 2u);
  EXPECT_EQ(statuses[1].reason, Reason::stopped);
  EXPECT_EQ(statuses[1].state, State::READY);
}

TEST_F(Server, RestartWithoutEarlierRunIsRefused) {
  server.handle(RestartTask{3, "talk"});
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].reason, Reason::nothing_to_restart);
}

TEST_F(Server, TimeoutFromConfigIsReported) {
  server.handle(start_request(1, "talk", "", {{"freeze", "true"}}));
  server.update(2.9);
  server.update(3.0);
  auto statuses = server.take_statuses();
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back().status, Status::ERROR);
  EXPECT_EQ(statuses.back().state, State::ERROR);
  EXPECT_EQ(statuses.back().reason, Reason::timeout);
}

TEST_F(Server, DecoratorFillsRobotState) {
  server.set_status_decorator([](TaskStatus& status) {
    status.robot_pose = {1.0, 2.0, 0.5};
    status.holding = "cup_1";
  });
  server.handle(CheckTaskStatus{"talk"});
  auto statuses = server.take_statuses();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].robot_pose, (Pose{1.0, 2.0, 0.5}));
  EXPECT_EQ(statuses[0].holding, "cup_1");
}

}  // namespace
}  // namespace errand::tasks
