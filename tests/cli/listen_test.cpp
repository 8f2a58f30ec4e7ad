// `errand listen` and `errand eval listen` through the real executable, with audio made in the
// test by espeak-ng (never recordings): a spoken command gives its frames, silence a question
// back, a file that is no WAV a clear error.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "errand/voice/audio.hpp"
#include "run_errand.hpp"

namespace {

namespace fs = std::filesystem;
using errand::testing::run_errand;
using errand::testing::shell_quote;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("errand_listen_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

class ErrandListen : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // The grammar's generated files go to a folder of this test, not the user's cache.
    ::setenv("ERRAND_CACHE_DIR", scratch("cache").c_str(), 1);
  }
  static void TearDownTestSuite() { fs::remove_all(scratch("").parent_path()); }

  // espeak-ng's command-line program writes the test audio (22 kHz; errand resamples it).
  static fs::path spoken(const std::string& name, const std::string& text) {
    auto wav = scratch(name);
    std::string command = "espeak-ng -v en-us -w " + shell_quote(wav.string()) + " " + shell_quote(text) + " 2>/dev/null";
    if (std::system(command.c_str()) != 0 || !fs::exists(wav)) return {};
    return wav;
  }

  // A 16 kHz mono 16-bit WAV of digital silence.
  static fs::path silence(const std::string& name, double seconds) {
    auto wav = scratch(name);
    std::uint32_t samples = static_cast<std::uint32_t>(seconds * 16000);
    std::uint32_t data_bytes = samples * 2;
    std::ofstream out(wav, std::ios::binary);
    auto u32 = [&](std::uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    auto u16 = [&](std::uint16_t v) { out.write(reinterpret_cast<const char*>(&v), 2); };
    out.write("RIFF", 4);
    u32(36 + data_bytes);
    out.write("WAVEfmt ", 8);
    u32(16);
    u16(1);
    u16(1);
    u32(16000);
    u32(32000);
    u16(2);
    u16(16);
    out.write("data", 4);
    u32(data_bytes);
    std::string zeros(data_bytes, '\0');
    out.write(zeros.data(), static_cast<std::streamsize>(zeros.size()));
    return wav;
  }
};

TEST_F(ErrandListen, ASpokenCommandPrintsWhatWasHeardAndItsFrames) {
  auto wav = spoken("bring.wav", "Bring me a peach from the dinner table");
  if (wav.empty()) GTEST_SKIP() << "espeak-ng's program is not installed";
  auto text = run_errand({"listen", wav.string()});
  ASSERT_EQ(text.exit_code, 0) << text.out << text.err;
  EXPECT_NE(text.out.find("heard: bring("), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("grab object=peach from=dinner table"), std::string::npos) << text.out;

  auto json = run_errand({"listen", "--json", wav.string()});
  ASSERT_EQ(json.exit_code, 0) << json.out << json.err;
  auto record = nlohmann::json::parse(json.out);
  EXPECT_EQ(record["heard"].get<std::string>().rfind("bring me", 0), 0u) << record["heard"];
  EXPECT_EQ(record["heard_by"], "shapes");
  EXPECT_GT(record["shapes_misfit"].get<double>(), 0.0);
  ASSERT_GE(record["words"].size(), 7u);
  EXPECT_TRUE(record["words"][0].contains("confidence"));
  EXPECT_EQ(record["ask_back"]["reason"], "none");
  EXPECT_EQ(record["steps"][0]["task"], "grab");
  EXPECT_EQ(record["steps"][1]["task"], "deliver");
}

TEST_F(ErrandListen, SilenceAsksToRepeat) {
  auto wav = silence("silence.wav", 1.5);
  auto result = run_errand({"listen", "--json", wav.string()});
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  auto record = nlohmann::json::parse(result.out);
  EXPECT_EQ(record["heard"], "");
  EXPECT_EQ(record["ask_back"]["reason"], "nothing_heard");
  EXPECT_EQ(record["ask_back"]["question"], "Please repeat the command.");
  EXPECT_TRUE(record["steps"].empty());
}

TEST_F(ErrandListen, AFileThatIsNoWavIsAClearError) {
  auto bad = scratch("bad.wav");
  std::ofstream(bad) << "this is not a RIFF file";
  auto result = run_errand({"listen", bad.string()});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("bad.wav"), std::string::npos) << result.err;

