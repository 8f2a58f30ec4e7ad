// Audio basics: length, level, silence, concatenation and band-limited resampling.

#include "errand/voice/audio.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace errand::voice {

double Audio::seconds() const {
  if (sample_rate <= 0) return 0.0;
  return static_cast<double>(samples.size()) / sample_rate;
}

Audio make_silence(double seconds, int sample_rate) {
  if (sample_rate <= 0) throw std::invalid_argument("silence: sample rate must be positive");
  Audio audio;
  audio.sample_rate = sample_rate;
  if (seconds > 0) audio.samples.assign(static_cast<std::size_t>(std::llround(seconds * sample_rate)), 0);
  return audio;
}

double rms_dbfs(std::span<const std::int16_t> samples) {
  constexpr double silence_db = -150.0;
  if (samples.empty()) return silence_db;
  double sum = 0;
  for (const std::int16_t s : samples) sum += static_cast<double>(s) * s;
  const double rms = std::sqrt(sum / static_cast<double>(samples.size())) / 32767.0;
  if (rms <= 0) return silence_db;
  return std::max(silence_db, 20.0 * std::log10(rms));
}

std::optional<SoundSpan> find_sound(const Audio& audio) {
  if (audio.sample_rate <= 0) return std::nullopt;
  const auto frame = static_cast<std::size_t>(audio.sample_rate / 50);
  if (frame == 0 || audio.samples.size() < frame) return std::nullopt;
  std::vector<double> levels;
  for (std::size_t at = 0; at + frame <= audio.samples.size(); at += frame)
    levels.push_back(rms_dbfs(std::span(audio.samples).subspan(at, frame)));
  auto sorted = levels;
  std::sort(sorted.begin(), sorted.end());
  const double floor = sorted[sorted.size() / 10], loudest = sorted.back();
  if (loudest <= rms_dbfs({})) return std::nullopt;  // digital silence: nothing to frame
  // Audio with no quiet part (a tone, or a word cut tight) is sound throughout.
  const double loud = std::max(std::min(floor + 6.0, loudest - 6.0), loudest - 50.0);
  const auto first = std::find_if(levels.begin(), levels.end(), [&](double level) { return level >= loud; });
  const auto last = std::find_if(levels.rbegin(), levels.rend(), [&](double level) { return level >= loud; });
  return SoundSpan{static_cast<std::size_t>(first - levels.begin()) * frame,
                   static_cast<std::size_t>(levels.rend() - last) * frame};
}

Audio frame_within(const Audio& audio, const std::optional<SoundSpan>& sound, double margin_seconds, bool pad,
                   double* start_seconds) {
  if (start_seconds != nullptr) *start_seconds = 0.0;
  if (margin_seconds < 0 || !sound) return audio;
  const auto margin = static_cast<std::ptrdiff_t>(std::llround(margin_seconds * audio.sample_rate));
  const auto size = static_cast<std::ptrdiff_t>(audio.samples.size());
  // Sample positions, possibly beyond the audio on either side (that part is silence).
  auto begin = static_cast<std::ptrdiff_t>(sound->begin) - margin;
  auto end = static_cast<std::ptrdiff_t>(sound->end) + margin;
  if (!pad) {
    begin = std::max<std::ptrdiff_t>(begin, 0);
    end = std::min(end, size);
  }
  Audio framed;
  framed.sample_rate = audio.sample_rate;
  framed.samples.assign(static_cast<std::size_t>(end - begin), 0);
  const auto from = std::max<std::ptrdiff_t>(begin, 0), to = std::min(end, size);
  std::copy(audio.samples.begin() + from, audio.samples.begin() + to,
            framed.samples.begin() + (from - begin));
  if (start_seconds != nullptr) *start_seconds = static_cast<double>(begin) / audio.sample_rate;
  return framed;
}

Audio frame_sound(const Audio& audio, double margin_seconds, double* start_seconds) {
  return frame_within(audio, margin_seconds < 0 ? std::nullopt : find_sound(audio), margin_seconds, true,
                      start_seconds);
}

