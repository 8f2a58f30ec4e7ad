#pragma once
// What the sound-device classes (SoundDevice in speaker.hpp, CaptureDevice in capture.hpp) share:
// the error they throw when there is no device, or it refuses the format.

#include <stdexcept>
#include <string>

namespace errand::voice {

// The ALSA device could not be opened or set up. The message names the device, the direction
// (playback or capture), ALSA's own reason, and what to do instead ("--speak-to FILE.wav").
class AudioDeviceError : public std::runtime_error {
 public:
  AudioDeviceError(std::string device, std::string message)
      : std::runtime_error(std::move(message)), device_(std::move(device)) {}
  [[nodiscard]] const std::string& device() const { return device_; }

 private:
  std::string device_;
};

// The device errand uses unless told otherwise: ALSA's "default" (ERRAND_SOUND_DEVICE overrides it).
[[nodiscard]] std::string default_sound_device();

}  // namespace errand::voice
