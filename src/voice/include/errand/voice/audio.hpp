#pragma once
// Audio as errand's voice code passes it around: 16-bit mono samples at a sample rate (16 kHz,
// what the recogniser wants, unless said otherwise), WAV files in and out, resampling, and a
// reproducible noise floor for testing recognition in a noisy room.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace errand::voice {

// The rate the recogniser listens at and read_wav converts every file to.
inline constexpr int recognition_sample_rate = 16000;

// Mono, 16-bit signed samples.
struct Audio {
  int sample_rate = recognition_sample_rate;
  std::vector<std::int16_t> samples;

  // Length in seconds; 0 for no samples (or a sample rate that is not positive).
  [[nodiscard]] double seconds() const;
};

// Reads a RIFF/WAVE file: PCM with 8, 16, 24 or 32 bits, IEEE float with 32 or 64 bits (plain or
// WAVE_FORMAT_EXTENSIBLE), any number of channels (averaged to mono), any rate from 1 kHz to
// 768 kHz (resampled to 16 kHz). Every chunk size is checked against the file; a file that is
// truncated, malformed or in a format errand does not read throws errand::LoadError naming the
// file, the byte offset and what is wrong.
[[nodiscard]] Audio read_wav(const std::filesystem::path& path);

// The same for WAV bytes already in memory; source_name names them in errors.
[[nodiscard]] Audio parse_wav(std::span<const std::uint8_t> bytes, const std::string& source_name);

// Like parse_wav, but mono at the file's own rate (no resampling).
[[nodiscard]] Audio parse_wav_native_rate(std::span<const std::uint8_t> bytes,
                                          const std::string& source_name);

// A canonical 44-byte-header 16-bit mono PCM WAV of the audio at its own rate.
[[nodiscard]] std::string encode_wav(const Audio& audio);

// Writes encode_wav(audio) through errand::write_file_atomically (never a half-written file).
// Throws std::invalid_argument for a sample rate that is not positive, std::system_error when
// the file cannot be written.
void write_wav(const std::filesystem::path& path, const Audio& audio);

// Appends audio to a 16-bit mono PCM WAV (creating it when it is missing or empty), resampled to
// the file's rate when it differs. The whole file is rewritten atomically, so an interrupted
// append loses nothing that was there. Throws errand::LoadError when the existing file is not a
// WAV errand can append to (other sample formats or several channels are not rewritten).
void append_wav(const std::filesystem::path& path, const Audio& audio);

// Band-limited (windowed-sinc) conversion to another rate; rate must be 1000..768000 Hz.
[[nodiscard]] Audio resample(const Audio& audio, int rate);

enum class NoiseColour { white, pink };

// Levels in dBFS are RMS relative to 32767: a full-scale square wave is 0 dBFS, a full-scale
// sine -3 dBFS.
//
// Noise alone: `seconds` of noise whose RMS level is noise_db dBFS. The same seed gives the same
// samples every time: errand's own generator (splitmix64, shaped with additions and
// multiplications only), not the C library's rand() or <random>'s distributions, whose output
// the C++ standard leaves to each library.
[[nodiscard]] Audio make_noise(double seconds, double noise_db, std::uint64_t seed,
                               NoiseColour colour = NoiseColour::white,
                               int sample_rate = recognition_sample_rate);

// The audio with a white noise floor at noise_db dBFS (e.g. -45) mixed in, clipped to 16 bits.
// Reproducible for a seed.
[[nodiscard]] Audio add_noise(const Audio& audio, double noise_db, std::uint64_t seed);

// The same with pink (1/f) noise, which is closer to a room's hum than white noise.
[[nodiscard]] Audio add_noise(const Audio& audio, double noise_db, std::uint64_t seed,
                              NoiseColour colour);

// `seconds` of digital silence.
[[nodiscard]] Audio make_silence(double seconds, int sample_rate = recognition_sample_rate);

// RMS level in dBFS; -150 for digital silence or no samples (instead of minus infinity).
[[nodiscard]] double rms_dbfs(std::span<const std::int16_t> samples);

// The part of the audio that holds its sound, framed the same way however it was cut: from
// margin_seconds before its first loud 20 ms frame to margin_seconds after its last, cut where
// the audio has more around it and padded with digital silence where it has less. A frame is
// loud when it is 6 dB over the audio's quietest tenth of frames (its floor), or at most 6 dB
// under the loudest frame when the floor is closer to it than that (audio with no quiet part),
// and never more than 50 dB under the loudest. Digital silence, audio shorter than a frame, or a
// negative margin is returned as it is.
// start_seconds, when given, is set to where the framed audio starts in the given one (negative
// when silence was added before it), so that times heard in the one are times in the other.
[[nodiscard]] Audio frame_sound(const Audio& audio, double margin_seconds, double* start_seconds = nullptr);

// Where an audio's sound is, in samples: from its first loud 20 ms frame to the end of its last
// (loud as frame_sound says); none for digital silence or audio shorter than a frame. Found once,
// it frames the same audio several ways (frame_within).
struct SoundSpan {
  std::size_t begin = 0, end = 0;
};
[[nodiscard]] std::optional<SoundSpan> find_sound(const Audio& audio);

// frame_sound with the sound already found. `pad` false never adds silence: the audio is only
// cut, to margin_seconds around its sound where it has that much. Audio with no sound, or a
// negative margin, is returned as it is.
[[nodiscard]] Audio frame_within(const Audio& audio, const std::optional<SoundSpan>& sound,
                                 double margin_seconds, bool pad, double* start_seconds = nullptr);

// Appends `tail` to `head` (resampling tail to head's rate when they differ).
void append_audio(Audio& head, const Audio& tail);

}  // namespace errand::voice
