#include "errand/transport/dds/wire.hpp"

#include <cctype>

namespace errand::transport::dds {

namespace {

char* dup(const std::string& text) { return dds_string_dup(text.c_str()); }
std::string text_of(const char* text) { return text == nullptr ? std::string() : std::string(text); }

void to_wire(const tasks::Parameter& parameter, errand_msgs_msg_dds__Parameter_& out) {
  out.key = dup(parameter.key);
  out.value = dup(parameter.value);
}

void to_wire(const std::vector<tasks::Parameter>& parameters,
             dds_sequence_errand_msgs_msg_dds__Parameter_& out) {
  auto count = static_cast<uint32_t>(parameters.size());
  out._maximum = out._length = count;
  out._release = true;
  out._buffer = count == 0 ? nullptr : dds_sequence_errand_msgs_msg_dds__Parameter__allocbuf(count);
  for (uint32_t i = 0; i < count; ++i) {
    out._buffer[i] = {};
    to_wire(parameters[i], out._buffer[i]);
  }
}

std::vector<tasks::Parameter> from_wire(const dds_sequence_errand_msgs_msg_dds__Parameter_& in) {
  std::vector<tasks::Parameter> parameters;
  parameters.reserve(in._length);
  for (uint32_t i = 0; i < in._length; ++i) {
    parameters.push_back({text_of(in._buffer[i].key), text_of(in._buffer[i].value)});
  }
  return parameters;
}

void to_wire(const tasks::PersonDescription& person, errand_msgs_msg_dds__PersonDescription_& out) {
  out.name = dup(person.name);
  out.gesture = dup(person.gesture);
  out.pose = dup(person.pose);
  out.clothing_color = dup(person.clothing_color);
  out.clothing_garment = dup(person.clothing_garment);
  out.at = dup(person.at);
  out.me = person.me;
}

tasks::PersonDescription from_wire(const errand_msgs_msg_dds__PersonDescription_& in) {
  tasks::PersonDescription person;
  person.name = text_of(in.name);
  person.gesture = text_of(in.gesture);
  person.pose = text_of(in.pose);
  person.clothing_color = text_of(in.clothing_color);
  person.clothing_garment = text_of(in.clothing_garment);
  person.at = text_of(in.at);
  person.me = in.me;
  return person;
}

void to_wire(const tasks::TaskInfo& info, errand_msgs_msg_dds__TaskInfo_& out) {
  out.type = dup(info.type);
  out.location = dup(info.location);
  out.object = dup(info.object);
  out.category = dup(info.category);
  to_wire(info.person, out.person);
  out.text = dup(info.text);
  to_wire(info.parameters, out.parameters);
}

tasks::TaskInfo from_wire(const errand_msgs_msg_dds__TaskInfo_& in) {
  tasks::TaskInfo info;
  info.type = text_of(in.type);
  info.location = text_of(in.location);
  info.object = text_of(in.object);
  info.category = text_of(in.category);
  info.person = from_wire(in.person);
  info.text = text_of(in.text);
  info.parameters = from_wire(in.parameters);
  return info;
}

tasks::Status status_from_wire(uint8_t value, const tasks::TaskStatus& context) {
  if (value > static_cast<uint8_t>(tasks::Status::SUCCESS)) {
    throw BadMessage("TaskStatus of request " + std::to_string(context.request_id) + " (" +
                     context.type + "): unknown status " + std::to_string(value));
  }
  return static_cast<tasks::Status>(value);
}

// A reason outside errand's closed vocabulary (a foreign skill server's own string) still ends
// the request: it becomes internal_error, and the string is kept in the info for the person.
void reason_from_wire(const std::string& wire, tasks::TaskStatus& status) {
  if (auto reason = tasks::parse_reason(wire)) {
    status.reason = *reason;
    return;
  }
  status.reason = tasks::Reason::internal_error;
  status.info += (status.info.empty() ? "" : " ") + std::string("(reason '") + wire + "' is not one errand knows)";
}

tasks::State state_from_wire(uint8_t value, const tasks::TaskStatus& context) {
  if (value > static_cast<uint8_t>(tasks::State::FINISHED)) {
    throw BadMessage("TaskStatus of request " + std::to_string(context.request_id) + " (" +
                     context.type + "): unknown state " + std::to_string(value));
  }
  return static_cast<tasks::State>(value);
}

bool is_name_token(std::string_view token) {
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front())) != 0) return false;
  for (char c : token) {
    if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_') return false;
  }
  return true;
}

}  // namespace

void to_wire(const tasks::StartTask& message, errand_msgs_msg_dds__StartTask_& out) {
  out.request_id = message.request_id;
  to_wire(message.info, out.info);
}

void to_wire(const tasks::StopTask& message, errand_msgs_msg_dds__StopTask_& out) {
  out.request_id = message.request_id;
  out.type = dup(message.type);
}

void to_wire(const tasks::RestartTask& message, errand_msgs_msg_dds__RestartTask_& out) {
  out.request_id = message.request_id;
  out.type = dup(message.type);
}

void to_wire(const tasks::CheckTaskStatus& message, errand_msgs_msg_dds__CheckTaskStatus_& out) {
  out.type = dup(message.type);
}

void to_wire(const tasks::TaskStatus& message, errand_msgs_msg_dds__TaskStatus_& out) {
  out.request_id = message.request_id;
  out.type = dup(message.type);
  out.status = static_cast<uint8_t>(message.status);
  out.state = static_cast<uint8_t>(message.state);
  out.info = dup(message.info);
  out.reason = dup(std::string(tasks::to_string(message.reason)));
  out.progress = message.progress;
  to_wire(message.results, out.results);
  out.robot_pose = {message.robot_pose.x, message.robot_pose.y, message.robot_pose.theta};
  out.holding = dup(message.holding);
  out.stamp = message.stamp;
}

