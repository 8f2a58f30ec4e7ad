#pragma once
// Speaking: text through the synthesizer to the sound device (ALSA) and/or appended to a WAV file,
// one line after another in the order they were said.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "errand/voice/audio.hpp"
#include "errand/voice/audio_device.hpp"
#include "errand/voice/synthesizer.hpp"

namespace errand::voice {

// An ALSA playback device, opened for 16-bit mono at 16 kHz (ALSA's plug layer converts to what
// the hardware wants).
class SoundDevice {
 public:
  // Opens the device now, so a missing one is reported before anything is said; throws
  // AudioDeviceError.
  explicit SoundDevice(std::string device = default_sound_device());
  ~SoundDevice();
  SoundDevice(const SoundDevice&) = delete;
  SoundDevice& operator=(const SoundDevice&) = delete;

  // Plays the audio (resampled to the device rate when needed) and returns once it has been
  // played. Throws AudioDeviceError when the device fails on the way.
  void play(const Audio& audio);

  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  std::string name_;
  void* pcm_ = nullptr;  // snd_pcm_t*, kept out of this header so users need no ALSA headers
};

struct SpeakerSettings {
  VoiceSettings voice;
  // Silence after each line in the WAV file, so lines do not run into each other.
  double gap_seconds = 0.3;
};

// Says lines of text on the chosen outputs. Not thread-safe; one Speaker per speaking robot.
class Speaker {
 public:
  explicit Speaker(SpeakerSettings settings = {});

  // Adds the sound device (opened now; throws AudioDeviceError when there is none).
  void play_on(std::string device = default_sound_device());
  // Adds a WAV file that every line is appended to. start_fresh: the file is replaced by an
  // empty WAV now (one run, one file); otherwise lines go after what the file already holds.
  void append_to(std::filesystem::path wav_file, bool start_fresh = true);

  // Throws SpeechError / std::invalid_argument now for voice settings say() would refuse.
  void check_voice() { synthesizer_.check(settings_.voice); }

  [[nodiscard]] bool has_outputs() const { return device_ != nullptr || !wav_file_.empty(); }

  // Synthesises the line and sends it to every output; blank text says nothing. Returns the
  // audio that was spoken.
  Audio say(std::string_view text);

 private:
  SpeakerSettings settings_;
  Synthesizer synthesizer_;
  std::unique_ptr<SoundDevice> device_;
  std::filesystem::path wav_file_;
};

}  // namespace errand::voice
