// Every errand message survives the trip through its generated C type and through DDS itself
// unchanged, and the types and topics carry ROS 2's names.
#include <gtest/gtest.h>

#include <cstring>

#include "dds_test_support.hpp"
#include "errand/transport/dds/endpoints.hpp"

namespace errand::transport::dds {
namespace {

using namespace tasks;

TaskInfo full_info() {
  TaskInfo info;
  info.type = "bring";
  info.location = "kitchen";
  info.object = "cup_1";
  info.category = "drink";
  info.person = {"Jane", "waving", "sitting", "white", "coat", "living room", true};
  info.text = "take the cup and bring it to Jane";
  info.parameters = {{"to", "jane"}, {"from", "kitchen table"}, {"to", "again: keys repeat"}};
  return info;
}

TaskStatus full_status() {
  TaskStatus status;
  status.request_id = 0xFFFFFFFFFFFFFFF0ull;
  status.type = "find_object";
  status.status = Status::ERROR;
  status.state = State::CLEANING_UP;
  status.info = "I could not find the cup — ünïcode survives";
  status.reason = tasks::Reason::not_found;
  status.progress = 0.375;
  status.results = {{"object_id", "cup_1"}, {"object_id", "cup_2"}, {"count", "2"}};
  status.robot_pose = {1.5, -2.25, 3.0};
  status.holding = "apple_3";
  status.stamp = 12345.678;
  return status;
}

template <typename Message>
Message through_c(const Message& message) {
  OwnedSample<typename Wire<Message>::CType> sample(Wire<Message>::descriptor());
  to_wire(message, sample.get());
  return from_wire(sample.get());
}

TEST(WireConversion, EveryMessageRoundTripsThroughItsCType) {
  EXPECT_EQ(through_c(StartTask{42, full_info()}), (StartTask{42, full_info()}));
  EXPECT_EQ(through_c(StartTask{}), StartTask{});
  EXPECT_EQ(through_c(StopTask{7, "navigate"}), (StopTask{7, "navigate"}));
  EXPECT_EQ(through_c(RestartTask{8, "grab"}), (RestartTask{8, "grab"}));
  EXPECT_EQ(through_c(CheckTaskStatus{""}), CheckTaskStatus{""});
  EXPECT_EQ(through_c(CheckTaskStatus{"say"}), CheckTaskStatus{"say"});
  EXPECT_EQ(through_c(full_status()), full_status());
  EXPECT_EQ(through_c(TaskStatus{}), TaskStatus{});
  ServedTasks served{"host/12/sim",
                     {{"navigate", {{"x", tasks::ParameterType::number, "", "metres", false}}},
                      {"grab", {{"from", tasks::ParameterType::text, "", "where", false},
                                {"force", tasks::ParameterType::integer, "3", "newtons", true}}}},
                     3.5};
  EXPECT_EQ(through_c(served), served);
  EXPECT_EQ(through_c(ServedTasks{}), ServedTasks{});
  EXPECT_EQ(through_c(StringMessage{"go to the kitchen"}), StringMessage{"go to the kitchen"});
}

TEST(WireConversion, EveryReasonTravelsAsItsWireStringAndAForeignOneBecomesInternalError) {
  for (int code = 0; code <= static_cast<int>(tasks::Reason::internal_error); ++code) {
    TaskStatus status = full_status();
    status.reason = static_cast<tasks::Reason>(code);
    EXPECT_EQ(through_c(status), status) << code;
  }
  OwnedSample<Wire<TaskStatus>::CType> sample(Wire<TaskStatus>::descriptor());
  to_wire(full_status(), sample.get());
  dds_string_free(sample.get().reason);
  sample.get().reason = dds_string_dup("gripper_on_fire");
  TaskStatus foreign = from_wire(sample.get());
  EXPECT_EQ(foreign.reason, tasks::Reason::internal_error);
  EXPECT_NE(foreign.info.find("'gripper_on_fire'"), std::string::npos) << foreign.info;
}

TEST(WireConversion, AServedTasksWhoseParameterNamesATypeItDoesNotServeIsRefused) {
  ServedTasks served{"host/12/sim", {{"grab", {{"from", tasks::ParameterType::text, "", "where", false}}}}, 1.0};
  OwnedSample<Wire<ServedTasks>::CType> sample(Wire<ServedTasks>::descriptor());
  to_wire(served, sample.get());
  dds_string_free(sample.get().parameters._buffer[0].task);
  sample.get().parameters._buffer[0].task = dds_string_dup("navigate");
  EXPECT_THROW((void)from_wire(sample.get()), BadMessage);
  dds_string_free(sample.get().parameters._buffer[0].task);
  sample.get().parameters._buffer[0].task = dds_string_dup("grab");
  sample.get().parameters._buffer[0].type = 9;
  EXPECT_THROW((void)from_wire(sample.get()), BadMessage);
}

TEST(WireConversion, EveryStatusAndStateValueRoundTrips) {
  for (auto status : {Status::NOT_STARTED, Status::RUNNING, Status::ERROR, Status::SUCCESS}) {
    for (auto state : {State::READY, State::PERFORMING_TASK, State::ERROR, State::CLEANING_UP, State::FINISHED}) {
      TaskStatus message;
      message.status = status;
      message.state = state;
      EXPECT_EQ(through_c(message), message);
    }
  }
}

TEST(WireConversion, UnknownEnumValuesAreRejectedWithTheRequest) {
  OwnedSample<errand_msgs_msg_dds__TaskStatus_> sample(Wire<TaskStatus>::descriptor());
  to_wire(full_status(), sample.get());
  sample.get().status = 9;
  try {
    (void)from_wire(sample.get());
    FAIL() << "status 9 was accepted";
  } catch (const BadMessage& error) {
    EXPECT_NE(std::string(error.what()).find("unknown status 9"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("find_object"), std::string::npos) << error.what();
  }
  sample.get().status = 1;
  sample.get().state = 5;
  EXPECT_THROW((void)from_wire(sample.get()), BadMessage);
}

TEST(WireNames, TypesAndTopicsFollowRos2) {
  EXPECT_STREQ(Wire<StartTask>::descriptor().m_typename, "errand_msgs::msg::dds_::StartTask_");
  EXPECT_STREQ(Wire<StopTask>::descriptor().m_typename, "errand_msgs::msg::dds_::StopTask_");
  EXPECT_STREQ(Wire<RestartTask>::descriptor().m_typename, "errand_msgs::msg::dds_::RestartTask_");
  EXPECT_STREQ(Wire<CheckTaskStatus>::descriptor().m_typename, "errand_msgs::msg::dds_::CheckTaskStatus_");
  EXPECT_STREQ(Wire<TaskStatus>::descriptor().m_typename, "errand_msgs::msg::dds_::TaskStatus_");
  EXPECT_STREQ(Wire<ServedTasks>::descriptor().m_typename, "errand_msgs::msg::dds_::ServedTasks_");
  EXPECT_STREQ(Wire<StringMessage>::descriptor().m_typename, "std_msgs::msg::dds_::String_");
  EXPECT_EQ(ros_topic_name("robot1", "start_task"), "rt/robot1/start_task");
  EXPECT_EQ(ros_topic_name("/house/robot_2/", "command"), "rt/house/robot_2/command");
}

TEST(WireNames, BadNamespacesAreRefusedWithTheReason) {
  EXPECT_THROW((void)ros_topic_name("", "command"), std::invalid_argument);
  EXPECT_THROW((void)ros_topic_name("/", "command"), std::invalid_argument);
  EXPECT_THROW((void)ros_topic_name("robot 1", "command"), std::invalid_argument);
  EXPECT_THROW((void)ros_topic_name("2robot", "command"), std::invalid_argument);
  EXPECT_THROW((void)ros_topic_name("a//b", "command"), std::invalid_argument);
  try {
    (void)ros_topic_name("house/kitchen-bot", "command");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("'kitchen-bot'"), std::string::npos) << error.what();
  }
}

TEST(WireOverDds, EveryMessageRoundTripsBetweenParticipants) {
  testing::use_loopback_config();
  Entity sender = make_participant(41);
  Entity receiver = make_participant(41);
  // transient_local: the sample written before discovery completes still reaches the reader.
  auto round_trip = [&](const auto& message, const std::string& name) {
    std::string topic = ros_topic_name(testing::unique_namespace("test"), name);
    using Message = std::decay_t<decltype(message)>;
    Qos qos = Qos().reliable().keep_all().transient_local();
    Reader<Message> reader(receiver.get(), topic, qos);
    Writer<Message> writer(sender.get(), topic, qos);
    writer.write(message);
    std::vector<Message> received;
    testing::eventually([&] {
      for (auto& m : reader.take()) received.push_back(std::move(m));
      return !received.empty();
    });
    EXPECT_EQ(received.size(), 1u) << topic;
    return received.empty() ? Message{} : received.front();
  };
  EXPECT_EQ(round_trip(StartTask{42, full_info()}, "start_task"), (StartTask{42, full_info()}));
  EXPECT_EQ(round_trip(StopTask{7, "navigate"}, "stop_task"), (StopTask{7, "navigate"}));
  EXPECT_EQ(round_trip(RestartTask{8, "grab"}, "restart_task"), (RestartTask{8, "grab"}));
  EXPECT_EQ(round_trip(CheckTaskStatus{"say"}, "check_task_status"), CheckTaskStatus{"say"});
  EXPECT_EQ(round_trip(full_status(), "task_status"), full_status());
  ServedTasks served{"host/12/sim",
                     {{"navigate", {{"x", tasks::ParameterType::number, "", "metres", false}}},
                      {"grab", {{"from", tasks::ParameterType::text, "", "where", false},
                                {"force", tasks::ParameterType::integer, "3", "newtons", true}}}},
                     3.5};
  EXPECT_EQ(round_trip(served, "served_tasks"), served);
  EXPECT_EQ(round_trip(StringMessage{"go to the kitchen"}, "command"), StringMessage{"go to the kitchen"});
}

}  // namespace
}  // namespace errand::transport::dds