  auto missing = run_errand({"listen", scratch("missing.wav").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("missing.wav"), std::string::npos) << missing.err;
}

TEST_F(ErrandListen, JsonLinesNameTheirWavFilesRelativeToTheirFolder) {
  auto wav = spoken("go.wav", "Go to the kitchen then meet Jane and follow them");
  if (wav.empty()) GTEST_SKIP() << "espeak-ng's program is not installed";
  auto in = scratch("in.jsonl");
  auto out = scratch("out.jsonl");
  std::ofstream(in) << R"({"id": "a", "wav": "go.wav"})" << "\n"
                    << R"({"id": "b", "wav": "nowhere.wav"})" << "\n"
                    << "not json\n";
  // A line that is no JSON object is refused before any is heard.
  auto refused = run_errand({"listen", "--jsonl", in.string(), out.string()});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("in.jsonl:3:2: not valid JSON"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ofstream(in) << R"({"id": "a", "wav": "go.wav"})" << "\n"
                    << R"({"id": "b", "wav": "nowhere.wav"})" << "\n";
  // A sound line whose recording cannot be read says so in its result, and the rest go on.
  auto result = run_errand({"listen", "--jsonl", in.string(), out.string()});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  std::ifstream lines(out);
  std::string line;
  std::vector<nlohmann::json> records;
  while (std::getline(lines, line)) records.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0]["id"], "a");
  EXPECT_EQ(records[0]["steps"][0]["task"], "navigate");
  EXPECT_EQ(records[1]["ok"], false);
  EXPECT_NE(records[1]["error"].get<std::string>().find("in.jsonl:2: "), std::string::npos) << records[1].dump();
  EXPECT_NE(records[1]["error"].get<std::string>().find("nowhere.wav"), std::string::npos);
}

