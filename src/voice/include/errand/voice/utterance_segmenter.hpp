#pragma once
// Voice activity detection for a live microphone: audio goes in chunk by chunk, one utterance per
// spoken command comes out, with enough audio before (pre-roll) and after (hang-over) the speech
// that no word is clipped. See docs/speech.md for how it decides and how to tune it.

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "errand/voice/audio.hpp"

namespace errand::voice {

struct SegmenterSettings {
  int sample_rate = recognition_sample_rate;
  double frame_seconds = 0.02;            // energy is measured per frame of this length
  double pre_roll_seconds = 0.3;          // audio kept before the detected start
  double hang_over_seconds = 0.7;         // quiet this long (after speech) ends an utterance
  double min_start_seconds = 0.06;        // this much loud audio in a row starts an utterance
  double min_speech_seconds = 0.15;       // utterances with less loud audio are dropped (clicks)
  double max_utterance_seconds = 15.0;    // longer ones are cut here (and marked truncated)
  double calibration_seconds = 0.3;       // the first audio only measures the noise floor
  double noise_window_seconds = 2.0;      // the floor is the mean level of the quiet frames of this window
  double start_margin_db = 10.0;          // a frame this far above the floor is speech...
  double stop_margin_db = 6.0;            // ...and speech goes on while frames stay this far above
  double min_floor_db = -60.0;            // the floor never goes below this (digital silence)
  double high_pass_hz = 150.0;            // energy is measured above this: hum and rumble are not speech
};

struct Utterance {
  Audio audio;                  // pre-roll + speech + hang-over
  double start_seconds = 0.0;   // where audio begins, in seconds since the segmenter started
  double end_seconds = 0.0;
  bool truncated = false;       // cut at max_utterance_seconds while speech went on
};

class UtteranceSegmenter {
 public:
  // Throws std::invalid_argument for settings that make no sense (non-positive lengths, a stop
  // margin above the start margin, ...).
  explicit UtteranceSegmenter(SegmenterSettings settings = {});

  // Feeds samples (any chunk size, at settings.sample_rate); returns the utterances completed by
  // them, in order.
  std::vector<Utterance> feed(std::span<const std::int16_t> samples);
  // End of the stream: the utterance in progress, if it holds enough speech.
  std::optional<Utterance> flush();

  [[nodiscard]] double noise_floor_db() const { return floor_db_; }
  [[nodiscard]] bool in_speech() const { return in_speech_; }
  [[nodiscard]] const SegmenterSettings& settings() const { return settings_; }

 private:
  void process_frame(std::span<const std::int16_t> frame, std::vector<Utterance>& done);
  double frame_energy_db(std::span<const std::int16_t> frame);
  void track_floor(double energy_db);
  void start_utterance();
  void finish_utterance(std::vector<Utterance>& done, bool truncated);

  SegmenterSettings settings_;
  std::size_t frame_size_;
  std::size_t pre_roll_samples_;
  std::size_t hang_over_frames_;
  std::size_t min_start_frames_;
  std::size_t min_speech_frames_;
  std::size_t max_samples_;
  std::size_t calibration_frames_;
  std::size_t noise_window_frames_;

  std::vector<std::int16_t> partial_;     // samples of a frame not yet complete
  std::deque<std::int16_t> recent_;       // idle: pre-roll plus the loud run so far
  std::uint64_t frames_seen_ = 0;
  std::uint64_t samples_seen_ = 0;        // in whole frames
  // Mean-square levels of the quiet frames of the window, newest last.
  std::deque<double> floor_window_;
  double high_pass_coefficient_ = 0.0;
  double high_pass_last_in_ = 0.0;
  double high_pass_last_out_ = 0.0;
  double floor_db_;
  std::size_t loud_run_ = 0;

  bool in_speech_ = false;
  std::vector<std::int16_t> current_;
  std::uint64_t current_start_ = 0;       // sample index where current_ begins
  std::size_t quiet_frames_ = 0;
  std::size_t loud_frames_ = 0;
  double quietest_in_utterance_db_ = 0.0;
};

}  // namespace errand::voice
