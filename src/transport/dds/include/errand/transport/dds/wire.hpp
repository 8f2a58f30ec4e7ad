#pragma once
// errand's task messages on the wire: each struct of errand/tasks/messages.hpp next to the C type
// idlc generates from idl/errand_msgs/msg/*.idl (ROS 2's DDS mapping), its topic descriptor and its
// topic name under rt/<namespace>/, with conversions both ways.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "errand/tasks/messages.hpp"
#include "errand/tasks/parameters.hpp"
#include "errand_msgs/msg/CheckTaskStatus.h"
#include "errand_msgs/msg/RestartTask.h"
#include "errand_msgs/msg/ServedTasks.h"
#include "errand_msgs/msg/StartTask.h"
#include "errand_msgs/msg/StopTask.h"
#include "errand_msgs/msg/TaskStatus.h"
#include "std_msgs/msg/String.h"

namespace errand::transport::dds {

// A sample that cannot be turned into an errand message (an enum value out of range, sent by a
// foreign or newer publisher). Readers drop such a sample and log why.
class BadMessage : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which task types one skill server serves, sent as its heartbeat (errand_msgs/ServedTasks).
struct ServedTasks {
  std::string server;  // "<host>/<pid>/<name>": tells servers apart in messages to people
  std::vector<tasks::TaskDeclaration> tasks;
  double stamp = 0.0;
  bool operator==(const ServedTasks&) const = default;
};

// ROS 2's std_msgs/String: commands in, command progress out.
struct StringMessage {
  std::string data;
  bool operator==(const StringMessage&) const = default;
};

// Wire<Message>: CType, descriptor() and the topic under rt/<namespace>/.
template <typename Message>
struct Wire;

#define ERRAND_DDS_WIRE(MESSAGE, C_TYPE, TOPIC)                                        \
  template <>                                                                        \
  struct Wire<MESSAGE> {                                                             \
    using CType = C_TYPE;                                                            \
    static const dds_topic_descriptor_t& descriptor() { return C_TYPE##_desc; }      \
    static constexpr std::string_view topic = TOPIC;                                 \
  }

ERRAND_DDS_WIRE(tasks::StartTask, errand_msgs_msg_dds__StartTask_, "start_task");
ERRAND_DDS_WIRE(tasks::StopTask, errand_msgs_msg_dds__StopTask_, "stop_task");
ERRAND_DDS_WIRE(tasks::RestartTask, errand_msgs_msg_dds__RestartTask_, "restart_task");
ERRAND_DDS_WIRE(tasks::CheckTaskStatus, errand_msgs_msg_dds__CheckTaskStatus_, "check_task_status");
ERRAND_DDS_WIRE(tasks::TaskStatus, errand_msgs_msg_dds__TaskStatus_, "task_status");
ERRAND_DDS_WIRE(ServedTasks, errand_msgs_msg_dds__ServedTasks_, "served_tasks");
ERRAND_DDS_WIRE(StringMessage, std_msgs_msg_dds__String_, "");  // topic chosen by the user
#undef ERRAND_DDS_WIRE

// C++ -> C: `out` must be zero-initialised; its strings and sequences are allocated with DDS's
// allocator, so an OwnedSample frees them.
void to_wire(const tasks::StartTask& message, errand_msgs_msg_dds__StartTask_& out);
void to_wire(const tasks::StopTask& message, errand_msgs_msg_dds__StopTask_& out);
void to_wire(const tasks::RestartTask& message, errand_msgs_msg_dds__RestartTask_& out);
void to_wire(const tasks::CheckTaskStatus& message, errand_msgs_msg_dds__CheckTaskStatus_& out);
void to_wire(const tasks::TaskStatus& message, errand_msgs_msg_dds__TaskStatus_& out);
void to_wire(const ServedTasks& message, errand_msgs_msg_dds__ServedTasks_& out);
void to_wire(const StringMessage& message, std_msgs_msg_dds__String_& out);

// C -> C++. Throws BadMessage for an enum value errand does not know.
[[nodiscard]] tasks::StartTask from_wire(const errand_msgs_msg_dds__StartTask_& in);
[[nodiscard]] tasks::StopTask from_wire(const errand_msgs_msg_dds__StopTask_& in);
[[nodiscard]] tasks::RestartTask from_wire(const errand_msgs_msg_dds__RestartTask_& in);
[[nodiscard]] tasks::CheckTaskStatus from_wire(const errand_msgs_msg_dds__CheckTaskStatus_& in);
[[nodiscard]] tasks::TaskStatus from_wire(const errand_msgs_msg_dds__TaskStatus_& in);
[[nodiscard]] ServedTasks from_wire(const errand_msgs_msg_dds__ServedTasks_& in);
[[nodiscard]] StringMessage from_wire(const std_msgs_msg_dds__String_& in);

// "rt/<namespace>/<topic>", ROS 2's mapping of the topic /<namespace>/<topic>. The namespace is
// one or more ROS name tokens separated by '/', leading and trailing '/' ignored ("robot1",
// "/house/robot1"). Throws std::invalid_argument naming what is wrong otherwise.
[[nodiscard]] std::string ros_topic_name(std::string_view ros_namespace, std::string_view topic);

}  // namespace errand::transport::dds
