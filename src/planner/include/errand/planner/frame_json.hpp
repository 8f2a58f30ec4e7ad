#pragma once
// Frames from the command-frames spec's JSON: the frames contract's reader (errand/frames/json.hpp),
// named here for the planner's users (`errand eval run --from-expected`, plans stored as JSON).

#include "errand/frames/json.hpp"
#include "errand/language/frame.hpp"

namespace errand::planner {

using frames::frame_from_json;
using frames::frames_from_json;

}  // namespace errand::planner
