#pragma once
// Where a YAML node or a yaml-cpp error stands in its file, in errand's SourceLocation: one
// conversion for every errand loader (configs, worlds, knowledge, arenas), so every error names
// its file, line and column alike. Lines and columns are 1-based; 0 where yaml-cpp does not know
// (a null mark, a node that is not in the file).

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

#include "errand/common/error.hpp"

namespace errand {

inline SourceLocation yaml_location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null() || mark.line < 0) return {file, 0, 0};
  return {file, static_cast<std::size_t>(mark.line) + 1,
          mark.column >= 0 ? static_cast<std::size_t>(mark.column) + 1 : 0};
}

inline SourceLocation yaml_location(const std::string& file, const YAML::Node& node) {
  return node.IsDefined() ? yaml_location(file, node.Mark()) : SourceLocation{file, 0, 0};
}

// The same, to the line only (for files whose errors name lines, as the arena tables do).
inline SourceLocation yaml_line(const std::string& file, const YAML::Mark& mark) {
  SourceLocation location = yaml_location(file, mark);
  location.column = 0;
  return location;
}
inline SourceLocation yaml_line(const std::string& file, const YAML::Node& node) {
  SourceLocation location = yaml_location(file, node);
  location.column = 0;
  return location;
}

}  // namespace errand
