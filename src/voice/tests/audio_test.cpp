#include "errand/voice/audio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <span>
#include <string>

#include "errand/common/error.hpp"

namespace errand::voice {
namespace {

namespace fs = std::filesystem;

Audio sine(double hz, double seconds, int rate, double amplitude = 10000) {
  Audio audio;
  audio.sample_rate = rate;
  const auto count = static_cast<std::size_t>(seconds * rate);
  for (std::size_t i = 0; i < count; ++i) {
    audio.samples.push_back(static_cast<std::int16_t>(amplitude * std::sin(2 * std::numbers::pi * hz * i / rate)));
  }
  return audio;
}

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

void put16(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v & 0xFF);
  out += static_cast<char>((v >> 8) & 0xFF);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xFFFF);
  put16(out, v >> 16);
}

// A WAV with a hand-made fmt chunk and the given data bytes.
std::string custom_wav(std::uint16_t tag, std::uint16_t channels, std::uint32_t rate, std::uint16_t bits,
                       const std::string& data, const std::string& extra_chunks = "") {
  std::string fmt;
  put16(fmt, tag);
  put16(fmt, channels);
  put32(fmt, rate);
  put32(fmt, rate * channels * bits / 8);
  put16(fmt, static_cast<std::uint16_t>(channels * bits / 8));
  put16(fmt, bits);
  std::string body = "WAVEfmt ";
  put32(body, static_cast<std::uint32_t>(fmt.size()));
  body += fmt + extra_chunks + "data";
  put32(body, static_cast<std::uint32_t>(data.size()));
  body += data;
  std::string out = "RIFF";
  put32(out, static_cast<std::uint32_t>(body.size()));
  return out + body;
}

std::string error_of(const std::string& wav) {
  try {
    (void)parse_wav(bytes_of(wav), "test.wav");
  } catch (const LoadError& error) {
    return error.what();
  }
  return "";
}

class AudioFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("errand_audio_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(Audio, SecondsFollowsRateAndLength) {
  EXPECT_DOUBLE_EQ(sine(440, 0.5, 16000).seconds(), 0.5);
  EXPECT_DOUBLE_EQ(Audio{}.seconds(), 0.0);
  EXPECT_DOUBLE_EQ(make_silence(1.25, 8000).seconds(), 1.25);
}

TEST_F(AudioFiles, WriteThenReadGivesTheSameSamples) {
  const Audio original = sine(300, 0.3, 16000);
  write_wav(dir_ / "a.wav", original);
  const Audio back = read_wav(dir_ / "a.wav");
  EXPECT_EQ(back.sample_rate, 16000);
  EXPECT_EQ(back.samples, original.samples);
}

TEST_F(AudioFiles, OtherRatesAreResampledTo16kHz) {
  write_wav(dir_ / "b.wav", sine(440, 1.0, 22050));
  const Audio back = read_wav(dir_ / "b.wav");
  EXPECT_EQ(back.sample_rate, 16000);
  EXPECT_NEAR(back.seconds(), 1.0, 0.001);
  // Level is kept (-3 dB for a sine, relative to its amplitude's share of full scale).
  EXPECT_NEAR(rms_dbfs(back.samples), rms_dbfs(sine(440, 1.0, 16000).samples), 0.2);
}

TEST(Resample, RemovesWhatTheNewRateCannotHold) {
  // 7 kHz fits below 8 kHz (16 kHz Nyquist) but not below 4 kHz (8 kHz Nyquist).
  const Audio high = sine(7000, 1.0, 16000);
  const Audio down = resample(high, 8000);
  EXPECT_LT(rms_dbfs(std::span(down.samples).subspan(200, 7000)), rms_dbfs(high.samples) - 40);
  const Audio low = sine(1000, 1.0, 16000);
  const Audio kept = resample(low, 8000);
  EXPECT_NEAR(rms_dbfs(std::span(kept.samples).subspan(200, 7000)), rms_dbfs(low.samples), 0.2);
  EXPECT_THROW((void)resample(low, 10), std::invalid_argument);
}

