// The DDS transport behaves like the in-process one (same requests, same order, same statuses),
// and adds what only a distributed system needs: lost skill servers, unserved types, several
// robots, restarted planners.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "dds_test_support.hpp"
#include "errand/transport/dds/dds_transport.hpp"
#include "errand/transport/in_process.hpp"

namespace errand::transport::dds {
namespace {

using namespace tasks;
using testing::eventually;

DdsOptions options_for(std::uint32_t domain, std::string ros_namespace, double lease = 3.0) {
  DdsOptions options;
  options.domain = domain;
  options.ros_namespace = testing::unique_namespace(ros_namespace);
  options.liveliness_lease = lease;
  options.heartbeat_period = lease / 10;
  return options;
}

StartTask start(std::uint64_t request_id, TaskType type, std::string location = "", std::string object = "") {
  StartTask request;
  request.request_id = request_id;
  request.info.type = std::move(type);
  request.info.location = std::move(location);
  request.info.object = std::move(object);
  return request;
}

TaskStatus status_of(std::uint64_t request_id, TaskType type, Status status, State state, double progress = 0) {
  TaskStatus message;
  message.request_id = request_id;
  message.type = std::move(type);
  message.status = status;
  message.state = state;
  message.progress = progress;
  return message;
}

// Collects from an endpoint until `count` messages arrived (or the limit passed).
template <typename Endpoint>
auto receive_at_least(Endpoint& endpoint, std::size_t count) {
  decltype(endpoint.receive()) all;
  eventually([&] {
    for (auto& message : endpoint.receive()) all.push_back(std::move(message));
    return all.size() >= count;
  });
  // Anything that would arrive after the expected messages is an error too: give it a moment.
  for (auto& message : endpoint.receive()) all.push_back(std::move(message));
  return all;
}

// The conversation of the contract, the same on both transports.
void expect_contract_conversation(Transport& planner_side, Transport& skill_side) {
  auto skills = skill_side.skill_endpoint();
  auto planner = planner_side.planner_endpoint();
  skills->announce(std::vector<TaskType>{"navigate", "grab"});
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();  // a skill loop runs meanwhile: heartbeats
    return planner->served_types() == std::vector<TaskType>{"grab", "navigate"};
  }));

  std::vector<TaskRequest> sent = {start(1, "navigate", "kitchen"), StopTask{1, "navigate"},
                                   CheckTaskStatus{""}, RestartTask{2, "navigate"}, start(3, "grab")};
  for (const auto& request : sent) planner->send(request);
  auto received = receive_at_least(*skills, sent.size());
  // On the wire a request id may carry the planner's session in its high bits; the skill side
  // echoes whatever id it received, and the planner gets its own ids back.
  std::map<std::uint64_t, std::uint64_t> wire_ids;
  for (auto& request : received) {
    std::visit(
        [&](auto& message) {
          if constexpr (requires { message.request_id; }) {
            std::uint64_t local = message.request_id & ((std::uint64_t{1} << 40) - 1);
            wire_ids[local] = message.request_id;
            message.request_id = local;
          }
        },
        request);
  }
  EXPECT_EQ(received, sent);

  std::vector<TaskStatus> published = {
      status_of(1, "navigate", Status::RUNNING, State::PERFORMING_TASK, 0.5),
      status_of(1, "navigate", Status::ERROR, State::CLEANING_UP),
      status_of(0, "grab", Status::NOT_STARTED, State::READY),
      status_of(2, "navigate", Status::SUCCESS, State::READY, 1.0),
  };
  for (auto status : published) {
    if (status.request_id != 0) status.request_id = wire_ids[status.request_id];
    skills->publish(status);
  }
  EXPECT_EQ(receive_at_least(*planner, published.size()), published);
}

TEST(DdsTransport, CarriesTheContractConversationLikeTheInProcessTransport) {
  InProcessTransport in_process;
  expect_contract_conversation(in_process, in_process);

  testing::use_loopback_config();
  DdsTransport planner_process(options_for(42, "robot1"));
  DdsTransport skill_process(options_for(42, "robot1"));
  expect_contract_conversation(planner_process, skill_process);
}

