#include "errand/voice/speaker.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "errand/voice/capture.hpp"

namespace errand::voice {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("errand_speaker_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(Speaker, LinesAreAppendedToTheFileInOrder) {
  const fs::path file = scratch("lines.wav");
  Speaker speaker;
  speaker.append_to(file);
  EXPECT_TRUE(speaker.has_outputs());
  EXPECT_TRUE(read_wav(file).samples.empty());  // fresh file exists before anything is said
  const Audio first = speaker.say("Hello, I am the robot.");
  const Audio second = speaker.say("It is twelve o'clock.");
  EXPECT_TRUE(speaker.say("   ").samples.empty());
  const Audio all = read_wav(file);
  const double gap = SpeakerSettings{}.gap_seconds;
  EXPECT_NEAR(all.seconds(), first.seconds() + second.seconds() + 2 * gap, 0.01);
  EXPECT_TRUE(std::equal(first.samples.begin(), first.samples.end(), all.samples.begin()));
  const auto second_at = all.samples.begin() + static_cast<std::ptrdiff_t>(first.samples.size() + gap * 16000);
  EXPECT_TRUE(std::equal(second.samples.begin(), second.samples.end(), second_at));
  fs::remove_all(file.parent_path());
}

TEST(Speaker, AppendingToAnExistingFileKeepsWhatWasThere) {
  const fs::path file = scratch("keep.wav");
  const Audio before = make_noise(0.5, -40, 1);
  write_wav(file, before);
  Speaker speaker;
  speaker.append_to(file, /*start_fresh=*/false);
  const Audio said = speaker.say("Done.");
  const Audio all = read_wav(file);
  EXPECT_TRUE(std::equal(before.samples.begin(), before.samples.end(), all.samples.begin()));
  EXPECT_GT(all.seconds(), before.seconds() + said.seconds());
  fs::remove_all(file.parent_path());
}

TEST(Speaker, VoiceSettingsAreUsed) {
  Speaker slow(SpeakerSettings{{"en-gb", 100, 40}});
  Speaker fast(SpeakerSettings{{"en-gb", 300, 40}});
  EXPECT_GT(slow.say("bring me the cup").seconds(), fast.say("bring me the cup").seconds() * 1.5);
}

TEST(SoundDevice, AMissingDeviceIsAClearError) {
  try {
    SoundDevice device("errand_no_such_device");
    FAIL() << "opened a device that does not exist";
  } catch (const AudioDeviceError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.device(), "errand_no_such_device");
    EXPECT_NE(message.find("no sound device for playback"), std::string::npos) << message;
    EXPECT_NE(message.find("errand_no_such_device"), std::string::npos) << message;
    EXPECT_NE(message.find("--speak-to"), std::string::npos) << message;
  }
  Speaker speaker;
  EXPECT_THROW(speaker.play_on("errand_no_such_device"), AudioDeviceError);
  EXPECT_FALSE(speaker.has_outputs());
}

TEST(CaptureDevice, AMissingDeviceIsAClearError) {
  CaptureSettings settings;
  settings.device = "errand_no_such_device";
  try {
    CaptureDevice device(settings);
    FAIL() << "opened a device that does not exist";
  } catch (const AudioDeviceError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("no sound device for capture"), std::string::npos) << message;
    EXPECT_NE(message.find("errand_no_such_device"), std::string::npos) << message;
  }
}

TEST(SoundDevice, TheDefaultDeviceEitherPlaysOrSaysWhyNot) {
  // Machines without a sound card (CI, this build server) must get the error, never a crash;
  // machines with one play a short beep-free silence.
  try {
    SoundDevice device;
    device.play(make_silence(0.05));
  } catch (const AudioDeviceError& error) {
    EXPECT_NE(std::string(error.what()).find(error.device()), std::string::npos);
  }
}

TEST(SoundDevice, TheDeviceCanBeChosenThroughTheEnvironment) {
  ::setenv("ERRAND_SOUND_DEVICE", "errand_env_device", 1);
  EXPECT_EQ(default_sound_device(), "errand_env_device");
  ::unsetenv("ERRAND_SOUND_DEVICE");
  EXPECT_EQ(default_sound_device(), "default");
}

}  // namespace
}  // namespace errand::voice
