// libFuzzer target for the DDS command channel's message parsers: whatever arrives on
// rt/<ns>/command or rt/<ns>/command_status (any ROS 2 node can publish there) must be parsed or
// refused with an exception, never crash, and what errand encodes must decode unchanged. Text
// that is not UTF-8 is encoded with U+FFFD in place of the bad bytes: it decodes to that
// replacement, which then stays as it is.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "errand/common/utf8.hpp"
#include "errand/transport/dds/command_channel.hpp"

namespace dds = errand::transport::dds;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    dds::CommandRequest request = dds::parse_command(input);
    auto once = dds::parse_command(dds::encode_command(request));
    const bool utf8 = errand::is_valid_utf8(request.id) && errand::is_valid_utf8(request.text);
    if (utf8 && once != request) std::abort();
    if (!utf8 && dds::parse_command(dds::encode_command(once)) != once) std::abort();
  } catch (const std::exception&) {
    // Refused with a reason: the documented outcome for bad data.
  }
  try {
    dds::CommandEvent event = dds::decode_event(input);
    auto once = dds::decode_event(dds::encode_event(event));
    const bool utf8 = errand::is_valid_utf8(event.id) && errand::is_valid_utf8(event.command) &&
                      errand::is_valid_utf8(event.event) && errand::is_valid_utf8(event.message);
    if (utf8 && once != event) std::abort();
    if (!utf8 && dds::decode_event(dds::encode_event(once)) != once) std::abort();
  } catch (const std::exception&) {
  }
  return 0;
}
