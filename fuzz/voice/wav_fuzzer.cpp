// Fuzzes the WAV reader: whatever it accepts must survive resampling and a write/read round trip
// with the same samples; whatever it rejects must be a LoadError, never a crash or a huge
// allocation.
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "errand/common/error.hpp"
#include "errand/voice/audio.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace errand::voice;
  const std::span<const std::uint8_t> bytes(data, size);
  try {
    const Audio native = parse_wav_native_rate(bytes, "<fuzz wav>");
    // Resampling is linear in the length; keep each input fast.
    if (native.samples.size() <= 4000) (void)resample(native, recognition_sample_rate);
    const std::string encoded = encode_wav(native);
    const Audio back = parse_wav_native_rate(
        std::span(reinterpret_cast<const std::uint8_t*>(encoded.data()), encoded.size()), "<round trip>");
    if (back.samples != native.samples || back.sample_rate != native.sample_rate) std::abort();
  } catch (const errand::LoadError&) {
  }
  return 0;
}