void to_wire(const ServedTasks& message, errand_msgs_msg_dds__ServedTasks_& out) {
  out.server = dup(message.server);
  auto count = static_cast<uint32_t>(message.tasks.size());
  out.types._maximum = out.types._length = count;
  out.types._release = true;
  out.types._buffer = count == 0 ? nullptr : static_cast<char**>(dds_alloc(count * sizeof(char*)));
  for (uint32_t i = 0; i < count; ++i) out.types._buffer[i] = dup(message.tasks[i].type);
  uint32_t parameters = 0;
  for (const auto& task : message.tasks) parameters += static_cast<uint32_t>(task.parameters.size());
  out.parameters._maximum = out.parameters._length = parameters;
  out.parameters._release = true;
  out.parameters._buffer =
      parameters == 0 ? nullptr
                      : static_cast<errand_msgs_msg_dds__ParameterDeclaration_*>(
                            dds_alloc(parameters * sizeof(errand_msgs_msg_dds__ParameterDeclaration_)));
  uint32_t next = 0;
  for (const auto& task : message.tasks) {
    for (const auto& parameter : task.parameters) {
      auto& wire = out.parameters._buffer[next++];
      wire.task = dup(task.type);
      wire.name = dup(parameter.name);
      wire.type = static_cast<uint8_t>(parameter.type);
      wire.default_value = dup(parameter.default_value);
      wire.description = dup(parameter.description);
      wire.required = parameter.required;
    }
  }
  out.stamp = message.stamp;
}

void to_wire(const StringMessage& message, std_msgs_msg_dds__String_& out) { out.data = dup(message.data); }

tasks::StartTask from_wire(const errand_msgs_msg_dds__StartTask_& in) {
  return {in.request_id, from_wire(in.info)};
}

tasks::StopTask from_wire(const errand_msgs_msg_dds__StopTask_& in) {
  return {in.request_id, text_of(in.type)};
}

tasks::RestartTask from_wire(const errand_msgs_msg_dds__RestartTask_& in) {
  return {in.request_id, text_of(in.type)};
}

tasks::CheckTaskStatus from_wire(const errand_msgs_msg_dds__CheckTaskStatus_& in) {
  return {text_of(in.type)};
}

tasks::TaskStatus from_wire(const errand_msgs_msg_dds__TaskStatus_& in) {
  tasks::TaskStatus status;
  status.request_id = in.request_id;
  status.type = text_of(in.type);
  status.status = status_from_wire(in.status, status);
  status.state = state_from_wire(in.state, status);
  status.info = text_of(in.info);
  reason_from_wire(text_of(in.reason), status);
  status.progress = in.progress;
  status.results = from_wire(in.results);
  status.robot_pose = {in.robot_pose.x, in.robot_pose.y, in.robot_pose.theta};
  status.holding = text_of(in.holding);
  status.stamp = in.stamp;
  return status;
}

ServedTasks from_wire(const errand_msgs_msg_dds__ServedTasks_& in) {
  ServedTasks served;
  served.server = text_of(in.server);
  for (uint32_t i = 0; i < in.types._length; ++i) served.tasks.push_back({text_of(in.types._buffer[i]), {}});
  for (uint32_t i = 0; i < in.parameters._length; ++i) {
    const auto& wire = in.parameters._buffer[i];
    const std::string task = text_of(wire.task);
    auto owner = std::find_if(served.tasks.begin(), served.tasks.end(), [&](const auto& t) { return t.type == task; });
    if (owner == served.tasks.end()) {
      throw BadMessage("ServedTasks of " + served.server + ": a parameter of '" + task + "', a type it does not serve");
    }
    if (wire.type > static_cast<uint8_t>(tasks::ParameterType::boolean)) {
      throw BadMessage("ServedTasks of " + served.server + ": parameter '" + text_of(wire.name) + "' of '" + task +
                       "' has unknown type " + std::to_string(wire.type));
    }
    owner->parameters.push_back({text_of(wire.name), static_cast<tasks::ParameterType>(wire.type),
                                 text_of(wire.default_value), text_of(wire.description), wire.required});
  }
  served.stamp = in.stamp;
  return served;
}

StringMessage from_wire(const std_msgs_msg_dds__String_& in) { return {text_of(in.data)}; }

std::string ros_topic_name(std::string_view ros_namespace, std::string_view topic) {
  while (!ros_namespace.empty() && ros_namespace.front() == '/') ros_namespace.remove_prefix(1);
  while (!ros_namespace.empty() && ros_namespace.back() == '/') ros_namespace.remove_suffix(1);
  if (ros_namespace.empty()) {
    throw std::invalid_argument("namespace is empty: give each robot a namespace such as 'robot1'");
  }
  std::string_view rest = ros_namespace;
  while (!rest.empty()) {
    auto slash = rest.find('/');
    std::string_view token = rest.substr(0, slash);
    if (!is_name_token(token)) {
      throw std::invalid_argument("namespace '" + std::string(ros_namespace) + "': '" +
                                  std::string(token) +
                                  "' is not a ROS name (letters, digits and '_', not starting with a digit)");
    }
    rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
  }
  if (!is_name_token(topic)) throw std::invalid_argument("topic '" + std::string(topic) + "' is not a ROS name");
  return "rt/" + std::string(ros_namespace) + "/" + std::string(topic);
}

}  // namespace errand::transport::dds
