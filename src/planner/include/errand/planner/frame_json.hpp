#pragma once
// Frames from the command-frames spec's JSON (docs/command-frames.md), for running the expected
// frames of a corpus directly (`errand eval run --from-expected`) and for plans stored as JSON.

#include <nlohmann/json.hpp>
#include <vector>

#include "errand/language/frame.hpp"

namespace errand::planner {

// One frame; throws std::invalid_argument naming the field when the JSON does not have the
// spec's shape (a PERSON that is neither an object nor "me", a field of the wrong type, ...).
[[nodiscard]] language::Frame frame_from_json(const nlohmann::json& json);
// An array of frames ("steps" or a corpus line's "expected").
[[nodiscard]] std::vector<language::Frame> frames_from_json(const nlohmann::json& json);

}  // namespace errand::planner
