#pragma once
// Per-type task timeouts, from data/config/tasks.yaml:
//
//   default_timeout: 120      # seconds of the skill side's clock; 0 = untimed
//   timeouts:
//     navigate: 180
//     hear: 20
//
// Unknown keys are errors (a misspelt key would otherwise silently do nothing).

#include <filesystem>
#include <map>
#include <string>
#include <string_view>

namespace errand::tasks {

struct TaskConfig {
  double default_timeout = 0.0;
  std::map<std::string, double, std::less<>> timeouts;

  [[nodiscard]] double timeout_for(std::string_view type) const;
};

// Throws errand::LoadError (file, line, reason) on bad input.
[[nodiscard]] TaskConfig parse_task_config(std::string_view yaml_text, const std::string& file_name);
[[nodiscard]] TaskConfig load_task_config(const std::filesystem::path& file);
// data_dir()/config/tasks.yaml
[[nodiscard]] TaskConfig load_default_task_config();

}  // namespace errand::tasks