TEST_F(ErrandListen, WithoutAFileOrDeviceItSaysSo) {
  // With a capture device errand would wait for someone to speak.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator("/dev/snd", error))
    if (entry.path().filename().string().starts_with("pcmC") && entry.path().filename().string().ends_with("c"))
      GTEST_SKIP() << "this machine has a capture device";
  auto result = run_errand({"listen"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("capture device"), std::string::npos) << result.err;
}

// The device path with no sound card: ALSA's `file` plugin over its `null` device is a capture
// device whose samples come from a raw file (and silence after it), so `errand listen` without a
// WAV opens the capture device, cuts the utterance with voice activity detection and recognises
// it, as on a robot. ALSA_CONFIG_PATH points ALSA at a configuration of the test's own, which
// needs no kernel module.
TEST_F(ErrandListen, ListensOnACaptureDeviceBackedByAFile) {
  auto wav = spoken("device.wav", "Go to the kitchen");
  if (wav.empty()) GTEST_SKIP() << "espeak-ng's program is not installed";
  if (!fs::exists("/usr/share/alsa/alsa.conf")) GTEST_SKIP() << "ALSA's configuration is not installed";
  // The raw samples at 16 kHz (errand's WAV reader resamples espeak-ng's 22 kHz) after a second
  // of silence, as a microphone hears the room before someone speaks (the voice activity
  // detection measures the noise floor first); the null device gives silence after the file.
  auto raw = scratch("device.raw");
  auto audio = errand::voice::read_wav(wav);
  std::vector<std::int16_t> samples(16000, 0);
  samples.insert(samples.end(), audio.samples.begin(), audio.samples.end());
  std::ofstream(raw, std::ios::binary)
      .write(reinterpret_cast<const char*>(samples.data()), static_cast<std::streamsize>(samples.size() * 2));
  auto config = scratch("asound.conf");
  std::ofstream(config) << "</usr/share/alsa/alsa.conf>\n"
                        << "pcm.errand_test_capture {\n  type file\n  slave.pcm \"null\"\n  file \"/dev/null\"\n"
                        << "  infile \"" << raw.string() << "\"\n  format \"raw\"\n}\n";
  ::setenv("ALSA_CONFIG_PATH", config.c_str(), 1);
  ::setenv("ERRAND_SOUND_DEVICE", "errand_test_capture", 1);
  auto result = run_errand({"listen", "--json"});
  ::unsetenv("ALSA_CONFIG_PATH");
  ::unsetenv("ERRAND_SOUND_DEVICE");
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  auto record = nlohmann::json::parse(result.out);
  EXPECT_EQ(record["steps"][0]["task"], "navigate") << result.out;
  EXPECT_EQ(record["steps"][0]["to"], "kitchen") << result.out;
  EXPECT_NE(result.err.find("errand_test_capture"), std::string::npos) << result.err;
}

// ... and a capture device that cannot be opened (its file is missing) is a clear error naming
// the device, exit 1, never a crash or a wait.
TEST_F(ErrandListen, ACaptureDeviceThatCannotOpenIsAClearError) {
  if (!fs::exists("/usr/share/alsa/alsa.conf")) GTEST_SKIP() << "ALSA's configuration is not installed";
  auto config = scratch("asound_bad.conf");
  std::ofstream(config) << "</usr/share/alsa/alsa.conf>\n"
                        << "pcm.errand_test_missing {\n  type file\n  slave.pcm \"null\"\n  file \"/dev/null\"\n"
                        << "  infile \"" << scratch("no_such.raw").string() << "\"\n  format \"raw\"\n}\n";
  ::setenv("ALSA_CONFIG_PATH", config.c_str(), 1);
  ::setenv("ERRAND_SOUND_DEVICE", "errand_test_missing", 1);
  auto result = run_errand({"listen", "--json"});
  ::unsetenv("ALSA_CONFIG_PATH");
  ::unsetenv("ERRAND_SOUND_DEVICE");
  EXPECT_EQ(result.exit_code, 1) << result.out << result.err;
  EXPECT_NE(result.err.find("errand_test_missing"), std::string::npos) << result.err;
}

TEST_F(ErrandListen, EvalListenReportsAccuracyAndRealTimeFactorPerVoice) {
  auto corpus = scratch("corpus.jsonl");
  std::ofstream(corpus)
      << R"({"id": "c1", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "kitchen"}]})" << "\n"
      << R"({"id": "c2", "text": "Follow Jane from the sofa to the kitchen", "expected": [{"task": "follow", "person": {"name": "jane"}, "from": "sofa", "to": "kitchen"}]})"
      << "\n";
  auto result = run_errand({"eval", "listen", "--corpus", corpus.string(), "--voice", "en-us", "--noise", "-50", "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  auto report = nlohmann::json::parse(result.out);
  const auto& voice = report["voices"]["en-us"];
  EXPECT_EQ(voice["commands"], 2);
  EXPECT_GE(voice["frame_accuracy"].get<double>(), 0.5);
  EXPECT_EQ(voice["empty_results"], 0);
  EXPECT_GT(voice["real_time_factor"].get<double>(), 0.0);
  EXPECT_TRUE(voice.contains("word_error_rate"));
  EXPECT_EQ(report["noise_db"], -50.0);

  auto bad = run_errand({"eval", "listen", "--corpus", scratch("none.jsonl").string()});
  EXPECT_EQ(bad.exit_code, 2);
}

// Issue 16's everyday goal counts the requests to be served (ok: true lines) only: a request to
// refuse that is refused is right, but it must not lift the figure of those served.
TEST_F(ErrandListen, EvalListenCountsTheRequestsToServeApartFromThoseToRefuse) {
  auto corpus = scratch("serve.jsonl");
  std::ofstream(corpus)
      << R"({"id": "wrong", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "bedroom"}]})"
      << "\n"
      << R"({"id": "right", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "kitchen"}]})"
      << "\n"
      << R"({"id": "refuse", "text": "Could you open the window?", "ok": false, "expected": []})"
      << "\n";
  auto result = run_errand({"eval", "listen", "--corpus", corpus.string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  const auto all = nlohmann::json::parse(result.out)["all"];
  EXPECT_EQ(all["frames_right"], 2) << all;
  EXPECT_EQ(all["refused_or_asked"], 1) << all;
  EXPECT_EQ(all["to_serve"], 2) << all;
  EXPECT_EQ(all["served_right"], 1) << all;
  EXPECT_DOUBLE_EQ(all["served_accuracy"].get<double>(), 0.5);

  auto text = run_errand({"eval", "listen", "--corpus", corpus.string()});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("served"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("66.7%    50.0%"), std::string::npos) << text.out;
}

// "Please repeat the command." serves nothing: a command asked again is not right, even when the
// frames heard were (a verb threshold over any confidence asks about every command).
TEST_F(ErrandListen, EvalListenCountsACommandAskedAgainAsNotServed) {
  auto corpus = scratch("asked.jsonl");
  std::ofstream(corpus)
      << R"({"id": "go", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "kitchen"}]})"
      << "\n";
  auto heard = [&](const std::vector<std::string>& more) {
    std::vector<std::string> args{"eval", "listen", "--corpus", corpus.string(), "--json"};
    args.insert(args.end(), more.begin(), more.end());
    auto result = run_errand(args);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(result.out);
  };
  auto acted = heard({});
  ASSERT_EQ(acted["all"]["frames_right"], 1) << acted;
  EXPECT_EQ(acted["all"]["asked_though_heard_right"], 0);
  auto asked = heard({"--word-threshold", "1.01"});
  EXPECT_EQ(asked["all"]["ask_backs"], 1) << asked;
  EXPECT_EQ(asked["all"]["frames_right"], 0) << asked;
  EXPECT_EQ(asked["all"]["acted_on_wrong_frames"], 0);
  EXPECT_EQ(asked["all"]["asked_though_heard_right"], 1);
  ASSERT_EQ(asked["failures"].size(), 1u);
  EXPECT_EQ(asked["failures"][0]["ask_reason"], "unsure_word");
  EXPECT_EQ(asked["failures"][0]["why"], "asked again (unsure_word) though its frames were heard right");
}

// `--failure-audio` keeps what a failing command was heard from, so that `errand listen` can
// replay it: the replay hears the same words. Commands that pass leave no audio; an id met twice
// loses neither; a folder that cannot be made is an error before anything is heard.
TEST_F(ErrandListen, EvalListenKeepsTheAudioOfFailuresForReplay) {
  auto corpus = scratch("failing.jsonl");
  std::ofstream(corpus)
      << R"({"id": "go/1", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "bedroom"}]})"
      << "\n"
      << R"({"id": "go/1", "text": "Go to the bedroom", "expected": [{"task": "navigate", "to": "kitchen"}]})"
      << "\n"
      << R"({"id": "ok", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "kitchen"}]})"
      << "\n";
  auto folder = scratch("failure_audio");
  auto result = run_errand(
      {"eval", "listen", "--corpus", corpus.string(), "--json", "--failure-audio", folder.string()});
  ASSERT_EQ(result.exit_code, 0) << result.out << result.err;
  auto report = nlohmann::json::parse(result.out);
  ASSERT_EQ(report["failures"].size(), 2u) << result.out;
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator{}), 2);
  EXPECT_NE(report["failures"][0]["wav"], report["failures"][1]["wav"]);
  for (const auto& failure : report["failures"]) {
    const fs::path wav = failure["wav"].get<std::string>();
    EXPECT_EQ(wav.parent_path(), folder);
    EXPECT_EQ(wav.filename().string().find("go_1.en-us"), 0u) << wav;
    EXPECT_GT(errand::voice::read_wav(wav).seconds(), 0.5);
    auto replay = run_errand({"listen", wav.string(), "--json"});
    ASSERT_NE(replay.exit_code, 2) << replay.err;
    EXPECT_EQ(nlohmann::json::parse(replay.out)["heard"], failure["heard"]);
  }

  auto not_a_folder = scratch("a_file");
  std::ofstream(not_a_folder) << "x";
  auto bad = run_errand(
      {"eval", "listen", "--corpus", corpus.string(), "--failure-audio", (not_a_folder / "sub").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--failure-audio"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out.find("frames"), std::string::npos)
      << "nothing is heard before the folder is made: " << bad.out;
}

// `--room BEFORE AFTER` hands the recogniser each command as a segmenter cuts it, with the room's
// quiet around the speech (filled by --noise), and the report says so.
TEST_F(ErrandListen, EvalListenPutsEachCommandInTheRoom) {
  auto corpus = scratch("room.jsonl");
  std::ofstream(corpus)
      << R"({"id": "r", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "bedroom"}]})"
      << "\n";
  auto seconds_heard = [&](const std::vector<std::string>& room, const std::string& folder) {
    std::vector<std::string> args{"eval",    "listen", "--corpus",        corpus.string(),         "--json",
                                  "--noise", "-50",    "--failure-audio", scratch(folder).string()};
    args.insert(args.end(), room.begin(), room.end());
    auto result = run_errand(args);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    auto report = nlohmann::json::parse(result.out);
    EXPECT_EQ(report.contains("room_seconds"), !room.empty());
    return errand::voice::read_wav(report["failures"][0]["wav"].get<std::string>()).seconds();
  };
  const double tight = seconds_heard({}, "tight");
  const double in_the_room = seconds_heard({"--room", "0.3", "0.7"}, "room");
  EXPECT_NEAR(in_the_room - tight, 1.0, 0.01);
  auto bad = run_errand({"eval", "listen", "--corpus", corpus.string(), "--room", "-1", "2"});
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--room"), std::string::npos) << bad.err;
}

// A speaker adaptation made with Debian's sphinxtrain from spoken commands
// (scripts/voice/adapt_to_espeak.sh, a few commands to keep the test short) is taken by
// `errand listen --mllr` and recorded in `eval listen`'s report; a file that is no transform,
// or one for other feature streams, is a clear error before anything is heard.
TEST_F(ErrandListen, ASpeakerAdaptationMadeFromRecordingsIsTakenAndABadOneRefused) {
  auto wav = spoken("adapted.wav", "Bring me a peach from the dinner table");
  if (wav.empty()) GTEST_SKIP() << "espeak-ng's program is not installed";
  if (std::system("command -v sox >/dev/null && command -v sphinx_fe >/dev/null && test -x "
                  "/usr/lib/sphinxtrain/bw") != 0)
    GTEST_SKIP() << "sox, sphinxbase-utils or sphinxtrain is not installed (scripts/setup.sh installs them)";
  auto transform = scratch("en-gb.mllr");
  std::string adapt = shell_quote(std::string(ERRAND_SOURCE_DIR) + "/scripts/voice/adapt_to_espeak.sh") +
                      " en-gb " + shell_quote(transform.string()) + " 12 " + shell_quote(ERRAND_EXECUTABLE) +
                      " >" + shell_quote(scratch("adapt.log").string()) + " 2>&1";
  ASSERT_EQ(std::system(adapt.c_str()), 0) << [&] {
    std::ifstream log(scratch("adapt.log"));
    return std::string(std::istreambuf_iterator<char>(log), {});
  }();
  auto heard = run_errand({"listen", "--json", "--mllr", transform.string(), wav.string()});
  ASSERT_EQ(heard.exit_code, 0) << heard.out << heard.err;
  auto record = nlohmann::json::parse(heard.out);
  EXPECT_EQ(record["steps"][0]["task"], "grab") << record["heard"];

  auto corpus = scratch("adapted.jsonl");
  std::ofstream(corpus)
      << R"({"id": "c1", "text": "Go to the kitchen", "expected": [{"task": "navigate", "to": "kitchen"}]})"
      << "\n";
  auto eval =
      run_errand({"eval", "listen", "--corpus", corpus.string(), "--json", "--mllr", transform.string()});
  ASSERT_EQ(eval.exit_code, 0) << eval.out << eval.err;
  EXPECT_EQ(nlohmann::json::parse(eval.out)["mllr"], transform.string());

  auto garbage = scratch("garbage.mllr");
  std::ofstream(garbage) << "1\n3\n13\n1 0 zero\n";
  auto bad = run_errand({"listen", "--mllr", garbage.string(), wav.string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.out << bad.err;
  EXPECT_NE(
      bad.err.find(
          "garbage.mllr:4: MLLR transform: a value of the matrix A must be a decimal number no larger than "
          "1e6, got 'zero'"),
      std::string::npos)
      << bad.err;
  // Given as a decoder setting, a transform would reach pocketsphinx unchecked.
  auto unchecked = run_errand({"listen", wav.string(), "--decoder", "-mllr=" + transform.string()});
  EXPECT_EQ(unchecked.exit_code, 2) << unchecked.out << unchecked.err;
  EXPECT_NE(unchecked.err.find("not as the decoder setting -mllr"), std::string::npos) << unchecked.err;
  auto other = scratch("other.mllr");
  std::ofstream(other) << "1\n1\n1\n1\n0\n1\n";
  auto refused = run_errand({"listen", "--mllr", other.string(), wav.string()});
  EXPECT_EQ(refused.exit_code, 2) << refused.out << refused.err;
  EXPECT_NE(refused.err.find("is for feature streams of lengths 1, but the acoustic model"),
            std::string::npos)
      << refused.err;
}

}  // namespace
