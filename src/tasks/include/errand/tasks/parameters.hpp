#pragma once
// Declared task parameters (as BehaviorTree.CPP's providedPorts()/getInput<T>): every task type
// says which parameters it reads, of which type, with which default, and what each means. A
// skill server announces the declarations with the types it serves; the planner and the studio
// check a step against them before sending StartTask, and a task reads its parameters through
// Task::parameter<T>(name), which refuses a missing or ill-typed value with bad_request.
//
// A task class declares them with a static member:
//
//   static tasks::ParameterList provided_parameters() {
//     return {{"times", tasks::ParameterType::integer, "3", "how many times to wave, 1 to 20"}};
//   }

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/expected.hpp"
#include "errand/tasks/messages.hpp"

namespace errand::tasks {

enum class ParameterType : std::uint8_t { text, integer, number, boolean };

// One parameter of a task type. Plain data: it travels in ServedTasks.
struct ParameterDeclaration {
  std::string name;
  ParameterType type = ParameterType::text;
  std::string default_value;  // used when the request does not give the parameter
  std::string description;    // a sentence for the people who write planners and studios
  bool required = false;      // true: a request without it is refused (the default is unused)
  bool operator==(const ParameterDeclaration&) const = default;
};
using ParameterList = std::vector<ParameterDeclaration>;

// What a skill server serves: a type and its parameters.
struct TaskDeclaration {
  TaskType type;
  ParameterList parameters;
  bool operator==(const TaskDeclaration&) const = default;

  // The declaration of `name`, or nullptr.
  [[nodiscard]] const ParameterDeclaration* find(std::string_view name) const;
};

// The parameters every task understands, whatever its type (handled by tasks::Task itself).
[[nodiscard]] const ParameterList& common_parameters();

[[nodiscard]] std::string_view to_string(ParameterType type);
[[nodiscard]] std::optional<ParameterType> parse_parameter_type(std::string_view text);

// The typed value of a parameter's text, or bad_request with a sentence naming the parameter.
[[nodiscard]] expected<long, Refusal> parse_integer(std::string_view name, std::string_view text);
[[nodiscard]] expected<double, Refusal> parse_number(std::string_view name, std::string_view text);
[[nodiscard]] expected<bool, Refusal> parse_boolean(std::string_view name, std::string_view text);

// Checks a request against its type's declaration: every required parameter is given and every
// declared parameter given has a value of its type. Parameters the declaration does not name
// pass unchecked (a planner may add hints another skill server understands). The first problem
// is refused with bad_request and a sentence.
[[nodiscard]] expected<void, Refusal> check_request(const TaskDeclaration& declaration, const TaskInfo& info);

// The declaration of `type` among `served`, or nullptr.
[[nodiscard]] const TaskDeclaration* find_declaration(const std::vector<TaskDeclaration>& served,
                                                      std::string_view type);

}  // namespace errand::tasks
