#pragma once
// Which task implementation serves which task type. One line per type, as in BehaviorTree.CPP:
//
//   registry.add<NavigateTask>("navigate", body);   // constructor arguments after the name
//
// Arguments passed as lvalues are kept by reference (they must outlive the registry's tasks);
// rvalues are copied. Types keep their registration order. A task class with a static
// provided_parameters() declares its parameters (parameters.hpp); the registry keeps them and
// the skill server announces them.

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "errand/tasks/messages.hpp"
#include "errand/tasks/task.hpp"

namespace errand::tasks {

class TaskRegistry {
 public:
  using Factory = std::function<std::unique_ptr<Task>()>;

  template <class T, class... Args>
  void add(std::string_view type, Args&&... args) {
    static_assert(std::is_base_of_v<Task, T>, "a registered task derives from errand::tasks::Task");
    ParameterList parameters;
    if constexpr (requires { T::provided_parameters(); }) parameters = T::provided_parameters();
    add_factory(TaskDeclaration{TaskType(type), std::move(parameters)}, [captured = std::tuple<Args...>(std::forward<Args>(args)...)]() {
      return std::apply([](auto&... a) -> std::unique_ptr<Task> { return std::make_unique<T>(a...); },
                        captured);
    });
  }

  // Throws errand::Misuse for an empty or already registered type, or a parameter declared
  // twice or with a default that does not fit its type.
  void add_factory(TaskDeclaration declaration, Factory factory);
  void add_factory(std::string_view type, Factory factory) {
    add_factory(TaskDeclaration{TaskType(type), {}}, std::move(factory));
  }

  [[nodiscard]] bool contains(std::string_view type) const;
  [[nodiscard]] std::vector<TaskType> types() const;
  // The declaration of a registered type; Misuse when it is not registered.
  [[nodiscard]] const TaskDeclaration& declaration(std::string_view type) const;
  // A new task of this type, or nullptr when none is registered. Types are matched exactly.
  [[nodiscard]] std::unique_ptr<Task> create(std::string_view type) const;

 private:
  std::vector<std::pair<TaskDeclaration, Factory>> factories_;
};

}  // namespace errand::tasks
