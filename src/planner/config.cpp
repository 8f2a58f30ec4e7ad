#include "errand/planner/config.hpp"

#include <yaml-cpp/yaml.h>

#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"

namespace errand::planner {

double PlannerConfig::stall_timeout_for(const std::string& type) const {
  auto found = stall_timeouts.find(type);
  return found == stall_timeouts.end() ? stall_timeout : found->second;
}

double PlannerConfig::timeout_for(const std::string& type) const {
  auto found = step_timeouts.find(type);
  return found == step_timeouts.end() ? step_timeout : found->second;
}

namespace {

SourceLocation where(const std::string& source, const YAML::Node& node) { return yaml_location(source, node); }

template <typename T>
T read_scalar(const std::string& source, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) throw LoadError(where(source, node), "'" + key + "' must be a single value");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw LoadError(where(source, node), "'" + key + "' has a value of the wrong type: '" + node.Scalar() + "'");
  }
}

// Seconds where 0 means "off".
double read_seconds_or_off(const std::string& source, const YAML::Node& node, const std::string& key) {
  auto value = read_scalar<double>(source, node, key);
  if (!(value >= 0.0) || value > 1e7) throw LoadError(where(source, node), "'" + key + "' must be 0 (off) or a positive number of seconds");
  return value;
}

double read_seconds(const std::string& source, const YAML::Node& node, const std::string& key) {
  auto value = read_scalar<double>(source, node, key);
  if (!(value > 0.0) || value > 1e7) throw LoadError(where(source, node), "'" + key + "' must be a positive number of seconds");
  return value;
}

int read_count(const std::string& source, const YAML::Node& node, const std::string& key, int low) {
  auto value = read_scalar<int>(source, node, key);
  if (value < low || value > 1000) {
    throw LoadError(where(source, node), "'" + key + "' must be a whole number from " + std::to_string(low) + " to 1000");
  }
  return value;
}

// A map of task types to seconds ("step_timeouts:\n  navigate: 300"), each read by `read`.
std::map<std::string, double> read_seconds_per_type(
    const std::string& source, const YAML::Node& value, const std::string& key,
    double (*read)(const std::string&, const YAML::Node&, const std::string&)) {
  std::map<std::string, double> seconds;
  if (value.IsNull()) return seconds;
  if (!value.IsMap()) throw LoadError(where(source, value), "'" + key + "' must map task types to seconds");
  for (const auto& per_type : value) {
    if (!per_type.first.IsScalar()) throw LoadError(where(source, per_type.first), "task types must be plain names");
    seconds[per_type.first.Scalar()] = read(source, per_type.second, key + "." + per_type.first.Scalar());
  }
  return seconds;
}

}  // namespace

PlannerConfig parse_planner_config(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw LoadError(yaml_location(source, error.mark), error.msg);
  }
  PlannerConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw LoadError(where(source, root), "the planner config must be a map of keys");
  for (const auto& entry : root) {
    if (!entry.first.IsScalar()) throw LoadError(where(source, entry.first), "keys must be plain names");
    const auto key = entry.first.Scalar();
    const auto& value = entry.second;
    if (key == "max_retries") config.max_retries = read_count(source, value, key, 0);
    else if (key == "status_check_period") config.status_check_period = read_seconds(source, value, key);
    else if (key == "watchdog_timeout") config.watchdog_timeout = read_seconds(source, value, key);
    else if (key == "step_timeout") config.step_timeout = read_seconds(source, value, key);
    else if (key == "stop_timeout") config.stop_timeout = read_seconds(source, value, key);
    else if (key == "stall_timeout") config.stall_timeout = read_seconds_or_off(source, value, key);
    else if (key == "default_learn_name") config.default_learn_name = read_scalar<std::string>(source, value, key);
    else if (key == "max_search_rooms") config.max_search_rooms = read_count(source, value, key, 1);
    else if (key == "max_candidates") config.max_candidates = read_count(source, value, key, 1);
    else if (key == "max_search_places") config.max_search_places = read_count(source, value, key, 0);
    else if (key == "step_timeouts") config.step_timeouts = read_seconds_per_type(source, value, key, read_seconds);
    else if (key == "stall_timeouts") config.stall_timeouts = read_seconds_per_type(source, value, key, read_seconds_or_off);
    else {
      throw LoadError(where(source, entry.first), "unknown key '" + key + "'");
    }
  }
  if (config.default_learn_name.empty()) throw LoadError({source, 0, 0}, "'default_learn_name' must not be empty");
  return config;
}

PlannerConfig load_planner_config(const std::filesystem::path& file) {
  return parse_planner_config(read_file(file), file.string());
}

PlannerConfig default_planner_config() {
  auto file = data_dir() / "config" / "planner.yaml";
  std::error_code error;
  if (!std::filesystem::exists(file, error)) return {};
  return load_planner_config(file);
}

}  // namespace errand::planner
