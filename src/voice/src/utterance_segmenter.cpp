// Energy-based voice activity detection with an adaptive noise floor and hysteresis.
//
// Each frame's RMS level above high_pass_hz (room hum and rumble carry most of a noise floor's
// energy and its slow swings, little of speech's) is compared with the noise floor: the mean
// level of the frames heard while nobody spoke during the last noise_window_seconds, so the floor
// follows a room that gets quieter or louder within one window. min_start_seconds of frames
// start_margin_db above the floor start an utterance, which then reaches back pre_roll_seconds so
// a soft first consonant is kept; it ends after hang_over_seconds of frames under
// floor + stop_margin_db, which span the pauses between words, and those quiet frames stay in it
// so a fading last syllable is kept too.

#include "errand/voice/utterance_segmenter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace errand::voice {
namespace {

std::size_t frames_for(double seconds, double frame_seconds) {
  return static_cast<std::size_t>(std::max(1.0, std::ceil(seconds / frame_seconds - 1e-9)));
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("utterance segmenter: " + what);
}

}  // namespace

UtteranceSegmenter::UtteranceSegmenter(SegmenterSettings settings) : settings_(settings) {
  const auto& s = settings_;
  require(s.sample_rate >= 1000 && s.sample_rate <= 768000, "sample rate must be 1000 to 768000 Hz");
  require(s.frame_seconds > 0 && s.frame_seconds <= 0.1, "frame_seconds must be in (0, 0.1]");
  require(s.pre_roll_seconds >= 0, "pre_roll_seconds must not be negative");
  require(s.hang_over_seconds > 0, "hang_over_seconds must be positive");
  require(s.min_start_seconds > 0, "min_start_seconds must be positive");
  require(s.min_speech_seconds >= 0, "min_speech_seconds must not be negative");
  require(s.max_utterance_seconds > s.pre_roll_seconds + s.hang_over_seconds,
          "max_utterance_seconds must be longer than pre-roll plus hang-over");
  require(s.calibration_seconds >= 0, "calibration_seconds must not be negative");
  require(s.noise_window_seconds > 0, "noise_window_seconds must be positive");
  require(s.start_margin_db > 0 && s.stop_margin_db > 0 && s.stop_margin_db <= s.start_margin_db,
          "margins must be positive, the stop margin at most the start margin");
  require(std::isfinite(s.min_floor_db) && s.min_floor_db <= 0, "min_floor_db must be at most 0 dBFS");
  require(s.high_pass_hz >= 0 && s.high_pass_hz < s.sample_rate / 4.0, "high_pass_hz must be in [0, sample rate / 4)");

  frame_size_ = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(s.frame_seconds * s.sample_rate)));
  const double frame_seconds = static_cast<double>(frame_size_) / s.sample_rate;
  pre_roll_samples_ = static_cast<std::size_t>(std::lround(s.pre_roll_seconds * s.sample_rate));
  hang_over_frames_ = frames_for(s.hang_over_seconds, frame_seconds);
  min_start_frames_ = frames_for(s.min_start_seconds, frame_seconds);
  min_speech_frames_ = s.min_speech_seconds <= 0 ? 0 : frames_for(s.min_speech_seconds, frame_seconds);
  max_samples_ = static_cast<std::size_t>(std::lround(s.max_utterance_seconds * s.sample_rate));
  calibration_frames_ = s.calibration_seconds <= 0 ? 0 : frames_for(s.calibration_seconds, frame_seconds);
  noise_window_frames_ = frames_for(s.noise_window_seconds, frame_seconds);
  floor_db_ = s.min_floor_db;
  high_pass_coefficient_ = std::exp(-2.0 * 3.14159265358979323846 * std::max(0.0, s.high_pass_hz) / s.sample_rate);
  partial_.reserve(frame_size_);
}

std::vector<Utterance> UtteranceSegmenter::feed(std::span<const std::int16_t> samples) {
  std::vector<Utterance> done;
  while (!samples.empty()) {
    const std::size_t take = std::min(frame_size_ - partial_.size(), samples.size());
    partial_.insert(partial_.end(), samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(take));
    samples = samples.subspan(take);
    if (partial_.size() == frame_size_) {
      process_frame(partial_, done);
      partial_.clear();
    }
  }
  return done;
}

