#pragma once
// The messages between errand's planner and the robot's skills (thesis 3.2.4): plain data only.
// Every struct holds strings, integers, doubles, bools, enums and std::vectors of those or of other
// message structs, so that a DDS transport can map each one-to-one to a ROS 2 IDL @final struct.
// Nothing here has behaviour beyond small lookup helpers.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "errand/common/expected.hpp"

namespace errand::tasks {

// The name of a kind of task ("navigate", "grab", ...). The set is open: a TaskRegistry maps
// names to task implementations, and a skill server announces the names it serves.
using TaskType = std::string;

// Something a task type needs beyond the common fields of TaskInfo ("to", "on", "property",
// "what", "info", "kind", "topic", "to_person_name", ...) or one output in TaskStatus::results
// ("object_id", "count", "answer", ...). A key may repeat in results (several found objects).
struct Parameter {
  std::string key;
  std::string value;
  bool operator==(const Parameter&) const = default;
};

// A robot or person pose on the map: metres and radians.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  bool operator==(const Pose&) const = default;
};

// A person by any of these fields; empty fields were not said. `me` is the operator.
struct PersonDescription {
  std::string name;
  std::string gesture;           // "waving", "raising_left_arm", ...
  std::string pose;              // "sitting", "standing", "lying"
  std::string clothing_color;    // "white"
  std::string clothing_garment;  // "coat"
  std::string at;                // room or location where to look
  bool me = false;
  bool operator==(const PersonDescription&) const = default;

  [[nodiscard]] bool empty() const {
    return !me && name.empty() && gesture.empty() && pose.empty() && clothing_color.empty() &&
           clothing_garment.empty() && at.empty();
  }
};

// What a task is about (thesis 3.2.3: a location, a target object or person, some text).
struct TaskInfo {
  TaskType type;
  std::string location;  // room, location or "me"; which role it plays depends on the type
  std::string object;    // an object's name or id
  std::string category;  // a knowledge-base category, when no single object is meant
  PersonDescription person;
  std::string text;
  std::vector<Parameter> parameters;
  bool operator==(const TaskInfo&) const = default;
};

// Planner -> skills. request_id is chosen by the sender and echoed in every TaskStatus that
// concerns the request; 0 in StopTask means "whatever request that task is working on".
struct StartTask {
  std::uint64_t request_id = 0;
  TaskInfo info;
  bool operator==(const StartTask&) const = default;
};

struct StopTask {
  std::uint64_t request_id = 0;
  TaskType type;
  bool operator==(const StopTask&) const = default;
};

// Starts the task again with the parameters of its last StartTask. A non-zero request_id
// becomes the request id of the new run.
struct RestartTask {
  std::uint64_t request_id = 0;
  TaskType type;
  bool operator==(const RestartTask&) const = default;
};

// Asks for a TaskStatus; an empty type makes every served task answer, even when idle.
struct CheckTaskStatus {
  TaskType type;
  bool operator==(const CheckTaskStatus&) const = default;
};

// Why a task failed: a closed vocabulary shared by every errand skill side and planner. Each
// reason has a fixed wire string (to_string / parse_reason), the one a transport carries. A
// skill that fails picks the nearest reason and says the details in TaskStatus::info; a new
// reason is a change to this list, its wire string and the planner's recovery for it.
enum class Reason : std::uint8_t {
  none,                // no failure (status is not ERROR)
  timeout,             // no outcome within the timeout
  stopped,             // a StopTask ended the run
  unknown_task,        // no skill serves this type
  bad_request,         // a field or parameter the type needs is missing or wrong
  busy,                // the task is already running another request
  unreachable,         // no path to the target
  not_found,           // the object, person or place is not there
  grasp_failed,        // the grasp did not hold the object
  hand_full,           // grab while already holding something
  hand_empty,          // place/deliver with nothing held
  not_placeable,       // the target cannot hold objects
  out_of_reach,        // the robot is not where it can see or reach it
  wrong_object,        // the hand holds something else than asked
  person_lost,         // follow/guide lost the person
  no_answer,           // nothing heard or no known answer
  nothing_to_restart,  // RestartTask for a task never started
  skill_server_lost,   // the skill server running the task stopped answering (died or froze)
  internal_error,      // a skill threw unexpectedly, or sent a reason outside this list
};

// The wire string of a reason ("" for none).
[[nodiscard]] constexpr std::string_view to_string(Reason reason) {
  switch (reason) {
    case Reason::none: return "";
    case Reason::timeout: return "timeout";
    case Reason::stopped: return "stopped";
    case Reason::unknown_task: return "unknown_task";
    case Reason::bad_request: return "bad_request";
    case Reason::busy: return "busy";
    case Reason::unreachable: return "unreachable";
    case Reason::not_found: return "not_found";
    case Reason::grasp_failed: return "grasp_failed";
    case Reason::hand_full: return "hand_full";
    case Reason::hand_empty: return "hand_empty";
    case Reason::not_placeable: return "not_placeable";
    case Reason::out_of_reach: return "out_of_reach";
    case Reason::wrong_object: return "wrong_object";
    case Reason::person_lost: return "person_lost";
    case Reason::no_answer: return "no_answer";
    case Reason::nothing_to_restart: return "nothing_to_restart";
    case Reason::skill_server_lost: return "skill_server_lost";
    case Reason::internal_error: return "internal_error";
  }
  return "internal_error";
}

