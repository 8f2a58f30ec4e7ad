// Any bytes as frame JSON: either a clear std::invalid_argument or frames that write back to JSON
// and read again to the same frames. Never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "errand/frames/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto json = nlohmann::json::parse(data, data + size, nullptr, false);
  if (json.is_discarded()) return 0;
  try {
    auto frames = json.is_array() ? errand::frames::frames_from_json(json)
                                  : std::vector<errand::frames::Frame>{errand::frames::frame_from_json(json)};
    nlohmann::ordered_json written = nlohmann::ordered_json::array();
    for (const auto& frame : frames) written.push_back(errand::frames::to_json(frame));
    auto reread = errand::frames::frames_from_json(nlohmann::json::parse(written.dump()));
    if (reread != frames) std::abort();  // the JSON lost something
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
