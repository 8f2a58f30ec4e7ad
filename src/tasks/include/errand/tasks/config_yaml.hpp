#pragma once
// Helpers shared by errand's YAML config loaders (data/config/tasks.yaml here, sim.yaml and the
// fault files in the simulator), so every config error names its file, line and column alike.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/common/yaml_location.hpp"

namespace errand::tasks::config_yaml {

// Where a YAML node stands in its file, 1-based (0 when yaml-cpp does not know).
inline SourceLocation where(const std::string& file, const YAML::Node& node) { return yaml_location(file, node); }

// yaml-cpp parses flow collections recursively; a few thousand nested brackets overflow the
// stack. No errand config nests deeper than a handful of levels, so deeper input is refused.
inline void refuse_deep_nesting(std::string_view text, const std::string& file) {
  int depth = 0;
  std::size_t line = 1;
  for (char c : text) {
    if (c == '\n') ++line;
    if (c == '[' || c == '{') {
      if (++depth > 32) throw LoadError({file, line, 0}, "brackets nested too deeply");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

}  // namespace errand::tasks::config_yaml
