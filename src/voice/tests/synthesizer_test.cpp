#include "errand/voice/synthesizer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <thread>

namespace errand::voice {
namespace {

TEST(Synthesizer, SpeaksTextAt16kHz) {
  Synthesizer synthesizer;
  const Audio audio = synthesizer.synthesize("go to the kitchen and bring me the cup", {});
  EXPECT_EQ(audio.sample_rate, 16000);
  EXPECT_GT(audio.seconds(), 1.0);
  EXPECT_LT(audio.seconds(), 6.0);
  EXPECT_GT(rms_dbfs(audio.samples), -35);
}

// espeak-ng carries a little state from one message to the next (a few samples of difference),
// so repeated calls are compared by length and level, not sample by sample.
void expect_alike(const Audio& a, const Audio& b) {
  EXPECT_NEAR(a.seconds(), b.seconds(), 0.02);
  EXPECT_NEAR(rms_dbfs(a.samples), rms_dbfs(b.samples), 0.5);
}

TEST(Synthesizer, SlowerSpeechIsLongerAndRepeatsAlike) {
  Synthesizer synthesizer;
  const std::string text = "tell me the time";
  const Audio normal = synthesizer.synthesize(text, {"en-us", 175, 50});
  const Audio slow = synthesizer.synthesize(text, {"en-us", 100, 50});
  EXPECT_GT(slow.seconds(), normal.seconds() * 1.4);
  expect_alike(normal, synthesizer.synthesize(text, {"en-us", 175, 50}));
}

TEST(Synthesizer, BlankTextIsNoAudio) {
  Synthesizer synthesizer;
  EXPECT_TRUE(synthesizer.synthesize("  \n", {}).samples.empty());
}

TEST(Synthesizer, EnglishVoicesAllSpeak) {
  const auto voices = Synthesizer::english_voices();
  ASSERT_GE(voices.size(), 3u);
  EXPECT_NE(std::find(voices.begin(), voices.end(), "en-us"), voices.end());
  EXPECT_NE(std::find(voices.begin(), voices.end(), "en-gb"), voices.end());
  Synthesizer synthesizer;
  for (const auto& voice : voices) {
    EXPECT_GT(synthesizer.synthesize("hello", {voice, 175, 50}).seconds(), 0.2) << voice;
  }
  EXPECT_GT(synthesizer.synthesize("hello", {"en-gb+f3", 175, 50}).seconds(), 0.2);
  EXPECT_GT(synthesizer.synthesize("hello", {"gmw/en-US", 175, 50}).seconds(), 0.2);
}

TEST(Synthesizer, UnknownVoiceAndBadSettingsAreClearErrors) {
  Synthesizer synthesizer;
  try {
    (void)synthesizer.synthesize("hello", {"klingon-xx", 175, 50});
    FAIL() << "no error";
  } catch (const SpeechError& error) {
    EXPECT_NE(std::string(error.what()).find("klingon-xx"), std::string::npos);
    EXPECT_NE(std::string(error.what()).find("en-us"), std::string::npos);
  }
  EXPECT_THROW((void)synthesizer.synthesize("hello", {"en-us", 20, 50}), std::invalid_argument);
  EXPECT_THROW((void)synthesizer.synthesize("hello", {"en-us", 175, 101}), std::invalid_argument);
  EXPECT_THROW(synthesizer.check({"klingon-xx", 175, 50}), SpeechError);
  EXPECT_NO_THROW(synthesizer.check({"en-gb-x-rp", 175, 50}));
  // A failed call leaves the synthesizer usable.
  EXPECT_GT(synthesizer.synthesize("hello", {}).seconds(), 0.2);
}

TEST(Synthesizer, ThreadsAreSerialisedNotMixed) {
  Synthesizer synthesizer;
  const Audio alone = synthesizer.synthesize("bring the apple", {});
  std::vector<Audio> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) threads.emplace_back([&] { result = Synthesizer().synthesize("bring the apple", {}); });
  for (auto& thread : threads) thread.join();
  for (const auto& result : results) expect_alike(result, alone);
}

}  // namespace
}  // namespace errand::voice
