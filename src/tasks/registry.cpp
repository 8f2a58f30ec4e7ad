#include "errand/tasks/registry.hpp"

namespace errand::tasks {
namespace {

void check_declaration(const TaskDeclaration& declaration) {
  for (std::size_t i = 0; i < declaration.parameters.size(); ++i) {
    const ParameterDeclaration& parameter = declaration.parameters[i];
    const std::string where = "task type '" + declaration.type + "' parameter '" + parameter.name + "'";
    if (parameter.name.empty())
      throw Misuse("task type '" + declaration.type + "' declares a parameter without a name");
    for (std::size_t k = 0; k < i; ++k) {
      if (declaration.parameters[k].name == parameter.name) throw Misuse(where + " is declared twice");
    }
    for (const auto& common : common_parameters()) {
      if (common.name == parameter.name) throw Misuse(where + " is a parameter every task has");
    }
    if (parameter.default_value.empty()) continue;
    TaskInfo probe;
    probe.parameters.push_back({parameter.name, parameter.default_value});
    if (auto fits = check_request(TaskDeclaration{declaration.type, {parameter}}, probe); !fits) {
      throw Misuse(where + ": its default does not fit its type: " + fits.error().info);
    }
  }
}

}  // namespace

void TaskRegistry::add_factory(TaskDeclaration declaration, Factory factory) {
  if (declaration.type.empty()) throw Misuse("a task type needs a name");
  if (contains(declaration.type)) throw Misuse("task type '" + declaration.type + "' is registered twice");
  check_declaration(declaration);
  factories_.emplace_back(std::move(declaration), std::move(factory));
}

bool TaskRegistry::contains(std::string_view type) const {
  for (const auto& [declaration, factory] : factories_) {
    if (declaration.type == type) return true;
  }
  return false;
}

std::vector<TaskType> TaskRegistry::types() const {
  std::vector<TaskType> names;
  names.reserve(factories_.size());
  for (const auto& [declaration, factory] : factories_) names.push_back(declaration.type);
  return names;
}

const TaskDeclaration& TaskRegistry::declaration(std::string_view type) const {
  for (const auto& [declaration, factory] : factories_) {
    if (declaration.type == type) return declaration;
  }
  throw Misuse("task type '" + std::string(type) + "' is not registered");
}

std::unique_ptr<Task> TaskRegistry::create(std::string_view type) const {
  for (const auto& [declaration, factory] : factories_) {
    if (declaration.type == type) return factory();
  }
  return nullptr;
}

}  // namespace errand::tasks
