#pragma once
// Hosts the registered tasks of one robot: takes StartTask/StopTask/RestartTask/CheckTaskStatus,
// hands each to the task of its type and collects the TaskStatus messages to publish. It knows
// nothing of transports: errand::transport::SkillHost connects it to one (thesis 3.2.6: the
// generic messages are handled once, here and in Task, for every type).
//
// A status is queued whenever a task's status changes (state, outcome, progress, info, results)
// and as the answer to every request. Requests for a type nobody serves are answered with status
// ERROR, reason "unknown_task".

#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "errand/tasks/config.hpp"
#include "errand/tasks/messages.hpp"
#include "errand/tasks/registry.hpp"
#include "errand/tasks/task.hpp"

namespace errand::tasks {

class SkillServer {
 public:
  // Creates one task of every registered type, with its timeout from `config`.
  explicit SkillServer(const TaskRegistry& registry, const TaskConfig& config = {});

  [[nodiscard]] std::vector<TaskType> served_types() const;
  // The served types with their declared parameters, in registration order.
  [[nodiscard]] std::vector<TaskDeclaration> served_tasks() const;
  [[nodiscard]] bool serves(std::string_view type) const;

  // Handles one request at the time of the latest update (or `now` when given).
  void handle(const TaskRequest& request);
  void handle(const TaskRequest& request, double now);
  // Advances every task to `now`.
  void update(double now);

  // The statuses queued since the last call, oldest first.
  [[nodiscard]] std::vector<TaskStatus> take_statuses();
  // The current status of one task (stamped and decorated), or nullptr-like empty when unknown.
  [[nodiscard]] TaskStatus status_of(std::string_view type) const;

  // Fills robot_pose and holding (and anything else about the robot) into every status.
  void set_status_decorator(std::function<void(TaskStatus&)> decorator);

  // The task serving `type`, or nullptr; for tests and for the robot that owns the server.
  [[nodiscard]] Task* task(std::string_view type);
  [[nodiscard]] double now() const { return now_; }

 private:
  void publish(TaskStatus status);
  void publish_current(Task& task);
  void publish_changes();
  void answer_unknown(std::uint64_t request_id, const TaskType& type, std::string_view what);
  [[nodiscard]] TaskStatus finish(TaskStatus status) const;

  std::vector<std::unique_ptr<Task>> tasks_;
  std::vector<TaskStatus> outbox_;
  std::function<void(TaskStatus&)> decorator_;
  double now_ = 0.0;
};

}  // namespace errand::tasks
