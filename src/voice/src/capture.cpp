// Speech in from the sound card: ALSA capture in chunks, fed to the utterance segmenter.

#include "errand/voice/capture.hpp"

#include <cmath>
#include <stdexcept>

#include "audio_device_alsa.hpp"

namespace errand::voice {
namespace {
snd_pcm_t* as_pcm(void* handle) { return static_cast<snd_pcm_t*>(handle); }
}  // namespace

CaptureDevice::CaptureDevice(CaptureSettings settings) : settings_(std::move(settings)) {
  if (settings_.sample_rate < 1000 || settings_.sample_rate > 768000) {
    throw std::invalid_argument("capture: sample rate " + std::to_string(settings_.sample_rate) + " Hz is outside 1000 to 768000 Hz");
  }
  if (!(settings_.chunk_seconds > 0.0 && settings_.chunk_seconds <= 1.0)) {
    throw std::invalid_argument("capture: chunk_seconds must be in (0, 1]");
  }
  // A buffer of a few chunks, so a busy recogniser does not lose audio at once.
  const auto latency_us = static_cast<unsigned>(std::lround(settings_.chunk_seconds * 4e6));
  pcm_ = alsa::open_pcm(settings_.device, SND_PCM_STREAM_CAPTURE, settings_.sample_rate, latency_us);
  const int code = snd_pcm_start(as_pcm(pcm_));
  if (code < 0) {
    snd_pcm_close(as_pcm(pcm_));
    pcm_ = nullptr;
    throw AudioDeviceError(settings_.device, alsa::describe(settings_.device, "cannot start capture", code));
  }
}

CaptureDevice::~CaptureDevice() {
  if (pcm_ != nullptr) snd_pcm_close(as_pcm(pcm_));
}

Audio CaptureDevice::read_chunk() {
  Audio chunk;
  chunk.sample_rate = settings_.sample_rate;
  const auto frames = static_cast<std::size_t>(std::max(1L, std::lround(settings_.chunk_seconds * settings_.sample_rate)));
  chunk.samples.resize(frames);
  std::size_t filled = 0;
  while (filled < frames) {
    snd_pcm_sframes_t got = snd_pcm_readi(as_pcm(pcm_), chunk.samples.data() + filled, frames - filled);
    if (got < 0) {
      if (got == -EPIPE) ++overruns_;
      got = snd_pcm_recover(as_pcm(pcm_), static_cast<int>(got), 1);
      if (got < 0) throw AudioDeviceError(settings_.device, alsa::describe(settings_.device, "capture failed", static_cast<int>(got)));
      snd_pcm_start(as_pcm(pcm_));
      continue;
    }
    filled += static_cast<std::size_t>(got);
  }
  return chunk;
}

UtteranceListener::UtteranceListener(CaptureDevice& device, UtteranceSegmenter& segmenter)
    : read_chunk_([&device] { return device.read_chunk(); }), segmenter_(segmenter) {
  if (device.settings().sample_rate != segmenter.settings().sample_rate) {
    throw std::invalid_argument("listen: the capture device and the segmenter use different sample rates");
  }
}

UtteranceListener::UtteranceListener(std::function<Audio()> read_chunk, UtteranceSegmenter& segmenter)
    : read_chunk_(std::move(read_chunk)), segmenter_(segmenter) {
  if (!read_chunk_) throw std::invalid_argument("listen: no source of audio chunks");
}

std::optional<Utterance> UtteranceListener::next(const std::function<bool()>& keep_listening) {
  while (pending_.empty() && !ended_) {
    if (keep_listening && !keep_listening()) return std::nullopt;
    const Audio chunk = read_chunk_();
    if (chunk.samples.empty()) {
      ended_ = true;
      if (auto last = segmenter_.flush()) pending_.push_back(std::move(*last));
      break;
    }
    if (chunk.sample_rate != segmenter_.settings().sample_rate) {
      throw std::invalid_argument("listen: a chunk at " + std::to_string(chunk.sample_rate) + " Hz for a segmenter at " +
                                  std::to_string(segmenter_.settings().sample_rate) + " Hz");
    }
    for (auto& utterance : segmenter_.feed(chunk.samples)) pending_.push_back(std::move(utterance));
  }
  if (pending_.empty()) return std::nullopt;
  Utterance next = std::move(pending_.front());
  pending_.pop_front();
  return next;
}

}  // namespace errand::voice
