// libFuzzer target: an MLLR transform of any bytes. Whatever the reader takes has the shape it
// promises (per stream, per class, a matrix of length x length values and two vectors of length);
// whatever it refuses is a LoadError, never a crash, a hang or a huge allocation.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/voice/mllr.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto transform =
        errand::voice::parse_mllr(std::string_view(reinterpret_cast<const char*>(data), size), "<fuzz mllr>");
    for (const auto& stream : transform.streams) {
      if (stream.matrices.size() != transform.classes || stream.offsets.size() != transform.classes ||
          stream.scales.size() != transform.classes)
        std::abort();
      for (std::size_t c = 0; c < transform.classes; ++c)
        if (stream.matrices[c].size() != stream.length * stream.length ||
            stream.offsets[c].size() != stream.length || stream.scales[c].size() != stream.length)
          std::abort();
    }
  } catch (const errand::LoadError&) {
  }
  return 0;
}
