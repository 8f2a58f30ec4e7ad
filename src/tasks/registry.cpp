#include "errand/tasks/registry.hpp"

namespace errand::tasks {

void TaskRegistry::add_factory(std::string_view type, Factory factory) {
  if (type.empty()) throw std::invalid_argument("a task type needs a name");
  if (contains(type)) {
    throw std::invalid_argument("task type '" + std::string(type) + "' is registered twice");
  }
  factories_.emplace_back(TaskType(type), std::move(factory));
}

bool TaskRegistry::contains(std::string_view type) const {
  for (const auto& [name, factory] : factories_) {
    if (name == type) return true;
  }
  return false;
}

std::vector<TaskType> TaskRegistry::types() const {
  std::vector<TaskType> names;
  names.reserve(factories_.size());
  for (const auto& [name, factory] : factories_) names.push_back(name);
  return names;
}

std::unique_ptr<Task> TaskRegistry::create(std::string_view type) const {
  for (const auto& [name, factory] : factories_) {
    if (name == type) return factory();
  }
  return nullptr;
}

}  // namespace errand::tasks
