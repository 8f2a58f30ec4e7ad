#pragma once
// ALSA plumbing shared by SoundDevice (speaker.cpp) and CaptureDevice (capture.cpp).

#include <alsa/asoundlib.h>

#include <string>

namespace errand::voice::alsa {

// Opens `device` for 16-bit mono interleaved audio at `rate` with ALSA's plug layer converting
// and resampling for the hardware; throws AudioDeviceError with ALSA's reason and what to do.
snd_pcm_t* open_pcm(const std::string& device, snd_pcm_stream_t stream, int rate, unsigned latency_us);

// A sentence about an ALSA failure: "<what> on sound device '<device>': <reason>".
std::string describe(const std::string& device, const std::string& what, int code);

}  // namespace errand::voice::alsa
