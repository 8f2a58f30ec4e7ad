#pragma once
// How task messages travel between errand's planner and a robot's skills. The planner holds a
// PlannerEndpoint, each skill server a SkillEndpoint; neither knows what carries the messages,
// so a DDS transport can replace the in-process one without touching planner or skills.
//
// Every endpoint of one side receives every message of the other side (several subscribers:
// a planner plus a monitor or a referee's log), in the order it was sent.

#include <memory>
#include <vector>

#include "errand/tasks/messages.hpp"
#include "errand/tasks/parameters.hpp"

namespace errand::transport {

using tasks::TaskDeclaration;
using tasks::TaskRequest;
using tasks::TaskStatus;
using tasks::TaskType;

class PlannerEndpoint {
 public:
  virtual ~PlannerEndpoint() = default;
  virtual void send(const TaskRequest& request) = 0;
  // The statuses received since the last call, oldest first.
  [[nodiscard]] virtual std::vector<TaskStatus> receive() = 0;
  // Every task type some skill server has announced, sorted, without duplicates.
  [[nodiscard]] virtual std::vector<TaskType> served_types() const = 0;
  // The announced types with their declared parameters, sorted by type; when two servers serve
  // one type, the first announcement's parameters count. An endpoint that learns type names
  // only gives declarations without parameters.
  [[nodiscard]] virtual std::vector<TaskDeclaration> served_tasks() const {
    std::vector<TaskDeclaration> served;
    for (auto& type : served_types()) served.push_back({type, {}});
    return served;
  }
};

class SkillEndpoint {
 public:
  virtual ~SkillEndpoint() = default;
  // The requests received since the last call, oldest first.
  [[nodiscard]] virtual std::vector<TaskRequest> receive() = 0;
  virtual void publish(const TaskStatus& status) = 0;
  // Replaces this endpoint's announcement of the types it serves, with their parameters.
  virtual void announce(const std::vector<TaskDeclaration>& tasks) = 0;
  // The same for types without declared parameters.
  void announce(const std::vector<TaskType>& types) {
    std::vector<TaskDeclaration> tasks;
    for (const auto& type : types) tasks.push_back({type, {}});
    announce(tasks);
  }
};

class Transport {
 public:
  virtual ~Transport() = default;
  [[nodiscard]] virtual std::unique_ptr<PlannerEndpoint> planner_endpoint() = 0;
  [[nodiscard]] virtual std::unique_ptr<SkillEndpoint> skill_endpoint() = 0;
};

}  // namespace errand::transport
