#include "errand/tasks/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/tasks/config_yaml.hpp"

namespace errand::tasks {
namespace {

using config_yaml::refuse_deep_nesting;
using config_yaml::where;

double seconds(const std::string& file, const YAML::Node& node, const std::string& what) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value) ||
      value < 0.0) {
    throw LoadError(where(file, node), what + " must be a number of seconds, 0 or more");
  }
  return value;
}

}  // namespace

double TaskConfig::timeout_for(std::string_view type) const {
  auto found = timeouts.find(type);
  return found != timeouts.end() ? found->second : default_timeout;
}

TaskConfig parse_task_config(std::string_view yaml_text, const std::string& file_name) {
  refuse_deep_nesting(yaml_text, file_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_location(file_name, error.mark), error.msg);
  }
  TaskConfig config;
  if (root.IsNull()) return config;
  if (!root.IsMap()) throw LoadError(where(file_name, root), "expected a map of task settings");
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    if (key == "default_timeout") {
      config.default_timeout = seconds(file_name, entry.second, "default_timeout");
    } else if (key == "timeouts") {
      if (entry.second.IsNull()) continue;
      if (!entry.second.IsMap()) {
        throw LoadError(where(file_name, entry.second), "timeouts must map task types to seconds");
      }
      for (const auto& timeout : entry.second) {
        if (!timeout.first.IsScalar() || timeout.first.Scalar().empty()) {
          throw LoadError(where(file_name, timeout.first), "a timeout needs a task type");
        }
        const std::string type = timeout.first.Scalar();
        config.timeouts[type] = seconds(file_name, timeout.second, "the timeout of '" + type + "'");
      }
    } else {
      throw LoadError(where(file_name, entry.first),
                      "unknown key '" + key + "' (expected default_timeout or timeouts)");
    }
  }
  return config;
}

TaskConfig load_task_config(const std::filesystem::path& file) {
  return parse_task_config(read_file(file), file.string());
}

TaskConfig load_default_task_config() { return load_task_config(data_dir() / "config" / "tasks.yaml"); }

}  // namespace errand::tasks
