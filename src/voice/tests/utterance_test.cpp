#include "errand/voice/utterance_segmenter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "errand/voice/capture.hpp"
#include "errand/voice/synthesizer.hpp"

namespace errand::voice {
namespace {

// Where a synthesized clip really has speech: its first and last sample above -60 dBFS.
struct Span {
  double start = 0;
  double end = 0;
};

Span speech_span(const Audio& clip, double offset_seconds) {
  const auto loud = [](std::int16_t s) { return std::abs(static_cast<int>(s)) > 32; };
  const auto first = std::find_if(clip.samples.begin(), clip.samples.end(), loud);
  const auto last = std::find_if(clip.samples.rbegin(), clip.samples.rend(), loud);
  return {offset_seconds + static_cast<double>(first - clip.samples.begin()) / clip.sample_rate,
          offset_seconds + static_cast<double>(clip.samples.rend() - last) / clip.sample_rate};
}

// Commands separated by pauses, optionally in noise; remembers where each command's speech is.
struct Stream {
  Audio audio;
  std::vector<Span> speech;
};

Stream make_stream(const std::vector<std::string>& commands, double pause_seconds, double noise_db, std::uint64_t seed) {
  Synthesizer synthesizer;
  Stream stream;
  append_audio(stream.audio, make_silence(pause_seconds));
  for (const auto& command : commands) {
    const Audio clip = synthesizer.synthesize(command, {});
    stream.speech.push_back(speech_span(clip, stream.audio.seconds()));
    append_audio(stream.audio, clip);
    append_audio(stream.audio, make_silence(pause_seconds));
  }
  if (noise_db < 0) stream.audio = add_noise(stream.audio, noise_db, seed, NoiseColour::pink);
  return stream;
}

// Feeds the stream in uneven chunks, as a sound card would deliver it.
std::vector<Utterance> segment(const Audio& audio, UtteranceSegmenter& segmenter) {
  std::vector<Utterance> found;
  std::size_t at = 0;
  std::size_t chunk = 317;
  while (at < audio.samples.size()) {
    const std::size_t take = std::min(chunk, audio.samples.size() - at);
    for (auto& u : segmenter.feed(std::span(audio.samples).subspan(at, take))) found.push_back(std::move(u));
    at += take;
    chunk = chunk == 317 ? 512 : 317;
  }
  if (auto last = segmenter.flush()) found.push_back(std::move(*last));
  return found;
}

void expect_one_utterance_per_command(const Stream& stream, const std::vector<Utterance>& found) {
  ASSERT_EQ(found.size(), stream.speech.size());
  for (std::size_t i = 0; i < found.size(); ++i) {
    const auto& u = found[i];
    SCOPED_TRACE("command " + std::to_string(i));
    // Nothing clipped: every sample of the speech is inside the utterance...
    EXPECT_LE(u.start_seconds, stream.speech[i].start);
    EXPECT_GE(u.end_seconds, stream.speech[i].end);
    // ...and the utterance is that command alone, not its neighbours.
    if (i > 0) {
      EXPECT_GT(u.start_seconds, stream.speech[i - 1].end);
    }
    if (i + 1 < found.size()) {
      EXPECT_LT(u.end_seconds, stream.speech[i + 1].start);
    }
    EXPECT_FALSE(u.truncated);
    // The audio is the stream's own samples at the reported place.
    const auto offset = static_cast<std::size_t>(std::lround(u.start_seconds * 16000));
    ASSERT_LE(offset + u.audio.samples.size(), stream.audio.samples.size());
    EXPECT_TRUE(std::equal(u.audio.samples.begin(), u.audio.samples.end(), stream.audio.samples.begin() + offset));
  }
}

const std::vector<std::string> commands = {
    "go to the kitchen, take the cup and bring it to Jane",
    "tell me the time",
    "find a person in the bedroom and greet them",
};

TEST(UtteranceSegmenter, CutsCommandsSeparatedBySilence) {
  const Stream stream = make_stream(commands, 1.5, 0, 0);
  UtteranceSegmenter segmenter;
  expect_one_utterance_per_command(stream, segment(stream.audio, segmenter));
}

TEST(UtteranceSegmenter, CutsCommandsInPinkNoise) {
  const Stream stream = make_stream(commands, 1.5, -45, 3);
  UtteranceSegmenter segmenter;
  expect_one_utterance_per_command(stream, segment(stream.audio, segmenter));
  EXPECT_LT(segmenter.noise_floor_db(), -45);  // learnt from the pauses (above 150 Hz)
  EXPECT_GT(segmenter.noise_floor_db(), -53);
}

TEST(UtteranceSegmenter, CutsCommandsInLouderNoise) {
  const Stream stream = make_stream(commands, 1.5, -35, 4);
  UtteranceSegmenter segmenter;
  expect_one_utterance_per_command(stream, segment(stream.audio, segmenter));
}

TEST(UtteranceSegmenter, SilenceAndSteadyNoiseAreNoUtterance) {
  UtteranceSegmenter quiet;
  EXPECT_TRUE(segment(make_silence(5.0), quiet).empty());
  UtteranceSegmenter noisy;
  EXPECT_TRUE(segment(make_noise(5.0, -30, 9, NoiseColour::pink), noisy).empty());
  // The floor is measured above 150 Hz, where pink noise has less of its energy.
  EXPECT_LT(noisy.noise_floor_db(), -30);
  EXPECT_GT(noisy.noise_floor_db(), -38);
}

TEST(UtteranceSegmenter, AClickIsNotACommand) {
  Audio audio = make_noise(3.0, -50, 5);
  for (int i = 0; i < 480; ++i) audio.samples[24000 + i] = static_cast<std::int16_t>(i % 2 ? 20000 : -20000);  // 30 ms
  UtteranceSegmenter segmenter;
  EXPECT_TRUE(segment(audio, segmenter).empty());
}

TEST(UtteranceSegmenter, TheFloorFollowsARoomThatGetsLouder) {
  // Quiet room, then a fan starts (20 dB louder) for good, then a command is spoken over it.
  Synthesizer synthesizer;
  Audio audio = make_noise(2.0, -60, 1);
  append_audio(audio, make_noise(20.0, -40, 2));
  const double said_at = audio.seconds();
  const Audio command = synthesizer.synthesize("tell me the time", {});
  Audio loud_command = add_noise(command, -40, 3);
  append_audio(audio, loud_command);
  append_audio(audio, make_noise(2.0, -40, 4));
  SegmenterSettings settings;
  settings.max_utterance_seconds = 6.0;
  UtteranceSegmenter segmenter(settings);
  const auto found = segment(audio, segmenter);
  ASSERT_FALSE(found.empty());
  // The fan is cut off at the maximum length (once) and then learnt as the new floor...
  EXPECT_TRUE(found.front().truncated);
  EXPECT_NEAR(segmenter.noise_floor_db(), -40, 3);
  // ...so the command is found whole, on its own.
  const Span span = speech_span(command, said_at);
  const auto& last = found.back();
  EXPECT_FALSE(last.truncated);
  EXPECT_LE(last.start_seconds, span.start);
  EXPECT_GE(last.end_seconds, span.end);
  EXPECT_LT(last.audio.seconds(), command.seconds() + 1.5);
}

TEST(UtteranceSegmenter, LongSpeechIsCutAtTheMaximumLength) {
  Synthesizer synthesizer;
  Audio audio = make_silence(0.5);
  append_audio(audio, synthesizer.synthesize("go to the kitchen and take the cup and bring it to Jane and then go to the "
                                             "bedroom and find the sponge and put it on the bed and come back",
                                             {"en-us", 120, 50}));
  SegmenterSettings settings;
  settings.max_utterance_seconds = 3.0;
  UtteranceSegmenter segmenter(settings);
  const auto found = segment(audio, segmenter);
  ASSERT_GE(found.size(), 2u);
  EXPECT_TRUE(found.front().truncated);
  EXPECT_LE(found.front().audio.seconds(), 3.0 + 0.03);
  // Cut pieces follow each other without a gap: nothing is lost.
  EXPECT_NEAR(found[1].start_seconds, found[0].end_seconds, 0.001);
}

TEST(UtteranceSegmenter, FlushReturnsTheCommandInProgress) {
  Synthesizer synthesizer;
  Audio audio = make_silence(0.5);
  append_audio(audio, synthesizer.synthesize("bring me the apple", {}));
  UtteranceSegmenter segmenter;
  EXPECT_TRUE(segmenter.feed(audio.samples).empty());
  EXPECT_TRUE(segmenter.in_speech());
  const auto last = segmenter.flush();
  ASSERT_TRUE(last.has_value());
  EXPECT_NEAR(last->end_seconds, audio.seconds(), 1e-9);
  EXPECT_FALSE(segmenter.flush().has_value());
}

TEST(UtteranceListener, HandsOutOneCommandPerCallFromAChunkSource) {
  const Stream stream = make_stream(commands, 1.2, -45, 8);
  std::size_t at = 0;
  const auto read_chunk = [&] {  // 32 ms chunks, as CaptureDevice delivers them; empty at the end
    Audio chunk;
    const std::size_t take = std::min<std::size_t>(512, stream.audio.samples.size() - at);
    chunk.samples.assign(stream.audio.samples.begin() + static_cast<std::ptrdiff_t>(at),
                         stream.audio.samples.begin() + static_cast<std::ptrdiff_t>(at + take));
    at += take;
    return chunk;
  };
  UtteranceSegmenter segmenter;
  UtteranceListener listener(read_chunk, segmenter);
  std::vector<Utterance> found;
  while (auto utterance = listener.next()) found.push_back(std::move(*utterance));
  expect_one_utterance_per_command(stream, found);
  EXPECT_FALSE(listener.next().has_value());
  // Asked to stop, it returns at once without reading.
  UtteranceSegmenter other;
  UtteranceListener stopped(read_chunk, other);
  EXPECT_FALSE(stopped.next([] { return false; }).has_value());
}

TEST(UtteranceSegmenter, NonsenseSettingsAreRejected) {
  SegmenterSettings bad;
  bad.stop_margin_db = 20;
  EXPECT_THROW(UtteranceSegmenter{bad}, std::invalid_argument);
  bad = {};
  bad.max_utterance_seconds = 0.5;
  EXPECT_THROW(UtteranceSegmenter{bad}, std::invalid_argument);
  bad = {};
  bad.frame_seconds = 0;
  EXPECT_THROW(UtteranceSegmenter{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace errand::voice
