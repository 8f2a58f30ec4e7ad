#include "errand/transport/in_process.hpp"

#include <gtest/gtest.h>

namespace errand::transport {
namespace {

using tasks::CheckTaskStatus;
using tasks::StartTask;
using tasks::StopTask;

TaskStatus status_for(std::uint64_t id) {
  TaskStatus status;
  status.request_id = id;
  status.type = "navigate";
  return status;
}

TEST(InProcessTransport, RequestsArriveInSendOrder) {
  InProcessTransport transport;
  auto planner = transport.planner_endpoint();
  auto skills = transport.skill_endpoint();
  StartTask start;
  start.request_id = 1;
  start.info.type = "navigate";
  planner->send(start);
  planner->send(StopTask{1, "navigate"});
  planner->send(CheckTaskStatus{""});
  auto requests = skills->receive();
  ASSERT_EQ(requests.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<StartTask>(requests[0]));
  EXPECT_TRUE(std::holds_alternative<StopTask>(requests[1]));
  EXPECT_TRUE(std::holds_alternative<CheckTaskStatus>(requests[2]));
  EXPECT_TRUE(skills->receive().empty());
}

TEST(InProcessTransport, EveryPlannerSubscriberGetsEveryStatusInOrder) {
  InProcessTransport transport;
  auto planner = transport.planner_endpoint();
  auto monitor = transport.planner_endpoint();
  auto skills = transport.skill_endpoint();
  for (std::uint64_t id = 1; id <= 3; ++id) skills->publish(status_for(id));
  for (auto* endpoint : {planner.get(), monitor.get()}) {
    auto statuses = endpoint->receive();
    ASSERT_EQ(statuses.size(), 3u);
    EXPECT_EQ(statuses[0].request_id, 1u);
    EXPECT_EQ(statuses[2].request_id, 3u);
  }
}

TEST(InProcessTransport, EverySkillServerGetsEveryRequest) {
  InProcessTransport transport;
  auto planner = transport.planner_endpoint();
  auto arm = transport.skill_endpoint();
  auto base = transport.skill_endpoint();
  planner->send(CheckTaskStatus{""});
  EXPECT_EQ(arm->receive().size(), 1u);
  EXPECT_EQ(base->receive().size(), 1u);
}

TEST(InProcessTransport, ServedTypesAreTheUnionOfAnnouncements) {
  InProcessTransport transport;
  auto planner = transport.planner_endpoint();
  auto arm = transport.skill_endpoint();
  auto base = transport.skill_endpoint();
  arm->announce(std::vector<TaskType>{"grab", "place"});
  base->announce(std::vector<TaskType>{"navigate", "grab"});
  EXPECT_EQ(planner->served_types(), (std::vector<TaskType>{"grab", "navigate", "place"}));
  base.reset();  // a server that goes away no longer serves its types
  EXPECT_EQ(planner->served_types(), (std::vector<TaskType>{"grab", "place"}));
}

TEST(InProcessTransport, MessagesSentBeforeAnEndpointExistedAreNotReplayed) {
  InProcessTransport transport;
  auto skills = transport.skill_endpoint();
  skills->publish(status_for(1));
  auto late = transport.planner_endpoint();
  EXPECT_TRUE(late->receive().empty());
}

TEST(InProcessTransport, EndpointsOutliveTheTransport) {
  std::unique_ptr<PlannerEndpoint> planner;
  std::unique_ptr<SkillEndpoint> skills;
  {
    InProcessTransport transport;
    planner = transport.planner_endpoint();
    skills = transport.skill_endpoint();
  }
  skills->publish(status_for(4));
  EXPECT_EQ(planner->receive().size(), 1u);
}

}  // namespace
}  // namespace errand::transport
