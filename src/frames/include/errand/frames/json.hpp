#pragma once
// Frames as the command-frames spec's JSON (docs/command-frames.md), in both directions: what
// `errand parse --json` prints, and frames read back from a corpus's "expected" or a stored plan.

#include <nlohmann/json.hpp>
#include <vector>

#include "errand/frames/frame.hpp"

namespace errand::frames {

// Each frame holds only the fields it has. PERSON is an object or the string "me"; "about" is a
// PERSON or a THING ({"object" | "category", "at"}); quantity is a number or "all".
[[nodiscard]] nlohmann::ordered_json to_json(const Frame& frame);
[[nodiscard]] nlohmann::ordered_json to_json(const PersonRef& person);
[[nodiscard]] nlohmann::ordered_json to_json(const ThingRef& thing);

// One frame; throws std::invalid_argument naming the field when the JSON does not have the
// spec's shape (a PERSON that is neither an object nor "me", a field of the wrong type, a
// quantity below 2, ...). Unknown fields are ignored: a frame may carry more than the spec lists.
[[nodiscard]] Frame frame_from_json(const nlohmann::json& json);
// An array of frames ("steps" or a corpus line's "expected").
[[nodiscard]] std::vector<Frame> frames_from_json(const nlohmann::json& json);

}  // namespace errand::frames