TEST(DdsTransport, EveryPlannerEndpointSeesEveryStatus) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(43, "robot1"));
  DdsTransport monitor_process(options_for(43, "robot1"));
  DdsTransport skill_process(options_for(43, "robot1"));
  auto planner = planner_process.planner_endpoint();
  auto monitor = monitor_process.planner_endpoint();
  auto skills = skill_process.skill_endpoint();
  skills->announce(std::vector<TaskType>{"say"});
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();
    return planner->served_types() == std::vector<TaskType>{"say"} && !monitor->served_types().empty();
  }));
  planner->send(start(5, "say"));
  auto requests = receive_at_least(*skills, 1);
  ASSERT_EQ(requests.size(), 1u);
  auto wire_id = std::get<StartTask>(requests[0]).request_id;
  EXPECT_NE(wire_id, 5u) << "the wire id carries the planner's session";
  skills->publish(status_of(wire_id, "say", Status::SUCCESS, State::READY, 1));
  auto mine = receive_at_least(*planner, 1);
  ASSERT_EQ(mine.size(), 1u);
  EXPECT_EQ(mine[0].request_id, 5u) << "the planner gets its own id back";
  auto seen = receive_at_least(*monitor, 1);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].request_id, wire_id) << "another planner sees the wire id, never one of its own";
}

TEST(DdsTransport, RequestsForTypesNobodyServesAreAnsweredAtOnce) {
  testing::use_loopback_config();
  DdsTransport process(options_for(44, "robot1"));
  auto planner = process.planner_endpoint();
  planner->send(start(9, "fly"));
  auto statuses = planner->receive();
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].request_id, 9u);
  EXPECT_EQ(statuses[0].status, Status::ERROR);
  EXPECT_EQ(statuses[0].reason, tasks::Reason::unknown_task);
  EXPECT_NE(statuses[0].info.find("'fly'"), std::string::npos) << statuses[0].info;
}

TEST(DdsTransport, EachServerReceivesOnlyTheRequestsForItsTypes) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(45, "robot1"));
  DdsTransport base_process(options_for(45, "robot1"));
  DdsTransport arm_process(options_for(45, "robot1"));
  auto planner = planner_process.planner_endpoint();
  auto base = base_process.skill_endpoint();
  auto arm = arm_process.skill_endpoint();
  base->announce(std::vector<TaskType>{"navigate"});
  arm->announce(std::vector<TaskType>{"grab"});
  ASSERT_TRUE(eventually([&] {
    (void)base->receive();
    (void)arm->receive();
    return planner->served_types() == std::vector<TaskType>{"grab", "navigate"};
  }));
  planner->send(start(1, "navigate"));
  planner->send(start(2, "grab"));
  planner->send(CheckTaskStatus{""});
  auto base_requests = receive_at_least(*base, 2);
  auto arm_requests = receive_at_least(*arm, 2);
  ASSERT_EQ(base_requests.size(), 2u);
  ASSERT_EQ(arm_requests.size(), 2u);
  EXPECT_EQ(std::get<StartTask>(base_requests[0]).info.type, "navigate");
  EXPECT_EQ(std::get<StartTask>(arm_requests[0]).info.type, "grab");
  EXPECT_TRUE(std::holds_alternative<CheckTaskStatus>(base_requests[1]));
  EXPECT_TRUE(std::holds_alternative<CheckTaskStatus>(arm_requests[1]));
}

TEST(DdsTransport, AServerThatLeavesEndsItsOpenRequests) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(46, "robot1"));
  auto planner = planner_process.planner_endpoint();
  auto skill_process = std::make_unique<DdsTransport>(options_for(46, "robot1"));
  auto skills = skill_process->skill_endpoint();
  skills->announce(std::vector<TaskType>{"navigate"});
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();
    return !planner->served_types().empty();
  }));
  planner->send(start(1, "navigate", "kitchen"));
  ASSERT_EQ(receive_at_least(*skills, 1).size(), 1u);
  skills.reset();
  skill_process.reset();

  auto statuses = receive_at_least(*planner, 1);
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].request_id, 1u);
  EXPECT_EQ(statuses[0].status, Status::ERROR);
  EXPECT_EQ(statuses[0].reason, skill_server_lost);
  EXPECT_TRUE(planner->served_types().empty());
}

