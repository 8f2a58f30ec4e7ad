#include "errand/transport/dds/command_channel.hpp"

#include <unistd.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <random>

#include "errand/transport/dds/endpoints.hpp"

namespace errand::transport::dds {

namespace {

// ROS 2's default QoS (reliable, volatile), so `ros2 topic pub` and `ros2 topic echo` match.
// The status writer renews an automatic lease: clients notice a planner that died or froze.
constexpr double planner_lease_seconds = 3.0;
Qos command_qos() { return Qos().reliable().keep_all().volatile_durability(); }
Qos status_writer_qos() {
  return Qos().reliable().keep_all().volatile_durability().liveliness(
      DDS_LIVELINESS_AUTOMATIC, static_cast<dds_duration_t>(planner_lease_seconds * 1e9));
}
Qos status_reader_qos() { return Qos().reliable().keep_all().volatile_durability(); }

std::string text_field(const nlohmann::json& object, const char* key) {
  auto found = object.find(key);
  return found != object.end() && found->is_string() ? found->get<std::string>() : std::string();
}

}  // namespace

CommandRequest parse_command(std::string_view data) {
  auto first = data.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && data[first] == '{') {
    auto parsed = nlohmann::json::parse(data, nullptr, /*allow_exceptions=*/false);
    if (parsed.is_object() && parsed.contains("text") && parsed["text"].is_string()) {
      return {text_field(parsed, "id"), parsed["text"].get<std::string>()};
    }
  }
  return {"", std::string(data)};
}

// Text that is not UTF-8 (a client's bytes, echoed in an event) is sent with U+FFFD in place of
// the bad bytes rather than throwing: a bad command must never take the planner down.
std::string dump_lenient(const nlohmann::json& message) {
  return message.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string encode_command(const CommandRequest& request) {
  return dump_lenient(nlohmann::json{{"id", request.id}, {"text", request.text}});
}

std::string encode_event(const CommandEvent& event) {
  return dump_lenient(nlohmann::json{{"id", event.id},
                                     {"command", event.command},
                                     {"event", event.event},
                                     {"success", event.success},
                                     {"message", event.message}});
}

CommandEvent decode_event(std::string_view data) {
  auto parsed = nlohmann::json::parse(data, nullptr, /*allow_exceptions=*/false);
  if (!parsed.is_object() || !parsed.contains("event") || !parsed["event"].is_string()) {
    throw BadMessage("command_status: not an errand command event: '" + std::string(data.substr(0, 80)) + "'");
  }
  CommandEvent event;
  event.id = text_field(parsed, "id");
  event.command = text_field(parsed, "command");
  event.event = text_field(parsed, "event");
  auto success = parsed.find("success");
  event.success = success != parsed.end() && success->is_boolean() && success->get<bool>();
  event.message = text_field(parsed, "message");
  return event;
}

std::string new_command_id() {
  static std::atomic<unsigned> counter{0};
  char host[128] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::random_device device;
  return std::string(host) + "/" + std::to_string(getpid()) + "/" + std::to_string(++counter) + "-" +
         std::to_string(device() % 100000);
}

struct CommandServer::Impl {
  explicit Impl(DdsTransport& transport)
      : name(transport.options().name),
        command_reader(transport.participant(), ros_topic_name(transport.options().ros_namespace, "command"),
                       command_qos()),
        status_writer(transport.participant(),
                      ros_topic_name(transport.options().ros_namespace, "command_status"), status_writer_qos()) {}
  std::string name;
  unsigned next = 0;
  Reader<StringMessage> command_reader;
  Writer<StringMessage> status_writer;
};

CommandServer::CommandServer(DdsTransport& transport) : impl_(std::make_unique<Impl>(transport)) {}
CommandServer::~CommandServer() = default;

std::vector<CommandRequest> CommandServer::take_commands() {
  std::vector<CommandRequest> commands;
  for (auto& message : impl_->command_reader.take()) {
    CommandRequest request = parse_command(message.data);
    if (request.id.empty()) request.id = impl_->name + "#" + std::to_string(++impl_->next);
    commands.push_back(std::move(request));
  }
  return commands;
}

void CommandServer::publish(const CommandEvent& event) { impl_->status_writer.write({encode_event(event)}); }

struct CommandClient::Impl {
  explicit Impl(DdsTransport& transport)
      : command_writer(transport.participant(), ros_topic_name(transport.options().ros_namespace, "command"),
                       command_qos()),
        status_reader(transport.participant(),
                      ros_topic_name(transport.options().ros_namespace, "command_status"), status_reader_qos()) {}
  Writer<StringMessage> command_writer;
  Reader<StringMessage> status_reader;
  mutable bool seen_planner = false;
};

CommandClient::CommandClient(DdsTransport& transport) : impl_(std::make_unique<Impl>(transport)) {}
CommandClient::~CommandClient() = default;

bool CommandClient::planner_present() const {
  dds_liveliness_changed_status_t liveliness{};
  check(dds_get_liveliness_changed_status(impl_->status_reader.handle(), &liveliness),
        "dds_get_liveliness_changed_status");
  bool present = impl_->command_writer.matched_readers() > 0 && liveliness.alive_count > 0;
  if (present) impl_->seen_planner = true;
  return present;
}

bool CommandClient::planner_lost() const {
  if (!impl_->seen_planner) return false;
  dds_liveliness_changed_status_t liveliness{};
  check(dds_get_liveliness_changed_status(impl_->status_reader.handle(), &liveliness),
        "dds_get_liveliness_changed_status");
  return liveliness.alive_count == 0;
}

void CommandClient::send(const CommandRequest& request) {
  impl_->command_writer.write({encode_command(request)});
}

std::vector<CommandEvent> CommandClient::take_events() {
  std::vector<CommandEvent> events;
  for (auto& message : impl_->status_reader.take()) {
    try {
      events.push_back(decode_event(message.data));
    } catch (const BadMessage&) {
      // Someone else's text on the topic (a person testing with ros2 topic pub): not ours.
    }
  }
  return events;
}

}  // namespace errand::transport::dds
