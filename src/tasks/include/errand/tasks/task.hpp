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
// The status of a task in READY keeps the outcome of its latest request (SUCCESS, or ERROR with a
// reason), so a late CheckTaskStatus still learns what happened; NOT_STARTED means never started.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/tasks/messages.hpp"

namespace errand::tasks {

class Task {
 public:
  Task() = default;
  virtual ~Task() = default;
  Task(const Task&) = delete;
  Task& operator=(const Task&) = delete;

  // Set once by the skill server: the type this task serves and its timeout in seconds
  // (<= 0: untimed). A StartTask parameter "timeout" overrides the timeout for that request.
  void configure(TaskType type, double timeout_seconds);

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
  [[nodiscard]] const TaskType& type() const { return type_; }
  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] Status outcome() const { return status_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }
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
  void fail(std::string_view reason, std::string info);
  void set_progress(double progress);
  void set_info(std::string info);
  void set_result(std::string_view key, std::string value);  // replaces the first with this key
  void add_result(std::string key, std::string value);       // appends
  void clear_results();

  [[nodiscard]] const TaskInfo& info() const { return request_.info; }
  [[nodiscard]] std::string parameter(std::string_view key, std::string_view fallback = "") const;
  [[nodiscard]] std::uint64_t request_id() const { return request_.request_id; }
  [[nodiscard]] double started_at() const { return started_at_; }
  [[nodiscard]] bool performing() const { return state_ == State::PERFORMING_TASK; }

 private:
  void begin(const StartTask& request, double now);
  void end_run(std::string_view reason, std::string info, double now);
  void enter_cleanup(double now);
  void step_cleanup(double now);
  void run_hook_safely(double now, bool starting);
  void mark_changed() { changed_ = true; }

  TaskType type_;
  double configured_timeout_ = 0.0;
  double timeout_ = 0.0;
  State state_ = State::READY;
  Status status_ = Status::NOT_STARTED;
  StartTask request_;
  bool has_request_ = false;
  std::optional<StartTask> pending_;
  std::string info_;
  std::string reason_;
  double progress_ = 0.0;
  std::vector<Parameter> results_;
  double started_at_ = 0.0;
  double last_now_ = 0.0;  // time of the hook being run, for succeed/fail called from it
  bool hold_finished_ = false;
  bool changed_ = false;
};

}  // namespace errand::tasks
