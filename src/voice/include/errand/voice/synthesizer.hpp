#pragma once
// Text to speech with espeak-ng through its C library (no programs spawned): the robot's spoken
// answers, and the test audio errand's recognition is measured with.

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "errand/voice/audio.hpp"

namespace errand::voice {

struct VoiceSettings {
  std::string voice = "en-us";  // an espeak-ng voice name, optionally with a variant: "en-gb+f3"
  int words_per_minute = 175;   // espeak-ng accepts 80..450
  int pitch = 50;               // 0..100, 50 is the voice's normal pitch
};

// espeak-ng could not be started or does not know a voice; the message says which and lists the
// English voices there are.
class SpeechError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Synthesizer {
 public:
  // Initialises espeak-ng once per process (its data from ESPEAK_DATA_PATH or the packaged
  // place); throws SpeechError when that fails.
  Synthesizer();

  // The spoken text, 16 kHz mono. Synchronous; espeak-ng is process-global, so calls from any
  // number of Synthesizers and threads are serialised by one mutex. Empty or blank text gives no
  // samples. Throws SpeechError for an unknown voice and std::invalid_argument for a speed or
  // pitch out of range.
  [[nodiscard]] Audio synthesize(std::string_view text, const VoiceSettings& settings);
  [[nodiscard]] Audio synthesize(std::string_view text) { return synthesize(text, VoiceSettings{}); }

  // Throws what synthesize would for these settings (unknown voice, speed or pitch out of range)
  // without speaking, so a command line can refuse a bad --voice before it starts.
  void check(const VoiceSettings& settings);

  // espeak-ng's English voices by the name synthesize accepts ("en-us", "en-gb", ...), sorted.
  [[nodiscard]] static std::vector<std::string> english_voices();
};

}  // namespace errand::voice