TEST(Resample, UpsamplingKeepsTheTone) {
  const Audio low = sine(500, 1.0, 8000);
  const Audio up = resample(low, 44100);
  EXPECT_EQ(up.samples.size(), 44100u);
  EXPECT_NEAR(rms_dbfs(std::span(up.samples).subspan(1000, 40000)), rms_dbfs(low.samples), 0.2);
}

TEST(WavReader, ReadsStereo8BitAndFloatAndExtensible) {
  // Stereo 16-bit: left 1000, right 3000 -> mono 2000.
  std::string stereo;
  for (int i = 0; i < 100; ++i) {
    put16(stereo, 1000);
    put16(stereo, 3000);
  }
  Audio a = parse_wav_native_rate(bytes_of(custom_wav(1, 2, 16000, 16, stereo)), "s.wav");
  ASSERT_EQ(a.samples.size(), 100u);
  EXPECT_EQ(a.samples[5], 2000);

  // 8-bit unsigned: 128 is zero, 192 is +0.5.
  Audio b = parse_wav_native_rate(bytes_of(custom_wav(1, 1, 16000, 8, std::string(10, static_cast<char>(192)))), "b.wav");
  EXPECT_EQ(b.samples[0], 16384);

  // 32-bit float 0.25, and a NaN that must become 0 rather than garbage.
  std::string floats;
  const float quarter = 0.25f;
  const float nan = std::nanf("");
  floats.append(reinterpret_cast<const char*>(&quarter), 4);
  floats.append(reinterpret_cast<const char*>(&nan), 4);
  Audio c = parse_wav_native_rate(bytes_of(custom_wav(3, 1, 16000, 32, floats)), "f.wav");
  ASSERT_EQ(c.samples.size(), 2u);
  EXPECT_EQ(c.samples[0], 8192);
  EXPECT_EQ(c.samples[1], 0);

  // 24-bit PCM with a LIST chunk before the data, at 48 kHz.
  std::string list = "LIST";
  put32(list, 5);
  list += "abcde";
  list += '\0';  // pad byte of the odd-sized chunk
  std::string pcm24;
  for (int i = 0; i < 480; ++i) pcm24 += std::string("\x00\x00\x20", 3);  // 0x200000 = +0.25
  Audio d = parse_wav(bytes_of(custom_wav(1, 1, 48000, 24, pcm24, list)), "d.wav");
  EXPECT_EQ(d.sample_rate, 16000);
  EXPECT_EQ(d.samples.size(), 160u);
  EXPECT_NEAR(d.samples[80], 8192, 2);
}

TEST(WavReader, ReadsWaveFormatExtensible) {
  std::string fmt;
  put16(fmt, 0xFFFE);
  put16(fmt, 1);
  put32(fmt, 16000);
  put32(fmt, 32000);
  put16(fmt, 2);
  put16(fmt, 16);
  put16(fmt, 22);
  put16(fmt, 16);
  put32(fmt, 4);
  put16(fmt, 1);  // PCM sub-format
  fmt += std::string("\x00\x00\x00\x00\x10\x00\x80\x00\x00\xAA\x00\x38\x9B\x71", 14);
  std::string data;
  put16(data, 1234);
  std::string body = "WAVEfmt ";
  put32(body, static_cast<std::uint32_t>(fmt.size()));
  body += fmt + "data";
  put32(body, 2);
  body += data;
  std::string wav = "RIFF";
  put32(wav, static_cast<std::uint32_t>(body.size()));
  wav += body;
  const Audio audio = parse_wav(bytes_of(wav), "x.wav");
  ASSERT_EQ(audio.samples.size(), 1u);
  EXPECT_EQ(audio.samples[0], 1234);
}

