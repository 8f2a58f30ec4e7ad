// Speech out: the synthesizer's audio played on ALSA and/or appended to a WAV file.

#include "errand/voice/speaker.hpp"

#include <algorithm>

#include "audio_device_alsa.hpp"

namespace errand::voice {
namespace {
snd_pcm_t* as_pcm(void* handle) { return static_cast<snd_pcm_t*>(handle); }
constexpr unsigned playback_latency_us = 100000;  // 0.1 s of buffer: smooth, still prompt
}  // namespace

SoundDevice::SoundDevice(std::string device) : name_(std::move(device)) {
  pcm_ = alsa::open_pcm(name_, SND_PCM_STREAM_PLAYBACK, recognition_sample_rate, playback_latency_us);
}

SoundDevice::~SoundDevice() {
  if (pcm_ != nullptr) snd_pcm_close(as_pcm(pcm_));
}

void SoundDevice::play(const Audio& audio) {
  const Audio converted = audio.sample_rate == recognition_sample_rate ? audio : resample(audio, recognition_sample_rate);
  const std::int16_t* next = converted.samples.data();
  auto left = static_cast<snd_pcm_uframes_t>(converted.samples.size());
  while (left > 0) {
    snd_pcm_sframes_t written = snd_pcm_writei(as_pcm(pcm_), next, left);
    if (written < 0) {
      // An underrun (-EPIPE) or a suspend: recover and go on; anything else is fatal.
      written = snd_pcm_recover(as_pcm(pcm_), static_cast<int>(written), 1);
      if (written < 0) throw AudioDeviceError(name_, alsa::describe(name_, "playing failed", static_cast<int>(written)));
      continue;
    }
    next += written;
    left -= static_cast<snd_pcm_uframes_t>(written);
  }
  const int code = snd_pcm_drain(as_pcm(pcm_));
  if (code < 0) throw AudioDeviceError(name_, alsa::describe(name_, "playing failed", code));
  snd_pcm_prepare(as_pcm(pcm_));  // drain stops the stream; the next play starts it again
}

Speaker::Speaker(SpeakerSettings settings) : settings_(std::move(settings)) {}

void Speaker::play_on(std::string device) { device_ = std::make_unique<SoundDevice>(std::move(device)); }

void Speaker::append_to(std::filesystem::path wav_file, bool start_fresh) {
  if (start_fresh) write_wav(wav_file, Audio{});
  wav_file_ = std::move(wav_file);
}

Audio Speaker::say(std::string_view text) {
  Audio audio = synthesizer_.synthesize(text, settings_.voice);
  if (audio.samples.empty()) return audio;
  if (!wav_file_.empty()) {
    Audio with_gap = audio;
    append_audio(with_gap, make_silence(std::max(0.0, settings_.gap_seconds), audio.sample_rate));
    append_wav(wav_file_, with_gap);
  }
  if (device_) device_->play(audio);
  return audio;
}

}  // namespace errand::voice