// The outcome of the latest request of a task.
enum class Status { NOT_STARTED, RUNNING, ERROR, SUCCESS };

// Where the task's state machine is (thesis 3.2.5).
enum class State { READY, PERFORMING_TASK, ERROR, CLEANING_UP, FINISHED };

// Skills -> planner.
struct TaskStatus {
  std::uint64_t request_id = 0;
  TaskType type;
  Status status = Status::NOT_STARTED;
  State state = State::READY;
  std::string info;              // a sentence for a person: what happened
  Reason reason = Reason::none;  // why, when status is ERROR
  double progress = 0.0;  // 0..1
  std::vector<Parameter> results;
  Pose robot_pose;
  std::string holding;  // id of the object in the robot's hand, empty when the hand is empty
  double stamp = 0.0;   // time of the skill side's clock when the status was made, seconds
  bool operator==(const TaskStatus&) const = default;
};

// The four requests as one value, for transports and servers that carry them in order. Each
// alternative is still its own message (its own topic on DDS).
using TaskRequest = std::variant<StartTask, StopTask, RestartTask, CheckTaskStatus>;

// The type a request is addressed to ("" for a CheckTaskStatus asking every task).
[[nodiscard]] const TaskType& request_type(const TaskRequest& request);

// Writes the wire string (for logs and test messages).
std::ostream& operator<<(std::ostream& out, Reason reason);

// The reason with this wire string; nullopt for a string outside the vocabulary.
[[nodiscard]] std::optional<Reason> parse_reason(std::string_view wire);

// The wire strings by name, for code that keeps reasons as text beside reasons of its own
// (the planner's step records also say "skipped", "alternative", ...).
namespace reason {
inline constexpr std::string_view timeout = to_string(Reason::timeout);
inline constexpr std::string_view stopped = to_string(Reason::stopped);
inline constexpr std::string_view unknown_task = to_string(Reason::unknown_task);
inline constexpr std::string_view bad_request = to_string(Reason::bad_request);
inline constexpr std::string_view busy = to_string(Reason::busy);
inline constexpr std::string_view unreachable = to_string(Reason::unreachable);
inline constexpr std::string_view not_found = to_string(Reason::not_found);
inline constexpr std::string_view grasp_failed = to_string(Reason::grasp_failed);
inline constexpr std::string_view hand_full = to_string(Reason::hand_full);
inline constexpr std::string_view hand_empty = to_string(Reason::hand_empty);
inline constexpr std::string_view not_placeable = to_string(Reason::not_placeable);
inline constexpr std::string_view out_of_reach = to_string(Reason::out_of_reach);
inline constexpr std::string_view wrong_object = to_string(Reason::wrong_object);
inline constexpr std::string_view person_lost = to_string(Reason::person_lost);
inline constexpr std::string_view no_answer = to_string(Reason::no_answer);
inline constexpr std::string_view nothing_to_restart = to_string(Reason::nothing_to_restart);
inline constexpr std::string_view skill_server_lost = to_string(Reason::skill_server_lost);
inline constexpr std::string_view internal_error = to_string(Reason::internal_error);
}  // namespace reason

// Why something could not be done: a reason and a sentence for a person. The error half of
// every errand::expected<T, Refusal> in the task and skill code.
struct Refusal {
  Reason reason = Reason::internal_error;
  std::string info;
  bool operator==(const Refusal&) const = default;
};

// A refusal as the unexpected value of an expected<T, Refusal>.
[[nodiscard]] inline tl::unexpected<Refusal> refuse(Reason reason, std::string info) {
  return tl::unexpected<Refusal>(Refusal{reason, std::move(info)});
}

[[nodiscard]] std::string_view to_string(Status status);
[[nodiscard]] std::string_view to_string(State state);

// The value of the first parameter with this key, or nullptr.
[[nodiscard]] const std::string* find_parameter(const std::vector<Parameter>& parameters,
                                                std::string_view key);
// The value of the first parameter with this key, or `fallback`.
[[nodiscard]] std::string parameter_or(const std::vector<Parameter>& parameters,
                                       std::string_view key, std::string_view fallback = "");
// Every value with this key, in order.
[[nodiscard]] std::vector<std::string> all_parameters(const std::vector<Parameter>& parameters,
                                                      std::string_view key);
// Replaces the first parameter with this key, or appends one.
void set_parameter(std::vector<Parameter>& parameters, std::string_view key, std::string value);

}  // namespace errand::tasks
