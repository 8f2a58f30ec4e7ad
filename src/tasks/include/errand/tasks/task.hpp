#pragma once
// The one task interface between errand's planner and a robot's skills (thesis 3.2.5, 3.2.6).
//
// Every task has the same state machine, implemented here once:
//
//   READY --StartTask--> PERFORMING_TASK --succeed--> CLEANING_UP --cleanup done--> READY
//                               |  \--succeed, "hold_finished"--> FINISHED --Stop/Start--> CLEANING_UP
//                               |--fail / timeout--> ERROR --Stop/Start/Restart--> CLEANING_UP
//                               \--StopTask--> CLEANING_UP (status ERROR, reason "stopped")
//
// RestartTask from any state aborts what runs, cleans up and starts again with the last request's
// parameters. A StartTask while a task is FINISHED or in ERROR cleans up first, then starts; while
// it is PERFORMING_TASK the new request is refused with reason "busy" (stop it first).
//
// A concrete task implements only on_start (check the request, send its commands), on_update
// (progress on each step; call succeed or fail), and, if it needs them, on_abort (halt actuators
// at once: called on stop, timeout, restart and failure) and on_cleanup (bring the robot back to
// its rest pose; may take several updates).
//
// Parameters: a task type declares the parameters it reads (a static provided_parameters(), see
// parameters.hpp; the registry hands them to configure). A StartTask whose parameters do not
// fit the declaration is refused with reason bad_request before on_start runs, and on_start
// reads them typed with parameter<T>(name). Asking for a parameter the type never declared is
// a programming error: errand::Misuse.
//
// The status of a task in READY keeps the outcome of its latest request (SUCCESS, or ERROR with a
// reason), so a late CheckTaskStatus still learns what happened; NOT_STARTED means never started.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

#include "errand/tasks/messages.hpp"
#include "errand/tasks/parameters.hpp"

namespace errand::tasks {

class Task {
 public:
  Task() = default;
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  // Set once by the skill server: the type this task serves with its declared parameters, and
  // its timeout in seconds
  // (<= 0: untimed). A StartTask parameter "timeout" overrides the timeout for that request.
  void configure(TaskDeclaration declaration, double timeout_seconds);

  // The generic messages (thesis 3.2.4). `now` is the skill side's clock.
  // start returns false when the request was refused (reason "busy"); the task is unchanged.
  [[nodiscard]] bool start(const StartTask& request, double now);
  void stop(const StopTask& request, double now);
  // Returns false when there is no earlier request to repeat.
  [[nodiscard]] bool restart(const RestartTask& request, double now);
  // Advances the running task, its timeout and its cleanup.
  void update(double now);

  // The current status (stamp, robot_pose and holding are left for the server to fill).
  [[nodiscard]] TaskStatus status() const;
  [[nodiscard]] const TaskType& type() const { return declaration_.type; }
  [[nodiscard]] const TaskDeclaration& declaration() const { return declaration_; }
  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] Status outcome() const { return status_; }
  [[nodiscard]] Reason reason() const { return reason_; }
  [[nodiscard]] double timeout() const { return timeout_; }
  [[nodiscard]] bool has_pending_start() const { return pending_.has_value(); }

  // True once after anything a status reports has changed; the server publishes then.
  [[nodiscard]] bool take_changed();

 protected:
  // Called on entering PERFORMING_TASK. May already call succeed or fail.
  virtual void on_start(const TaskInfo& info, double now) = 0;
  // Called on each update while PERFORMING_TASK.
  virtual void on_update(double now) = 0;
  // Halts whatever the task set moving. Called when a run ends other than by success.
  virtual void on_abort(double /*now*/) {}
  // One step of the task's own cleanup; return true when done. Called on entering CLEANING_UP
  // and then on each update until it returns true.
  virtual bool on_cleanup(double /*now*/) { return true; }

  // For concrete tasks, while PERFORMING_TASK:
  void succeed(std::string info);
  void fail(Reason reason, std::string info);
  void fail(const Refusal& why) { fail(why.reason, why.info); }
  void set_progress(double progress);
  void set_info(std::string info);
  void set_result(std::string_view key, std::string value);  // replaces the first with this key
  void add_result(std::string key, std::string value);       // appends
  void clear_results();

  [[nodiscard]] const TaskInfo& info() const { return request_.info; }
  // The value of a declared parameter: the request's, else the declaration's default. Refused
  // (bad_request and a sentence) when it is missing without a default or not of type T (long,
  // int, double, bool or std::string).
  template <class T>
  [[nodiscard]] expected<T, Refusal> parameter(std::string_view name) const {
    auto text = parameter_text(name);
    if (!text) return tl::unexpected(text.error());
    if constexpr (std::is_same_v<T, std::string>) {
      return *text;
    } else if constexpr (std::is_same_v<T, bool>) {
      return parse_boolean(name, *text);
    } else if constexpr (std::is_integral_v<T>) {
      return parse_integer(name, *text).map([](long value) { return static_cast<T>(value); });
    } else {
      static_assert(std::is_floating_point_v<T>, "parameter<T>: T is long, int, double, bool or std::string");
      return parse_number(name, *text).map([](double value) { return static_cast<T>(value); });
    }
  }
  // A declared parameter's text: the request's, else the declared default (else "").
  [[nodiscard]] std::string parameter(std::string_view name) const;
  // A declared parameter's text, or `fallback` when the request does not give one (a default
  // that depends on the request).
  [[nodiscard]] std::string parameter(std::string_view name, std::string_view fallback) const;
  [[nodiscard]] std::uint64_t request_id() const { return request_.request_id; }
  [[nodiscard]] double started_at() const { return started_at_; }
  [[nodiscard]] bool performing() const { return state_ == State::PERFORMING_TASK; }

 private:
  void begin(const StartTask& request, double now);
  void end_run(Reason reason, std::string info, double now);
  // The request's text of a declared parameter, else its default; Misuse if undeclared.
  [[nodiscard]] expected<std::string, Refusal> parameter_text(std::string_view name) const;
  [[nodiscard]] const ParameterDeclaration& declared(std::string_view name) const;
  void enter_cleanup(double now);
  void step_cleanup(double now);
  void run_hook_safely(double now, bool starting);
  void mark_changed() { changed_ = true; }

  TaskDeclaration declaration_;
  double configured_timeout_ = 0.0;
  double timeout_ = 0.0;
  State state_ = State::READY;
  Status status_ = Status::NOT_STARTED;
  StartTask request_;
  bool has_request_ = false;
  std::optional<StartTask> pending_;
  std::string info_;
  Reason reason_ = Reason::none;
  double progress_ = 0.0;
  std::vector<Parameter> results_;
  double started_at_ = 0.0;
  double last_now_ = 0.0;  // time of the hook being run, for succeed/fail called from it
  bool hold_finished_ = false;
  bool changed_ = false;
};

}  // namespace errand::tasks