std::optional<Utterance> UtteranceSegmenter::flush() {
  if (!in_speech_) return std::nullopt;
  current_.insert(current_.end(), partial_.begin(), partial_.end());
  partial_.clear();
  std::vector<Utterance> done;
  finish_utterance(done, false);
  if (done.empty()) return std::nullopt;
  return std::move(done.front());
}

double UtteranceSegmenter::frame_energy_db(std::span<const std::int16_t> frame) {
  // First-order high-pass y[n] = a (y[n-1] + x[n] - x[n-1]), carried across frames.
  double sum = 0;
  for (const std::int16_t sample : frame) {
    const double out = high_pass_coefficient_ * (high_pass_last_out_ + sample - high_pass_last_in_);
    high_pass_last_in_ = sample;
    high_pass_last_out_ = out;
    sum += out * out;
  }
  const double mean_square = sum / static_cast<double>(frame.size());
  return mean_square <= 0 ? -150.0 : 10.0 * std::log10(mean_square / (32767.0 * 32767.0));
}

void UtteranceSegmenter::track_floor(double energy_db) {
  floor_window_.push_back(std::pow(10.0, energy_db / 10.0));
  while (floor_window_.size() > noise_window_frames_) floor_window_.pop_front();
  double sum = 0;  // re-added each time: a running sum would drift over hours of listening
  for (const double power : floor_window_) sum += power;
  const double mean_db = 10.0 * std::log10(std::max(1e-15, sum / static_cast<double>(floor_window_.size())));
  floor_db_ = std::max(settings_.min_floor_db, mean_db);
}

void UtteranceSegmenter::process_frame(std::span<const std::int16_t> frame, std::vector<Utterance>& done) {
  const double energy = frame_energy_db(frame);
  if (!in_speech_) {
    recent_.insert(recent_.end(), frame.begin(), frame.end());
    const bool calibrating = frames_seen_ < calibration_frames_;
    // Frames of a loud run are not noise; leaving them out keeps a long word from lifting the floor.
    if (calibrating || energy <= floor_db_ + settings_.start_margin_db) track_floor(energy);
    loud_run_ = (!calibrating && energy > floor_db_ + settings_.start_margin_db) ? loud_run_ + 1 : 0;
    const std::size_t keep = pre_roll_samples_ + loud_run_ * frame_size_;
    while (recent_.size() > keep) recent_.pop_front();
    ++frames_seen_;
    samples_seen_ += frame.size();
    if (loud_run_ >= min_start_frames_) start_utterance();
    return;
  }
  current_.insert(current_.end(), frame.begin(), frame.end());
  quietest_in_utterance_db_ = std::min(quietest_in_utterance_db_, energy);
  if (energy > floor_db_ + settings_.stop_margin_db) {
    quiet_frames_ = 0;
    ++loud_frames_;
  } else {
    ++quiet_frames_;
  }
  ++frames_seen_;
  samples_seen_ += frame.size();
  if (quiet_frames_ >= hang_over_frames_) {
    finish_utterance(done, false);
  } else if (current_.size() >= max_samples_) {
    finish_utterance(done, true);
  }
}

void UtteranceSegmenter::start_utterance() {
  in_speech_ = true;
  current_.assign(recent_.begin(), recent_.end());
  current_start_ = samples_seen_ - current_.size();
  recent_.clear();
  quiet_frames_ = 0;
  loud_frames_ = loud_run_;
  quietest_in_utterance_db_ = 0.0;
  loud_run_ = 0;
}

void UtteranceSegmenter::finish_utterance(std::vector<Utterance>& done, bool truncated) {
  in_speech_ = false;
  if (truncated) {
    // Loud for max_utterance_seconds on end: more likely the room got louder (a fan, a tap) than
    // someone talking without a pause. Re-learn the floor from the quietest part of it, so the
    // segmenter does not stay stuck in "speech".
    floor_window_.clear();
    track_floor(quietest_in_utterance_db_);
  }
  if (loud_frames_ >= min_speech_frames_ && !current_.empty()) {
    Utterance utterance;
    utterance.audio.sample_rate = settings_.sample_rate;
    utterance.audio.samples = std::move(current_);
    utterance.start_seconds = static_cast<double>(current_start_) / settings_.sample_rate;
    utterance.end_seconds = utterance.start_seconds + utterance.audio.seconds();
    utterance.truncated = truncated;
    done.push_back(std::move(utterance));
  }
  current_.clear();
  quiet_frames_ = 0;
  loud_frames_ = 0;
}

}  // namespace errand::voice
