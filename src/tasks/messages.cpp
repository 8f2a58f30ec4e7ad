#include "errand/tasks/messages.hpp"

#include <ostream>

namespace errand::tasks {

const TaskType& request_type(const TaskRequest& request) {
  return std::visit(
      [](const auto& message) -> const TaskType& {
        if constexpr (std::is_same_v<std::decay_t<decltype(message)>, StartTask>) {
          return message.info.type;
        } else {
          return message.type;
        }
      },
      request);
}

std::ostream& operator<<(std::ostream& out, Reason reason) { return out << to_string(reason); }

std::optional<Reason> parse_reason(std::string_view wire) {
  for (int code = 0; code <= static_cast<int>(Reason::internal_error); ++code) {
    const auto reason = static_cast<Reason>(code);
    if (to_string(reason) == wire) return reason;
  }
  return std::nullopt;
}

std::string_view to_string(Status status) {
  switch (status) {
    case Status::NOT_STARTED: return "NOT_STARTED";
    case Status::RUNNING: return "RUNNING";
    case Status::ERROR: return "ERROR";
    case Status::SUCCESS: return "SUCCESS";
  }
  return "?";
}

std::string_view to_string(State state) {
  switch (state) {
    case State::READY: return "READY";
    case State::PERFORMING_TASK: return "PERFORMING_TASK";
    case State::ERROR: return "ERROR";
    case State::CLEANING_UP: return "CLEANING_UP";
    case State::FINISHED: return "FINISHED";
  }
  return "?";
}

const std::string* find_parameter(const std::vector<Parameter>& parameters, std::string_view key) {
  for (const auto& parameter : parameters) {
    if (parameter.key == key) return &parameter.value;
  }
  return nullptr;
}

std::string parameter_or(const std::vector<Parameter>& parameters, std::string_view key,
                         std::string_view fallback) {
  const std::string* value = find_parameter(parameters, key);
  return value ? *value : std::string(fallback);
}

std::vector<std::string> all_parameters(const std::vector<Parameter>& parameters,
                                        std::string_view key) {
  std::vector<std::string> values;
  for (const auto& parameter : parameters) {
    if (parameter.key == key) values.push_back(parameter.value);
  }
  return values;
}

void set_parameter(std::vector<Parameter>& parameters, std::string_view key, std::string value) {
  for (auto& parameter : parameters) {
    if (parameter.key == key) {
      parameter.value = std::move(value);
      return;
    }
  }
  parameters.push_back({std::string(key), std::move(value)});
}

}  // namespace errand::tasks
