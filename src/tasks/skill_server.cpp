#include "errand/tasks/skill_server.hpp"

#include <algorithm>

namespace errand::tasks {

SkillServer::SkillServer(const TaskRegistry& registry, const TaskConfig& config) {
  for (const auto& type : registry.types()) {
    auto task = registry.create(type);
    task->configure(registry.declaration(type), config.timeout_for(type));
    (void)task->take_changed();
    tasks_.push_back(std::move(task));
  }
}

std::vector<TaskType> SkillServer::served_types() const {
  std::vector<TaskType> types;
  for (const auto& task : tasks_) types.push_back(task->type());
  return types;
}

std::vector<TaskDeclaration> SkillServer::served_tasks() const {
  std::vector<TaskDeclaration> served;
  for (const auto& task : tasks_) served.push_back(task->declaration());
  return served;
}

bool SkillServer::serves(std::string_view type) const {
  return std::any_of(tasks_.begin(), tasks_.end(), [&](const auto& task) { return task->type() == type; });
}

Task* SkillServer::task(std::string_view type) {
  for (auto& task : tasks_) {
    if (task->type() == type) return task.get();
  }
  return nullptr;
}

void SkillServer::handle(const TaskRequest& request, double now) {
  now_ = std::max(now_, now);
  handle(request);
}

void SkillServer::handle(const TaskRequest& request) {
  if (const auto* check = std::get_if<CheckTaskStatus>(&request); check && check->type.empty()) {
    publish_changes();
    for (auto& task : tasks_) publish_current(*task);
    return;
  }
  const TaskType& type = request_type(request);
  Task* target = task(type);
  std::uint64_t request_id = 0;
  if (const auto* start = std::get_if<StartTask>(&request)) request_id = start->request_id;
  if (const auto* stop = std::get_if<StopTask>(&request)) request_id = stop->request_id;
  if (const auto* restart = std::get_if<RestartTask>(&request)) request_id = restart->request_id;
  if (!target) {
    answer_unknown(request_id, type, "no skill here can do");
    return;
  }
  if (const auto* start = std::get_if<StartTask>(&request)) {
    if (!target->start(*start, now_)) {
      TaskStatus refused = target->status();
      refused.request_id = start->request_id;
      refused.status = Status::ERROR;
      refused.reason = Reason::busy;
      refused.info = "the " + type + " task is still working on request " +
                     std::to_string(target->status().request_id);
      refused.results.clear();
      publish_changes();
      publish(refused);
      return;
    }
  } else if (const auto* stop = std::get_if<StopTask>(&request)) {
    target->stop(*stop, now_);
  } else if (const auto* restart = std::get_if<RestartTask>(&request)) {
    if (!target->restart(*restart, now_)) {
      TaskStatus refused = target->status();
      refused.request_id = restart->request_id;
      refused.status = Status::ERROR;
      refused.reason = Reason::nothing_to_restart;
      refused.info = "the " + type + " task has never been started";
      publish_changes();
      publish(refused);
      return;
    }
  }
  // Every request is answered with the task's status after it, changed or not.
  (void)target->take_changed();
  publish_changes();
  publish_current(*target);
}

void SkillServer::update(double now) {
  now_ = std::max(now_, now);
  for (auto& task : tasks_) task->update(now_);
  publish_changes();
}

std::vector<TaskStatus> SkillServer::take_statuses() {
  std::vector<TaskStatus> statuses;
  statuses.swap(outbox_);
  return statuses;
}

TaskStatus SkillServer::status_of(std::string_view type) const {
  for (const auto& task : tasks_) {
    if (task->type() == type) return finish(task->status());
  }
  TaskStatus unknown;
  unknown.type = TaskType(type);
  unknown.status = Status::ERROR;
  unknown.state = State::ERROR;
  unknown.reason = Reason::unknown_task;
  return finish(unknown);
}

void SkillServer::set_status_decorator(std::function<void(TaskStatus&)> decorator) {
  decorator_ = std::move(decorator);
}

TaskStatus SkillServer::finish(TaskStatus status) const {
  status.stamp = now_;
  if (decorator_) decorator_(status);
  return status;
}

void SkillServer::publish(TaskStatus status) { outbox_.push_back(finish(std::move(status))); }

void SkillServer::publish_current(Task& task) { publish(task.status()); }

void SkillServer::publish_changes() {
  for (auto& task : tasks_) {
    if (task->take_changed()) publish_current(*task);
  }
}

void SkillServer::answer_unknown(std::uint64_t request_id, const TaskType& type, std::string_view what) {
  TaskStatus unknown;
  unknown.request_id = request_id;
  unknown.type = type;
  unknown.status = Status::ERROR;
  unknown.state = State::ERROR;
  unknown.reason = Reason::unknown_task;
  unknown.info = std::string(what) + " '" + type + "'";
  publish(std::move(unknown));
}

}  // namespace errand::tasks
