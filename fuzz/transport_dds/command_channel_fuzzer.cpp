// libFuzzer target for the DDS command channel's message parsers: whatever arrives on
// rt/<ns>/command or rt/<ns>/command_status (any ROS 2 node can publish there) must be parsed or
// refused with an exception, never crash, and what errand encodes must decode unchanged.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "errand/transport/dds/command_channel.hpp"

namespace dds = errand::transport::dds;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view input(reinterpret_cast<const char*>(data), size);
  try {
    dds::CommandRequest request = dds::parse_command(input);
    if (dds::parse_command(dds::encode_command(request)) != request) std::abort();
  } catch (const std::exception&) {
    // Refused with a reason: the documented outcome for bad data.
  }
  try {
    dds::CommandEvent event = dds::decode_event(input);
    if (dds::decode_event(dds::encode_event(event)) != event) std::abort();
  } catch (const std::exception&) {
  }
  return 0;
}