TEST(WavReader, BadFilesSayWhatAndWhere) {
  const std::string good = encode_wav(sine(200, 0.01, 16000));
  EXPECT_NE(error_of("").find("file ends inside the RIFF header"), std::string::npos);
  EXPECT_NE(error_of("ID3\x03 not a wav at all").find("not a WAV file"), std::string::npos);
  EXPECT_NE(error_of(good.substr(0, 30)).find("fmt"), std::string::npos);
  const std::string truncated = error_of(good.substr(0, good.size() - 7));
  EXPECT_NE(truncated.find("test.wav"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("data chunk"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("truncated"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("byte offset 44"), std::string::npos) << truncated;
  EXPECT_NE(error_of(custom_wav(2, 1, 16000, 4, "abcd")).find("sample format 2"), std::string::npos);
  EXPECT_NE(error_of(custom_wav(1, 1, 16000, 12, "abc")).find("12-bit"), std::string::npos);
  EXPECT_NE(error_of(custom_wav(1, 0, 16000, 16, "ab")).find("0 channels"), std::string::npos);
  EXPECT_NE(error_of(custom_wav(1, 1, 5, 16, "ab")).find("sample rate 5 Hz"), std::string::npos);
  EXPECT_NE(error_of(custom_wav(1, 1, 16000, 16, "abc")).find("whole number"), std::string::npos);
  std::string no_data = good.substr(0, 36);
  no_data.replace(4, 4, std::string("\x1c\x00\x00\x00", 4));
  EXPECT_NE(error_of(no_data).find("no data chunk"), std::string::npos);
  std::string rifx = good;
  rifx.replace(0, 4, "RIFX");
  EXPECT_NE(error_of(rifx).find("big-endian"), std::string::npos);
}

TEST_F(AudioFiles, MissingFileIsALoadError) {
  EXPECT_THROW((void)read_wav(dir_ / "nope.wav"), LoadError);
}

TEST_F(AudioFiles, AppendKeepsEverythingInOrder) {
  const fs::path path = dir_ / "speech.wav";
  const Audio first = sine(200, 0.2, 16000);
  const Audio second = sine(400, 0.1, 16000);
  append_wav(path, first);
  append_wav(path, second);
  append_wav(path, resample(first, 22050));  // other rate: converted to the file's
  const Audio all = read_wav(path);
  ASSERT_NEAR(static_cast<double>(all.samples.size()), 16000 * 0.5, 2);
  EXPECT_TRUE(std::equal(first.samples.begin(), first.samples.end(), all.samples.begin()));
  EXPECT_TRUE(std::equal(second.samples.begin(), second.samples.end(), all.samples.begin() + 3200));
}

TEST_F(AudioFiles, AppendRefusesFilesItWouldHaveToRewriteInAnotherFormat) {
  const fs::path path = dir_ / "stereo.wav";
  std::string stereo;
  put32(stereo, 0);
  std::ofstream(path, std::ios::binary) << custom_wav(1, 2, 16000, 16, stereo);
  EXPECT_THROW(append_wav(path, sine(200, 0.1, 16000)), LoadError);
}

TEST(Noise, SameSeedSameNoiseAndTheLevelAsked) {
  const Audio a = make_noise(1.0, -40, 7);
  const Audio b = make_noise(1.0, -40, 7);
  const Audio c = make_noise(1.0, -40, 8);
  EXPECT_EQ(a.samples, b.samples);
  EXPECT_NE(a.samples, c.samples);
  EXPECT_NEAR(rms_dbfs(a.samples), -40, 0.05);
  const Audio pink = make_noise(1.0, -30, 7, NoiseColour::pink);
  EXPECT_NEAR(rms_dbfs(pink.samples), -30, 0.05);
  EXPECT_THROW((void)make_noise(1.0, 3, 1), std::invalid_argument);
}

TEST(Noise, PinkNoiseHasMoreLowThanHighFrequencies) {
  const Audio pink = make_noise(2.0, -30, 3, NoiseColour::pink);
  // A first difference is a high-pass filter: pink noise loses much more of its level than white.
  const auto high_pass_loss = [](const Audio& audio) {
    std::vector<std::int16_t> diff;
    for (std::size_t i = 1; i < audio.samples.size(); ++i) diff.push_back(static_cast<std::int16_t>((audio.samples[i] - audio.samples[i - 1]) / 2));
    return rms_dbfs(audio.samples) - rms_dbfs(diff);
  };
  EXPECT_GT(high_pass_loss(pink), high_pass_loss(make_noise(2.0, -30, 3)) + 6);
}

TEST(Noise, AddNoiseRaisesSilenceToTheFloorAndKeepsLength) {
  const Audio quiet = make_silence(0.5);
  const Audio noisy = add_noise(quiet, -45, 11);
  EXPECT_EQ(noisy.samples.size(), quiet.samples.size());
  EXPECT_NEAR(rms_dbfs(noisy.samples), -45, 0.1);
  EXPECT_EQ(noisy.samples, add_noise(quiet, -45, 11).samples);
}

// A recogniser hears every utterance framed alike: a tight synthesized command gets silence
// around it, a segmenter's utterance loses the room audio beyond the margin, and a soft onset
// within the margin is kept.
TEST(FrameSound, PadsTightSoundAndCutsLongRoomAudioToTheMargin) {
  const Audio tone = sine(440, 1.0, 16000);
  double start = 1.0;
  const Audio padded = frame_sound(tone, 0.15, &start);
  EXPECT_NEAR(padded.seconds(), 1.3, 0.021);
  EXPECT_NEAR(start, -0.15, 0.021);
  EXPECT_LT(rms_dbfs(std::span(padded.samples).first(2000)), -100) << "silence before the sound";
  EXPECT_GT(rms_dbfs(std::span(padded.samples).subspan(2400, 3200)), -20) << "the sound itself";

  // 2 s of a room's floor before the sound and 1 s after it: cut to 0.15 s each side.
  Audio room = add_noise(make_silence(2.0), -50, 3);
  append_audio(room, add_noise(tone, -50, 4));
  append_audio(room, add_noise(make_silence(1.0), -50, 5));
  const Audio cut = frame_sound(room, 0.15, &start);
  EXPECT_NEAR(cut.seconds(), 1.3, 0.041);
  EXPECT_NEAR(start, 1.85, 0.021);
  EXPECT_NEAR(rms_dbfs(std::span(cut.samples).first(2000)), -50, 1.0)
      << "the room's floor is kept, not silenced";

  // A soft onset 20 dB under the sound but over the floor is sound too.
  Audio soft = add_noise(make_silence(1.0), -60, 6);
  append_audio(soft, sine(3000, 0.1, 16000, 1000));
  append_audio(soft, tone);
  append_audio(soft, add_noise(make_silence(1.0), -60, 7));
  (void)frame_sound(soft, 0.15, &start);
  EXPECT_NEAR(start, 0.85, 0.021);
}

TEST(FrameSound, LeavesSilenceShortAudioAndANegativeMarginAsTheyAre) {
  const Audio hiss = add_noise(make_silence(1.0), -40, 9);
  double start = 5.0;
  EXPECT_EQ(frame_sound(make_silence(1.0), 0.15, &start).samples, make_silence(1.0).samples);
  EXPECT_EQ(start, 0.0);
  EXPECT_NEAR(frame_sound(hiss, 0.15).seconds(), 1.3, 0.021)
      << "audio with no quiet part is sound throughout";
  Audio room = add_noise(make_silence(2.0), -50, 3);
  append_audio(room, sine(440, 1.0, 16000));
  EXPECT_EQ(frame_sound(room, -1.0).samples, room.samples);
  EXPECT_TRUE(frame_sound(Audio{}, 0.15).samples.empty());
  EXPECT_EQ(frame_sound(sine(440, 0.01, 16000), 0.15).samples.size(), 160u) << "shorter than a frame";
}

}  // namespace
}  // namespace errand::voice