void append_audio(Audio& head, const Audio& tail) {
  if (tail.samples.empty()) return;
  if (head.samples.empty() && head.sample_rate != tail.sample_rate) head.sample_rate = tail.sample_rate;
  if (tail.sample_rate == head.sample_rate) {
    head.samples.insert(head.samples.end(), tail.samples.begin(), tail.samples.end());
    return;
  }
  const Audio converted = resample(tail, head.sample_rate);
  head.samples.insert(head.samples.end(), converted.samples.begin(), converted.samples.end());
}

namespace {

constexpr int min_rate = 1000;
constexpr int max_rate = 768000;
// Taps on each side of the centre, in units of the lower rate's sample period: enough for a
// sharp cut-off below the new Nyquist frequency, little enough to resample speech fast.
constexpr int half_taps = 24;
// Above this many phases the kernel is computed per output sample instead of tabulated.
constexpr long max_tabulated_phases = 4096;

double blackman(double x) {  // x in [-1, 1]
  const double t = (x + 1.0) / 2.0;
  return 0.42 - 0.5 * std::cos(2 * std::numbers::pi * t) + 0.08 * std::cos(4 * std::numbers::pi * t);
}

// The windowed-sinc low-pass kernel value at distance `d` input samples from the centre.
double kernel(double d, double cutoff, double reach) {
  if (std::abs(d) >= reach) return 0.0;
  const double x = d * cutoff;
  const double sinc = x == 0.0 ? 1.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
  return cutoff * sinc * blackman(d / reach);
}

}  // namespace

Audio resample(const Audio& audio, int rate) {
  if (rate < min_rate || rate > max_rate) {
    throw std::invalid_argument("resample: rate " + std::to_string(rate) + " Hz is outside 1000 to 768000 Hz");
  }
  if (audio.sample_rate < min_rate || audio.sample_rate > max_rate) {
    throw std::invalid_argument("resample: source rate " + std::to_string(audio.sample_rate) +
                                " Hz is outside 1000 to 768000 Hz");
  }
  if (audio.sample_rate == rate) return audio;

  // Output sample n sits at input position n * M / L; with L and M coprime there are only L
  // different fractional offsets (phases), so the kernel can be tabulated once per phase.
  const long g = std::gcd(static_cast<long>(audio.sample_rate), static_cast<long>(rate));
  const long up = rate / g;                // L
  const long down = audio.sample_rate / g;  // M
  // Cut off a little below the lower Nyquist frequency, in cycles per input sample.
  const double cutoff = 0.95 * std::min(1.0, static_cast<double>(rate) / audio.sample_rate);
  const double reach = half_taps / cutoff;  // kernel half-width in input samples
  const long span = static_cast<long>(std::ceil(reach));

  const auto in_count = static_cast<long>(audio.samples.size());
  const long out_count = static_cast<long>((static_cast<long double>(in_count) * up) / down);
  Audio out;
  out.sample_rate = rate;
  out.samples.resize(static_cast<std::size_t>(std::max(0L, out_count)));

  const long taps = 2 * span + 1;
  std::vector<double> table;
  const bool tabulated = up <= max_tabulated_phases;
  if (tabulated) {
    table.resize(static_cast<std::size_t>(up * taps));
    for (long phase = 0; phase < up; ++phase) {
      const double frac = static_cast<double>(phase) / up;
      for (long k = -span; k <= span; ++k) table[static_cast<std::size_t>(phase * taps + k + span)] = kernel(k - frac, cutoff, reach);
    }
  }

  for (long n = 0; n < out_count; ++n) {
    const long position = n * down;  // in units of 1/up input samples; fits: n*down < in*up*... < 2^63
    const long centre = position / up;
    const long phase = position % up;
    const double frac = static_cast<double>(phase) / up;
    double sum = 0;
    for (long k = -span; k <= span; ++k) {
      const long i = centre + k;
      if (i < 0 || i >= in_count) continue;
      const double weight = tabulated ? table[static_cast<std::size_t>(phase * taps + k + span)] : kernel(k - frac, cutoff, reach);
      sum += weight * audio.samples[static_cast<std::size_t>(i)];
    }
    out.samples[static_cast<std::size_t>(n)] = static_cast<std::int16_t>(std::clamp(std::round(sum), -32768.0, 32767.0));
  }
  return out;
}

}  // namespace errand::voice
