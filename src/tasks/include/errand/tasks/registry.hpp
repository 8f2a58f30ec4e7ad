#pragma once
// Which task implementation serves which task type. One line per type, as in BehaviorTree.CPP:
//
//   registry.add<NavigateTask>("navigate", body);   // constructor arguments after the name
//
// Arguments passed as lvalues are kept by reference (they must outlive the registry's tasks);
// rvalues are copied. Types keep their registration order.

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
    add_factory(type, [captured = std::tuple<Args...>(std::forward<Args>(args)...)]() {
      return std::apply([](auto&... a) -> std::unique_ptr<Task> { return std::make_unique<T>(a...); },
                        captured);
    });
  }

  // Throws std::invalid_argument for an empty or already registered type.
  void add_factory(std::string_view type, Factory factory);

  [[nodiscard]] bool contains(std::string_view type) const;
  [[nodiscard]] std::vector<TaskType> types() const;
  // A new task of this type, or nullptr when none is registered. Types are matched exactly.
  [[nodiscard]] std::unique_ptr<Task> create(std::string_view type) const;

 private:
  std::vector<std::pair<TaskType, Factory>> factories_;
};

}  // namespace errand::tasks
