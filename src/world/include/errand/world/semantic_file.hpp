#pragma once
// semantic.yaml: the human-editable file that holds a world's semantic layers (see
// docs/world-format.md). Parsing checks the file's shape (types, required fields) and throws
// LoadError with file and line; what the content means (overlapping rooms, unknown categories,
// dangling references) is checked by validate() and reported as Diagnostics.

#include <string>
#include <string_view>

#include "errand/world/entities.hpp"

namespace errand::world {

// `file` names the input in LoadErrors (a real path or a virtual name such as "<fuzz>").
[[nodiscard]] SemanticMap parse_semantic_yaml(std::string_view text, const std::string& file);

// The semantic.yaml text for the map; parse_semantic_yaml(to_semantic_yaml(m)) == m.
[[nodiscard]] std::string to_semantic_yaml(const SemanticMap& map);

}  // namespace errand::world
