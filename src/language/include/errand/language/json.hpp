#pragma once
// Frames as the command-frames spec's JSON (docs/command-frames.md), and the spec's comparison
// rules: values case-insensitive with '_', '-' and spaces alike; a frame may carry more fields
// than expected, but every expected field must be there and equal.

#include <nlohmann/json.hpp>
#include <string>

#include "errand/frames/json.hpp"
#include "errand/language/frame.hpp"

namespace errand::language {

// {"text", "ok", "steps", ["error"], ["question"], ["unknown_words"], ["unknown_names"],
// ["unused_verbs"], ["corrections"], ["confidence"]}; each step holds only the fields its frame has. PERSON is an
// object or the string "me".
[[nodiscard]] nlohmann::ordered_json to_json(const ParseResult& result);
// Frames and persons: the frames contract's JSON (errand/frames/json.hpp).
using frames::to_json;

// True when got matches expected by the spec's rules. When not and why is given, *why says the
// first difference ("step 2: field 'to': expected \"me\", got \"kitchen\"").
[[nodiscard]] bool json_matches(const nlohmann::json& expected, const nlohmann::json& got,
                                std::string* why = nullptr);

// Frames readably, one step a line: "1. grab object=plate from=tv stand".
[[nodiscard]] std::string to_text(const ParseResult& result);

}  // namespace errand::language
