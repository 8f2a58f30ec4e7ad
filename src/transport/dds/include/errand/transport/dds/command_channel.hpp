#pragma once
// Commands in words over ROS 2's std_msgs/String, so any ROS 2 system (any DDS-based RMW) can
// drive errand:
//
//   rt/<ns>/command         person or program -> planner: the command text, or the JSON
//                           {"id": "...", "text": "..."} when the sender wants to follow it
//   rt/<ns>/command_status  planner -> everyone: one JSON object per event of a command
//                           {"id", "command", "event", "success", "message"}
//
// Events: "accepted" (the planner took the command), "progress" (a task changed), "done" (with
// success and the report), "rejected" (not understood, not groundable, or a task type nobody
// serves; success false), "abandoned" (a planner restarted and stopped what its previous run left
// running). A plain-text command gets the id "<planner name>#<n>".

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/transport/dds/dds_transport.hpp"

namespace errand::transport::dds {

struct CommandRequest {
  std::string id;  // empty: the planner assigns one
  std::string text;
  bool operator==(const CommandRequest&) const = default;
};

struct CommandEvent {
  std::string id;
  std::string command;
  std::string event;  // accepted, progress, done, rejected, abandoned
  bool success = false;
  std::string message;
  bool operator==(const CommandEvent&) const = default;

  // True for the events after which nothing more comes for this command.
  [[nodiscard]] bool final() const { return event == "done" || event == "rejected" || event == "abandoned"; }
};

// The data of a command message: JSON with "text" (and "id") or plain text.
[[nodiscard]] CommandRequest parse_command(std::string_view data);
[[nodiscard]] std::string encode_command(const CommandRequest& request);
[[nodiscard]] std::string encode_event(const CommandEvent& event);
// Throws BadMessage for data that is not a command_status event.
[[nodiscard]] CommandEvent decode_event(std::string_view data);

// The planner's side: takes commands, publishes their events. The status writer's liveliness
// lease tells clients when the planner went away.
class CommandServer {
 public:
  explicit CommandServer(DdsTransport& transport);
  ~CommandServer();
  CommandServer(const CommandServer&) = delete;
  CommandServer& operator=(const CommandServer&) = delete;

  // Commands received since the last call, oldest first; plain-text ones get an id here.
  [[nodiscard]] std::vector<CommandRequest> take_commands();
  void publish(const CommandEvent& event);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A sender's side (`errand command`, tests): sends one command and follows its events.
class CommandClient {
 public:
  explicit CommandClient(DdsTransport& transport);
  ~CommandClient();
  CommandClient(const CommandClient&) = delete;
  CommandClient& operator=(const CommandClient&) = delete;

  // A planner's command reader and status writer are both matched and alive.
  [[nodiscard]] bool planner_present() const;
  // A planner was present and its status writer's lease ran out or it left.
  [[nodiscard]] bool planner_lost() const;
  void send(const CommandRequest& request);
  // Events received since the last call (every command's; filter by id).
  [[nodiscard]] std::vector<CommandEvent> take_events();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A command id unlikely to repeat across processes and runs: "<host>/<pid>/<n>-<random>".
[[nodiscard]] std::string new_command_id();

}  // namespace errand::transport::dds
