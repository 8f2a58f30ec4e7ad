// The sound device: which one, ALSA's error messages, opening a PCM.

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "audio_device_alsa.hpp"
#include "errand/voice/audio_device.hpp"

namespace errand::voice {

std::string default_sound_device() {
  const char* chosen = std::getenv("ERRAND_SOUND_DEVICE");
  return (chosen != nullptr && *chosen != 0) ? std::string(chosen) : std::string("default");
}

namespace alsa {
namespace {

// ALSA prints its own diagnostics to stderr (a dozen lines for a machine without a card). errand
// keeps the last one for its own error message instead, so the user reads one clear sentence.
thread_local std::string last_alsa_message;

void keep_alsa_message(const char* /*file*/, int /*line*/, const char* /*function*/, int /*err*/, const char* format, ...) {
  char buffer[512];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(buffer, sizeof buffer, format, arguments);
  va_end(arguments);
  last_alsa_message = buffer;
}

void install_error_handler() {
  static std::once_flag once;
  std::call_once(once, [] { snd_lib_error_set_handler(keep_alsa_message); });
}

}  // namespace

std::string describe(const std::string& device, const std::string& what, int code) {
  std::string text = what + " on sound device '" + device + "': " + snd_strerror(code);
  if (!last_alsa_message.empty()) text += " (ALSA: " + last_alsa_message + ")";
  return text;
}

snd_pcm_t* open_pcm(const std::string& device, snd_pcm_stream_t stream, int rate, unsigned latency_us) {
  install_error_handler();
  last_alsa_message.clear();
  const bool playback = stream == SND_PCM_STREAM_PLAYBACK;
  const std::string direction = playback ? "playback" : "capture";
  snd_pcm_t* pcm = nullptr;
  int code = snd_pcm_open(&pcm, device.c_str(), stream, 0);
  if (code < 0) {
    throw AudioDeviceError(device, "no sound device for " + direction + ": " +
                                       describe(device, "cannot open", code) +
                                       (playback ? ". Use --speak-to FILE.wav to write the speech to a file, or set "
                                                   "ERRAND_SOUND_DEVICE to an ALSA device name (see `aplay -L`)."
                                                 : ". Give a WAV file to listen to instead, or set ERRAND_SOUND_DEVICE "
                                                   "to an ALSA capture device (see `arecord -L`)."));
  }
  code = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED, 1,
                            static_cast<unsigned>(rate), 1 /*let ALSA resample*/, latency_us);
  if (code < 0) {
    snd_pcm_close(pcm);
    throw AudioDeviceError(device, describe(device, "cannot set 16-bit mono " + std::to_string(rate) + " Hz " + direction, code));
  }
  return pcm;
}

}  // namespace alsa
}  // namespace errand::voice