TEST(DdsTransport, AServerWhoseLoopFreezesIsLostWhenItsLeaseRunsOut) {
  testing::use_loopback_config();
  DdsTransport planner_process(options_for(47, "robot1"));
  DdsTransport skill_process(options_for(47, "robot1", /*lease=*/0.6));
  auto planner = planner_process.dds_planner_endpoint();
  auto skills = skill_process.skill_endpoint();
  skills->announce(std::vector<TaskType>{"grab"});
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();
    return !planner->served_types().empty();
  }));
  planner->send(start(3, "grab", "", "cup"));
  auto requests = receive_at_least(*skills, 1);
  ASSERT_EQ(requests.size(), 1u);
  auto wire_id = std::get<StartTask>(requests[0]).request_id;
  // The skill loop stops stepping (no receive, no publish): its heartbeats stop.
  auto statuses = receive_at_least(*planner, 1);
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_EQ(statuses[0].request_id, 3u);
  EXPECT_EQ(statuses[0].reason, skill_server_lost);
  auto servers = planner->servers();
  ASSERT_EQ(servers.size(), 1u);
  EXPECT_FALSE(servers[0].alive);

  // It comes back: its types are served again, and a late status of the lost request is not
  // delivered after the request already ended.
  skills->publish(status_of(wire_id, "grab", Status::RUNNING, State::PERFORMING_TASK));
  std::vector<TaskStatus> late;
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();
    for (auto& status : planner->receive()) late.push_back(status);
    return !planner->served_types().empty();
  }));
  eventually([&] {
    for (auto& status : planner->receive()) late.push_back(status);
    return false;
  }, std::chrono::milliseconds(300));
  EXPECT_TRUE(late.empty());
}

TEST(DdsTransport, TwoRobotsOnOneDomainDoNotHearEachOther) {
  testing::use_loopback_config();
  DdsTransport robot1_planner(options_for(48, "robot1"));
  DdsTransport robot2_planner(options_for(48, "robot2"));
  DdsTransport robot1_skills(options_for(48, "robot1"));
  DdsTransport robot2_skills(options_for(48, "robot2"));
  auto planner1 = robot1_planner.planner_endpoint();
  auto planner2 = robot2_planner.planner_endpoint();
  auto skills1 = robot1_skills.skill_endpoint();
  auto skills2 = robot2_skills.skill_endpoint();
  skills1->announce(std::vector<TaskType>{"navigate"});
  skills2->announce(std::vector<TaskType>{"say"});
  ASSERT_TRUE(eventually([&] {
    (void)skills1->receive();
    (void)skills2->receive();
    return planner1->served_types() == std::vector<TaskType>{"navigate"} &&
           planner2->served_types() == std::vector<TaskType>{"say"};
  }));
  planner1->send(start(1, "navigate"));
  planner2->send(start(1, "say"));
  auto at_robot1 = receive_at_least(*skills1, 1);
  auto at_robot2 = receive_at_least(*skills2, 1);
  ASSERT_EQ(at_robot1.size(), 1u);
  ASSERT_EQ(at_robot2.size(), 1u);
  EXPECT_EQ(std::get<StartTask>(at_robot1[0]).info.type, "navigate");
  EXPECT_EQ(std::get<StartTask>(at_robot2[0]).info.type, "say");
}

TEST(DdsTransport, ARestartedPlannerSeesTheTaskItsPreviousRunLeftRunning) {
  testing::use_loopback_config();
  DdsTransport skill_process(options_for(49, "robot1"));
  auto skills = skill_process.skill_endpoint();
  skills->announce(std::vector<TaskType>{"navigate"});
  std::uint64_t left_running = 0;
  {
    DdsTransport first_run(options_for(49, "robot1"));
    auto planner = first_run.planner_endpoint();
    ASSERT_TRUE(eventually([&] {
      (void)skills->receive();
      return !planner->served_types().empty();
    }));
    planner->send(start(1, "navigate"));
    auto requests = receive_at_least(*skills, 1);
    ASSERT_EQ(requests.size(), 1u);
    left_running = std::get<StartTask>(requests[0]).request_id;
  }
  DdsTransport second_run(options_for(49, "robot1"));
  auto planner = second_run.dds_planner_endpoint();
  std::vector<TaskStatus> strays;
  planner->on_stray_task([&](const TaskStatus& status) { strays.push_back(status); });
  planner->deliver_foreign_statuses(false);
  ASSERT_TRUE(eventually([&] {
    (void)skills->receive();
    return !planner->served_types().empty();
  }));
  skills->publish(status_of(left_running, "navigate", Status::RUNNING, State::PERFORMING_TASK, 0.3));
  EXPECT_TRUE(eventually([&] {
    EXPECT_TRUE(planner->receive().empty()) << "a previous run's status is never taken as this run's";
    return !strays.empty();
  }));
  ASSERT_EQ(strays.size(), 1u);
  planner->stop_stray(strays[0]);
  auto requests = receive_at_least(*skills, 1);
  ASSERT_EQ(requests.size(), 1u);
  EXPECT_EQ(std::get<StopTask>(requests[0]), (StopTask{left_running, "navigate"}));
}

}  // namespace
}  // namespace errand::transport::dds
