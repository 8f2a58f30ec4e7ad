// A reproducible noise floor. errand uses its own seeded generator rather than sox's synth
// effect: sox's "repeatable" mode fixes one global seed for the whole process (sox_globals), so a
// per-call seed would mean mutating library globals around every call, and its output is only
// reproducible for one libsox build. splitmix64 plus arithmetic-only shaping gives the same
// samples for a seed on every machine, and the level is set exactly by measuring the RMS.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "errand/common/random.hpp"
#include "errand/voice/audio.hpp"

namespace errand::voice {
namespace {

// Roughly Gaussian (Irwin-Hall sum of four uniforms, variance 1 after scaling) with additions
// and multiplications only, so no libm differences can change the samples.
double gaussian(Random& random) {
  const double sum = random.unit() + random.unit() + random.unit() + random.unit();
  return (sum - 2.0) * 1.7320508075688772;  // sqrt(12 / 4)
}

std::vector<double> white(std::size_t count, Random& random) {
  std::vector<double> values(count);
  for (double& v : values) v = gaussian(random);
  return values;
}

// Paul Kellet's refined pink filter (accurate to about 0.05 dB above 9 Hz at 44.1 kHz; at 16 kHz
// the slope is still -3 dB per octave over the speech band).
std::vector<double> pink(std::size_t count, Random& random) {
  std::vector<double> values(count);
  double b0 = 0, b1 = 0, b2 = 0, b3 = 0, b4 = 0, b5 = 0, b6 = 0;
  for (double& v : values) {
    const double w = gaussian(random);
    b0 = 0.99886 * b0 + w * 0.0555179;
    b1 = 0.99332 * b1 + w * 0.0750759;
    b2 = 0.96900 * b2 + w * 0.1538520;
    b3 = 0.86650 * b3 + w * 0.3104856;
    b4 = 0.55000 * b4 + w * 0.5329522;
    b5 = -0.7616 * b5 - w * 0.0168980;
    v = b0 + b1 + b2 + b3 + b4 + b5 + b6 + w * 0.5362;
    b6 = w * 0.115926;
  }
  return values;
}

// Noise samples scaled so their RMS is exactly `noise_db` dBFS.
std::vector<double> noise_samples(std::size_t count, double noise_db, std::uint64_t seed, NoiseColour colour) {
  if (!std::isfinite(noise_db) || noise_db > 0.0) {
    throw std::invalid_argument("noise: level " + std::to_string(noise_db) + " dBFS must be finite and at most 0");
  }
  Random random(seed);
  std::vector<double> values = colour == NoiseColour::pink ? pink(count, random) : white(count, random);
  double sum = 0;
  for (const double v : values) sum += v * v;
  if (values.empty() || sum <= 0) return values;
  const double scale = 32767.0 * std::pow(10.0, noise_db / 20.0) / std::sqrt(sum / values.size());
  for (double& v : values) v *= scale;
  return values;
}

std::int16_t clip(double value) { return static_cast<std::int16_t>(std::clamp(std::round(value), -32768.0, 32767.0)); }

}  // namespace

Audio make_noise(double seconds, double noise_db, std::uint64_t seed, NoiseColour colour, int sample_rate) {
  Audio audio = make_silence(seconds, sample_rate);
  const auto values = noise_samples(audio.samples.size(), noise_db, seed, colour);
  std::transform(values.begin(), values.end(), audio.samples.begin(), clip);
  return audio;
}

Audio add_noise(const Audio& audio, double noise_db, std::uint64_t seed, NoiseColour colour) {
  Audio noisy = audio;
  const auto values = noise_samples(audio.samples.size(), noise_db, seed, colour);
  for (std::size_t i = 0; i < values.size(); ++i) noisy.samples[i] = clip(audio.samples[i] + values[i]);
  return noisy;
}

Audio add_noise(const Audio& audio, double noise_db, std::uint64_t seed) {
  return add_noise(audio, noise_db, seed, NoiseColour::white);
}

}  // namespace errand::voice
