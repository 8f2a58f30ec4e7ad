// `errand run --speak-to FILE.wav` and `--speak` through the real executable: the robot's lines
// become speech in a WAV file (read back with read_wav), a machine without a sound card gets a
// clear error, and without the flags nothing changes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "errand/voice/audio.hpp"
#include "errand/voice/speaker.hpp"
#include "errand/voice/synthesizer.hpp"
#include "run_errand.hpp"

namespace {

namespace fs = std::filesystem;
using errand::testing::run_errand;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("errand_speak_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// Seconds of audio louder than -40 dBFS (speech, not the gaps between lines).
double loud_seconds(const errand::voice::Audio& audio) {
  const std::size_t frame = 320;
  std::size_t loud = 0;
  for (std::size_t at = 0; at + frame <= audio.samples.size(); at += frame) {
    if (errand::voice::rms_dbfs(std::span(audio.samples).subspan(at, frame)) > -40) ++loud;
  }
  return static_cast<double>(loud * frame) / audio.sample_rate;
}

TEST(ErrandSpeak, SpeakToWritesWhatTheRobotSays) {
  const fs::path wav = scratch("time.wav");
  auto result = run_errand({"run", "--speak-to", wav.string(), "Go to the kitchen and tell me the time"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  ASSERT_NE(result.out.find("robot says"), std::string::npos) << result.out;
  const auto audio = errand::voice::read_wav(wav);
  EXPECT_EQ(audio.sample_rate, 16000);
  EXPECT_GT(audio.seconds(), 1.0);
  EXPECT_GT(loud_seconds(audio), 0.5);
  fs::remove_all(wav.parent_path());
}

// The lines `errand run` printed as `robot says: "..."`, in order.
std::vector<std::string> said_lines(const std::string& out) {
  std::vector<std::string> lines;
  const std::string marker = "robot says: \"";
  for (auto at = out.find(marker); at != std::string::npos; at = out.find(marker, at + 1)) {
    const auto start = at + marker.size();
    lines.push_back(out.substr(start, out.find("\"\n", start) - start));
  }
  return lines;
}

TEST(ErrandSpeak, TheFileHoldsEveryLineTheRobotSaid) {
  const fs::path wav = scratch("greet.wav");
  auto result = run_errand({"run", "--speak-to", wav.string(), "Find a standing person in the bedroom and greet them"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const auto lines = said_lines(result.out);
  ASSERT_FALSE(lines.empty()) << result.out;
  // As long as each printed line spoken on its own, plus the gap after each.
  errand::voice::Synthesizer synthesizer;
  double expected = 0;
  for (const auto& line : lines) {
    expected += synthesizer.synthesize(line).seconds() + errand::voice::SpeakerSettings{}.gap_seconds;
  }
  EXPECT_NEAR(errand::voice::read_wav(wav).seconds(), expected, 0.05 * static_cast<double>(lines.size()));
  fs::remove_all(wav.parent_path());
}

TEST(ErrandSpeak, EveryLineIsInTheFileAndTheVoiceMatters) {
  const fs::path one = scratch("one.wav");
  const fs::path two = scratch("two.wav");
  const std::string command = "Go to the kitchen and tell me the time";
  auto short_run = run_errand({"run", "--speak-to", one.string(), command});
  auto slow_run = run_errand({"run", "--speak-to", two.string(), "--voice", "en-gb", "--speak-rate", "100", command});
  ASSERT_EQ(short_run.exit_code, 0) << short_run.err;
  ASSERT_EQ(slow_run.exit_code, 0) << slow_run.err;
  const double first_seconds = errand::voice::read_wav(one).seconds();
  EXPECT_GT(errand::voice::read_wav(two).seconds(), first_seconds * 1.3);
  // A second run starts the file afresh instead of growing it.
  auto again = run_errand({"run", "--speak-to", one.string(), command});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NEAR(errand::voice::read_wav(one).seconds(), first_seconds, 0.05);
  fs::remove_all(one.parent_path());
}

TEST(ErrandSpeak, TheQuestionAskedBackIsSpoken) {
  const fs::path wav = scratch("question.wav");
  auto result = run_errand({"run", "--speak-to", wav.string(), "frobnicate the wibble"});
  EXPECT_EQ(result.exit_code, 2) << result.out;
  EXPECT_GT(loud_seconds(errand::voice::read_wav(wav)), 0.3);
  fs::remove_all(wav.parent_path());
}

TEST(ErrandSpeak, NoSoundDeviceIsAClearError) {
  auto result = run_errand({"run", "--speak", "--sound-device", "errand_no_such_device", "tell me the time"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("no sound device for playback"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("errand_no_such_device"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("--speak-to"), std::string::npos) << result.err;
  EXPECT_EQ(result.out.find("Plan:"), std::string::npos);  // refused before anything ran
}

TEST(ErrandSpeak, AnUnknownVoiceIsRefusedBeforeTheRun) {
  const fs::path wav = scratch("voice.wav");
  auto result = run_errand({"run", "--speak-to", wav.string(), "--voice", "xx-nowhere", "tell me the time"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("xx-nowhere"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("en-us"), std::string::npos) << result.err;
  fs::remove_all(wav.parent_path());
}

TEST(ErrandSpeak, WithoutTheFlagsNothingIsWritten) {
  const fs::path dir = scratch("x").parent_path();
  auto result = run_errand({"run", "Go to the kitchen and tell me the time"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("robot says"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
