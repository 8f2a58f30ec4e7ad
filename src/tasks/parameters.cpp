#include "errand/tasks/parameters.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace errand::tasks {
namespace {

std::string quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

expected<void, Refusal> check_value(const ParameterDeclaration& declaration, std::string_view text) {
  switch (declaration.type) {
    case ParameterType::text:
      return {};
    case ParameterType::integer: {
      auto value = parse_integer(declaration.name, text);
      if (!value) return tl::unexpected(value.error());
      return {};
    }
    case ParameterType::number: {
      auto value = parse_number(declaration.name, text);
      if (!value) return tl::unexpected(value.error());
      return {};
    }
    case ParameterType::boolean: {
      auto value = parse_boolean(declaration.name, text);
      if (!value) return tl::unexpected(value.error());
      return {};
    }
  }
  return {};
}

}  // namespace

const ParameterDeclaration* TaskDeclaration::find(std::string_view name) const {
  for (const auto& parameter : parameters) {
    if (parameter.name == name) return &parameter;
  }
  for (const auto& parameter : common_parameters()) {
    if (parameter.name == name) return &parameter;
  }
  return nullptr;
}

const ParameterList& common_parameters() {
  static const ParameterList common{
      {"timeout", ParameterType::number, "",
       "seconds after which this request fails with reason timeout (0: untimed); default from tasks.yaml"},
      {"hold_finished", ParameterType::boolean, "false",
       "stay FINISHED after success until stopped, instead of cleaning up at once"},
  };
  return common;
}

std::string_view to_string(ParameterType type) {
  switch (type) {
    case ParameterType::text:
      return "text";
    case ParameterType::integer:
      return "integer";
    case ParameterType::number:
      return "number";
    case ParameterType::boolean:
      return "boolean";
  }
  return "text";
}

std::optional<ParameterType> parse_parameter_type(std::string_view text) {
  for (auto type :
       {ParameterType::text, ParameterType::integer, ParameterType::number, ParameterType::boolean}) {
    if (to_string(type) == text) return type;
  }
  return std::nullopt;
}

expected<long, Refusal> parse_integer(std::string_view name, std::string_view text) {
  long value = 0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) {
    return refuse(Reason::bad_request,
                  "parameter " + quoted(name) + " must be a whole number, not " + quoted(text));
  }
  return value;
}

expected<double, Refusal> parse_number(std::string_view name, std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !std::isfinite(value)) {
    return refuse(Reason::bad_request,
                  "parameter " + quoted(name) + " must be a number, not " + quoted(text));
  }
  return value;
}

expected<bool, Refusal> parse_boolean(std::string_view name, std::string_view text) {
  if (text == "true" || text == "1" || text == "yes") return true;
  if (text == "false" || text == "0" || text == "no") return false;
  return refuse(Reason::bad_request,
                "parameter " + quoted(name) + " must be true or false, not " + quoted(text));
}

expected<void, Refusal> check_request(const TaskDeclaration& declaration, const TaskInfo& info) {
  for (const auto* list : {&common_parameters(), &declaration.parameters}) {
    for (const auto& parameter : *list) {
      const std::string* value = find_parameter(info.parameters, parameter.name);
      if (!value) {
        if (parameter.required) {
          return refuse(Reason::bad_request, "the " + declaration.type + " task needs parameter " +
                                                 quoted(parameter.name) + " (" + parameter.description + ")");
        }
        continue;
      }
      if (auto checked = check_value(parameter, *value); !checked) {
        return refuse(Reason::bad_request, "the " + declaration.type + " task: " + checked.error().info);
      }
    }
  }
  return {};
}

const TaskDeclaration* find_declaration(const std::vector<TaskDeclaration>& served, std::string_view type) {
  for (const auto& declaration : served) {
    if (declaration.type == type) return &declaration;
  }
  return nullptr;
}

}  // namespace errand::tasks
