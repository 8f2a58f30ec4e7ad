#pragma once
// The robot's voice on the command line, shared by `errand run` and `errand skill-server --sim`:
// --speak (the sound device), --speak-to FILE.wav, --voice, --speak-rate, --sound-device
// (docs/speech.md).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "errand/voice/speaker.hpp"

namespace errand::app {

struct SpeechOptions {
  bool speak = false;
  std::string speak_to;
  std::string voice = "en-us";
  int speak_rate = 175;
  std::string sound_device;
};

inline void add_speech_options(CLI::App* command, SpeechOptions& o) {
  command->add_flag("--speak", o.speak, "Say the robot's lines on the sound device (espeak-ng, ALSA)");
  command->add_option("--speak-to", o.speak_to, "Write every line the robot says, in order, to this WAV file");
  command->add_option("--voice", o.voice, "espeak-ng voice for --speak/--speak-to, e.g. en-us, en-gb, en-gb+f3")
      ->default_val("en-us");
  command->add_option("--speak-rate", o.speak_rate, "Speaking speed in words per minute (80 to 450)")
      ->check(CLI::Range(80, 450))
      ->default_val(175);
  command->add_option("--sound-device", o.sound_device, "ALSA device for --speak (default: $ERRAND_SOUND_DEVICE or 'default')");
}

// The robot's voice when --speak or --speak-to asks for one; the device is opened and the voice
// checked before anything runs, so a missing sound card is one clear error at the start.
inline std::unique_ptr<voice::Speaker> make_speaker(const SpeechOptions& o) {
  if (!o.speak && o.speak_to.empty()) return nullptr;
  voice::SpeakerSettings settings;
  settings.voice = {o.voice, o.speak_rate, settings.voice.pitch};
  auto speaker = std::make_unique<voice::Speaker>(settings);
  speaker->check_voice();
  if (o.speak) speaker->play_on(o.sound_device.empty() ? voice::default_sound_device() : o.sound_device);
  if (!o.speak_to.empty()) speaker->append_to(o.speak_to);
  return speaker;
}

// Says a line; a sound device that fails halfway through a run stops the speaking, not the run.
inline void speak_line(std::unique_ptr<voice::Speaker>& speaker, const std::string& text) {
  if (!speaker) return;
  try {
    speaker->say(text);
  } catch (const voice::AudioDeviceError& error) {
    std::fprintf(stderr, "errand: speaking stopped: %s\n", error.what());
    speaker.reset();
  }
}

}  // namespace errand::app
