#pragma once
// Listening on the sound card: 16 kHz mono 16-bit samples from an ALSA capture device, read in
// chunks, and the loop that turns them into one utterance per spoken command.

#include <deque>
#include <functional>
#include <optional>
#include <string>

#include "errand/voice/audio.hpp"
#include "errand/voice/audio_device.hpp"
#include "errand/voice/utterance_segmenter.hpp"

namespace errand::voice {

struct CaptureSettings {
  std::string device = default_sound_device();
  int sample_rate = recognition_sample_rate;
  double chunk_seconds = 0.032;  // how much each read returns; also the reaction time
};

class CaptureDevice {
 public:
  // Opens and starts the device; throws AudioDeviceError when there is none.
  explicit CaptureDevice(CaptureSettings settings = {});
  ~CaptureDevice();
  CaptureDevice(const CaptureDevice&) = delete;
  CaptureDevice& operator=(const CaptureDevice&) = delete;

  // Blocks until one chunk has been captured. An overrun (samples lost because the caller was
  // slow) is recovered from and counted; a device that goes away throws AudioDeviceError.
  [[nodiscard]] Audio read_chunk();

  [[nodiscard]] int overruns() const { return overruns_; }
  [[nodiscard]] const CaptureSettings& settings() const { return settings_; }

 private:
  CaptureSettings settings_;
  void* pcm_ = nullptr;  // snd_pcm_t*
  int overruns_ = 0;
};

// Reads chunks from a capture device into a segmenter and hands out one utterance per call.
class UtteranceListener {
 public:
  // Both must outlive the listener.
  UtteranceListener(CaptureDevice& device, UtteranceSegmenter& segmenter);
  // Any other source of chunks (a network stream, a test); an empty chunk means the source has
  // ended, and the utterance in progress is returned if it holds speech.
  UtteranceListener(std::function<Audio()> read_chunk, UtteranceSegmenter& segmenter);

  // Blocks until the next utterance is complete and returns it; nullopt when keep_listening()
  // (checked after every chunk; empty: always) says to stop first. Utterances that complete in
  // the same chunk are queued, never dropped.
  [[nodiscard]] std::optional<Utterance> next(const std::function<bool()>& keep_listening = {});

 private:
  std::function<Audio()> read_chunk_;
  UtteranceSegmenter& segmenter_;
  std::deque<Utterance> pending_;
  bool ended_ = false;
};

}  // namespace errand::voice
