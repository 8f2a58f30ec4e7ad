// `errand listen` and `errand eval listen`: spoken commands to task frames with the world's
// command grammar (docs/voice.md), and the recogniser's accuracy on a corpus spoken by espeak-ng.
//
//   errand listen --world data/worlds/incheon2026 command.wav
//   errand listen --world data/worlds/incheon2026 --jsonl recordings.jsonl heard.jsonl
//   errand eval listen --corpus data/corpora/gpsr-incheon2026-dev.jsonl --voice en-us --noise -45
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_errors.hpp"
#include "command_registry.hpp"
#include "errand/common/corpus.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/edit_distance.hpp"
#include "errand/common/error.hpp"
#include "errand/common/progress.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/lexicon.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/report/report.hpp"
#include "errand/voice/audio.hpp"
#include "errand/voice/audio_device.hpp"
#include "errand/voice/capture.hpp"
#include "errand/voice/listener.hpp"
#include "errand/voice/synthesizer.hpp"
#include "errand/voice/verdict.hpp"

namespace {

using errand::voice::Listener;
using errand::voice::Understanding;
using Json = nlohmann::ordered_json;

struct ListenOptions {
  std::string world;
  std::string language;
  std::string rewordings;
  std::string file;
  bool json = false;
  std::vector<std::string> jsonl;
  // eval
  std::string corpus;
  std::vector<std::string> voices;
  int speed = 175;
  double noise = 0.0;
  bool noisy = false;
  std::uint64_t seed = 1;
  std::size_t limit = 0;
  bool show_failures = false;
  std::vector<std::string> decoder;
  std::string mllr;  // speaker adaptation of the acoustic model
  std::size_t phrases_per_list = errand::voice::GrammarOptions{}.phrases_per_list;
  double padding = -1;
  double sound_margin = errand::voice::RecognizerOptions{}.sound_margin_seconds;
  double grammar_margin = errand::voice::RecognizerOptions{}.grammar_sound_margin_seconds;
  double floor = 0;
  bool floor_set = false;
  bool no_confidence = false;
  bool no_shapes = false;
  double misfit_limit = errand::voice::RecognizerOptions{}.shapes_misfit_limit;
  double doubt_from = errand::voice::RecognizerOptions{}.shapes_doubt_from;
  double clauses_margin = errand::voice::RecognizerOptions{}.clauses_margin;
  bool keep_listening = false;
  bool quiet = false;
  std::string report;  // HTML report file (eval listen)
  std::string failure_audio;  // folder for the audio of every failing command (eval listen)
  // Seconds of the room before and after each command (eval listen): as a segmenter cuts it.
  std::vector<double> room = {0.0, 0.0};
  bool no_everyday_model = false;
  bool clauses_with_model = false;
  std::string templates;
  std::size_t model_phrases = errand::voice::LanguageModelSources{}.phrases_per_list;
  double meaning_margin = errand::voice::ListenerOptions{}.meaning_margin;
  std::size_t nbest = errand::voice::RecognizerOptions{}.nbest;
  double name_threshold = errand::voice::ListenerOptions{}.name_confidence_threshold;
  double word_threshold = errand::voice::ListenerOptions{}.deciding_word_threshold;
  double structure_word_threshold = errand::voice::ListenerOptions{}.structure_word_threshold;
  double min_agreement = errand::voice::ListenerOptions{}.min_agreement;
  bool act_on_misfit_shapes = false;
};

std::unique_ptr<Listener> make_listener(const ListenOptions& options) {
  auto world = options.world.empty() ? errand::language::default_world_dir() : std::filesystem::path(options.world);
  auto language = options.language.empty() ? errand::language::default_language_file() : std::filesystem::path(options.language);
  errand::voice::ListenerOptions listener_options;
  listener_options.rewordings = options.rewordings.empty() ? errand::data_dir() / "corpora" / "rewordings.jsonl"
                                                           : std::filesystem::path(options.rewordings);
  if (options.rewordings == "none") listener_options.rewordings.clear();
  listener_options.grammar.phrases_per_list = options.phrases_per_list;
  listener_options.grammar.shapes = !options.no_shapes;
  listener_options.everyday_model = !options.no_everyday_model;
  if (!options.templates.empty()) listener_options.model.templates = options.templates == "none" ? "" : options.templates;
  listener_options.meaning_margin = options.meaning_margin;
  listener_options.model.phrases_per_list = options.model_phrases;
  listener_options.min_agreement = options.min_agreement;
  listener_options.act_on_misfit_shapes = options.act_on_misfit_shapes;
  listener_options.name_confidence_threshold = options.name_threshold;
  listener_options.deciding_word_threshold = options.word_threshold;
  listener_options.structure_word_threshold = options.structure_word_threshold;
  listener_options.recognizer.nbest = options.nbest;
  listener_options.recognizer.clauses_with_model = options.clauses_with_model;
  listener_options.recognizer.shapes_misfit_limit = options.misfit_limit;
  listener_options.recognizer.shapes_doubt_from = options.doubt_from;
  listener_options.recognizer.clauses_margin = options.clauses_margin;
  if (options.padding >= 0) listener_options.recognizer.padding_seconds = options.padding;
  listener_options.recognizer.sound_margin_seconds = options.sound_margin;
  listener_options.recognizer.grammar_sound_margin_seconds = options.grammar_margin;
  listener_options.recognizer.word_confidence = !options.no_confidence;
  if (options.floor_set) listener_options.recognizer.noise_floor_db = options.floor;
  listener_options.recognizer.mllr = options.mllr;
  for (const auto& setting : options.decoder) {
    auto equals = setting.find('=');
    if (equals == std::string::npos || setting.front() != '-')
      throw std::invalid_argument("--decoder takes -FLAG=VALUE, got '" + setting + "'");
    listener_options.recognizer.decoder_settings[setting.substr(0, equals)] = setting.substr(equals + 1);
  }
  return std::make_unique<Listener>(errand::language::vocabulary_for_world(world),
                                    errand::language::load_language_file(language), listener_options);
}

const char* heard_by(errand::voice::HeardBy by) {
  switch (by) {
    case errand::voice::HeardBy::shapes: return "shapes";
    case errand::voice::HeardBy::grammar: return "grammar";
    case errand::voice::HeardBy::language_model: return "language_model";
    case errand::voice::HeardBy::nothing: break;
  }
  return "nothing";
}

Json to_json(const Understanding& understanding) {
  Json record;
  record["heard"] = understanding.hearing.text;
  auto& words = record["words"] = Json::array();
  for (const auto& w : understanding.hearing.words)
    words.push_back({{"word", w.word}, {"confidence", std::round(w.confidence * 1000) / 1000},
                     {"start", std::round(w.start * 100) / 100}, {"end", std::round(w.end * 100) / 100}});
  record["heard_by"] = heard_by(understanding.hearing.by);
  if (!understanding.hearing.alternatives.empty()) {
    record["hypothesis"] = understanding.hearing.chosen;
    auto& alternatives = record["alternatives"] = Json::array();
    for (const auto& alternative : understanding.hearing.alternatives) {
      double least = 1.0;
      for (const auto& w : alternative.words) least = std::min(least, w.confidence);
      alternatives.push_back({{"heard", alternative.text}, {"heard_by", heard_by(alternative.by)},
                              {"score_per_frame", std::round(alternative.score_per_frame * 10) / 10},
                              {"least_confidence", std::round(least * 1000) / 1000}});
    }
  }
  if (understanding.hearing.shapes_misfit != 0.0)
    record["shapes_misfit"] = std::round(understanding.hearing.shapes_misfit * 10) / 10;
  if (!understanding.hearing.stretched_word.empty()) record["stretched_word"] = understanding.hearing.stretched_word;
  record["ask_back"] = {{"reason", errand::voice::to_string(understanding.ask_back.reason)},
                        {"question", understanding.ask_back.question}};
  const Json parsed = errand::language::to_json(understanding.parse);
  for (const auto& [key, value] : parsed.items())
    if (key != "text") record[key] = value;
  return record;
}

void print_text(const Understanding& understanding) {
  std::printf("heard:");
  if (understanding.hearing.words.empty()) std::printf(" (nothing)");
  for (const auto& w : understanding.hearing.words) std::printf(" %s(%.2f)", w.word.c_str(), w.confidence);
  std::printf("\n");
  if (understanding.ask_back.needed()) std::printf("ask back: %s\n", understanding.ask_back.question.c_str());
  if (!understanding.hearing.words.empty()) std::printf("%s", errand::language::to_text(understanding.parse).c_str());
}

int exit_code_of(const Understanding& understanding) {
  return understanding.parse.ok && !understanding.ask_back.needed() ? 0 : 1;
}

int listen_file(Listener& listener, const ListenOptions& options) {
  auto audio = errand::voice::read_wav(options.file);
  auto understanding = listener.listen(audio);
  if (options.json) {
    Json record;
    record["file"] = options.file;
    const Json heard = to_json(understanding);
    for (const auto& [key, value] : heard.items()) record[key] = value;
    std::printf("%s\n", record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  } else {
    print_text(understanding);
  }
  return exit_code_of(understanding);
}

// JSON lines with a "wav" field (relative to IN's folder) to one result line each; other fields
// are copied. A line that cannot be read, or whose WAV cannot, gets an error result naming it.
int listen_jsonl(Listener& listener, const std::string& in_path, const std::string& out_path, bool quiet) {
  const auto corpus = errand::read_corpus(in_path, {.fields = {{"wav", errand::FieldKind::text, true}}});
  std::FILE* out = out_path == "-" ? stdout : std::fopen(out_path.c_str(), "wb");
  if (out == nullptr) {
    spdlog::error("error: cannot write {}", out_path);
    return 2;
  }
  auto folder = std::filesystem::path(in_path).parent_path();
  bool all_ok = true;
  errand::Progress progress("listen", corpus.lines.size(), quiet);
  for (const auto& line : corpus.lines) {
    Json record;
    for (auto& [key, value] : line.entry.items()) record[key] = value;
    try {
      auto wav = std::filesystem::path(line.entry["wav"].get<std::string>());
      auto understanding = listener.listen(errand::voice::read_wav(wav.is_absolute() ? wav : folder / wav));
      const Json heard = to_json(understanding);
      for (const auto& [key, value] : heard.items()) record[key] = value;
      all_ok = all_ok && exit_code_of(understanding) == 0;
    } catch (const errand::LoadError& error) {
      // The line is sound; the recording it names is not: said in its result, and the rest go on.
      record["ok"] = false;
      record["error"] = corpus.where(line).to_string() + ": " + error.where().to_string() + ": " + error.reason();
      all_ok = false;
    }
    progress.step(record.value("ok", false) && !record.contains("error"));
    auto text = record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    std::fwrite(text.data(), 1, text.size(), out);
  }
  if (out != stdout) std::fclose(out);
  return all_ok ? 0 : 1;
}

std::vector<std::string> spoken_words(const std::string& text) {
  std::vector<std::string> words;
  for (auto& token : errand::language::tokenize(text))
    if (token != ",") words.push_back(token);
  return words;
}

struct Tally {
  std::size_t commands = 0, frames_right = 0, empty = 0, ask_backs = 0, wrong_acted = 0, by_fallback = 0;
  // Requests to refuse (ok: false lines), how many were refused or asked about; commands whose
  // words came from another hypothesis than the recogniser's best.
  std::size_t refusals = 0, refused_right = 0, rescored = 0;
  // Right after the robot confirmed a name it was unsure of; asked to repeat although the frames
  // heard were right (not right: the command is not served until it is heard again).
  std::size_t confirmed_right = 0, asked_though_heard_right = 0;
  // Commands the parser gets right from their text, and how many of those speech gets right.
  std::size_t text_right = 0, right_where_text_right = 0;
  std::size_t reference_words = 0, word_errors = 0;
  double audio_seconds = 0, cpu_seconds = 0;
  // The commands to be served (ok: true lines) and how many of those are right: the figure issue
  // 16's everyday goal counts, without the refusals that are right by asking.
  [[nodiscard]] std::size_t to_serve() const { return commands - refusals; }
  [[nodiscard]] std::size_t served_right() const { return frames_right - refused_right; }
};

Json tally_json(const Tally& t) {
  auto ratio = [](double a, double b) { return b == 0 ? 0.0 : a / b; };
  return {
      {"commands", t.commands},
      {"frames_right", t.frames_right},
      {"frame_accuracy", ratio(static_cast<double>(t.frames_right), static_cast<double>(t.commands))},
      {"word_error_rate", ratio(static_cast<double>(t.word_errors), static_cast<double>(t.reference_words))},
      {"empty_results", t.empty},
      {"ask_backs", t.ask_backs},
      {"acted_on_wrong_frames", t.wrong_acted},
      {"heard_by_language_model", t.by_fallback},
      {"to_refuse", t.refusals},
      {"refused_or_asked", t.refused_right},
      {"to_serve", t.to_serve()},
      {"served_right", t.served_right()},
      {"served_accuracy", ratio(static_cast<double>(t.served_right()), static_cast<double>(t.to_serve()))},
      {"right_after_confirming", t.confirmed_right},
      {"asked_though_heard_right", t.asked_though_heard_right},
      {"acted_on_wrongly_ratio", ratio(static_cast<double>(t.wrong_acted), static_cast<double>(t.commands))},
      {"rescored", t.rescored},
      {"right_from_text", t.text_right},
      {"right_where_text_right", t.right_where_text_right},
      {"audio_seconds", t.audio_seconds},
      {"real_time_factor", ratio(t.cpu_seconds, t.audio_seconds)}};
}

// The audio a failing command was heard from, as folder/ID.VOICE.wav, so that `errand listen` can
// replay the failure with the recogniser's own flags and show its alternatives. Characters that
// cannot be in a file name become '_'; an id met twice gets "-2", "-3", ... so no audio is lost.
// `times_named` counts the names written by this evaluation. Returns the file written, or "" when
// no folder was asked for.
std::string keep_failure_audio(const std::string& folder, const std::string& id, const std::string& voice,
                               const errand::voice::Audio& audio, std::map<std::string, int>& times_named) {
  if (folder.empty()) return {};
  auto file_safe = [](std::string name) {
    for (auto& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '+') c = '_';
    return name;
  };
  auto name = file_safe(id) + "." + file_safe(voice);
  if (const int seen = times_named[name]++; seen > 0) name += "-" + std::to_string(seen + 1);
  const auto path = std::filesystem::path(folder) / (name + ".wav");
  errand::voice::write_wav(path, audio);
  return path.string();
}

// A synthesized command starts on its first sample; a robot's segmenter hands the recogniser
// 0.3 s of the room before the speech and 0.7 s after it (docs/speech.md). --room BEFORE AFTER
// adds that much quiet around each command, which --noise then fills like a room.
errand::voice::Audio in_the_room(errand::voice::Audio audio, const std::vector<double>& room) {
  if (room.size() != 2 || (room[0] <= 0 && room[1] <= 0)) return audio;
  auto framed = errand::voice::make_silence(room[0], audio.sample_rate);
  errand::voice::append_audio(framed, audio);
  errand::voice::append_audio(framed, errand::voice::make_silence(room[1], audio.sample_rate));
  return framed;
}

int evaluate(Listener& listener, const ListenOptions& options) {
  struct Command {
    std::string id, text;
    nlohmann::json expected;
    bool ok = true;  // false: a request errand must refuse or ask about, never act on
  };
  errand::CorpusShape shape{.fields = {{"id", errand::FieldKind::string},
                                       {"text", errand::FieldKind::string, true},
                                       {"ok", errand::FieldKind::boolean},
                                       {"expected", errand::FieldKind::any}}};
  shape.check = [](const nlohmann::ordered_json& entry) {
    if (!entry.contains("expected") && entry.value("ok", true))
      throw std::invalid_argument("no \"expected\" frames, and not a request to refuse (\"ok\": false)");
  };
  std::vector<Command> commands;
  for (const auto& line : errand::read_corpus(options.corpus, shape).lines) {
    commands.push_back({line.string("id", std::to_string(line.number)), line.string("text"),
                        nlohmann::json(line.entry.value("expected", nlohmann::ordered_json::array())),
                        line.entry.value("ok", true)});
  }
  // A fixed sample for a seed: the same commands on every run and machine.
  if (options.limit > 0 && options.limit < commands.size()) {
    std::mt19937_64 random(options.seed);
    for (std::size_t i = commands.size() - 1; i > 0; --i) std::swap(commands[i], commands[random() % (i + 1)]);
    commands.resize(options.limit);
  }
  if (!options.failure_audio.empty()) {
    // Before any command is heard: a folder that cannot be made is an error now, not after an hour.
    std::error_code error;
    std::filesystem::create_directories(options.failure_audio, error);
    if (error || !std::filesystem::is_directory(options.failure_audio))
      throw std::runtime_error("--failure-audio " + options.failure_audio + ": cannot make a folder there" +
                               (error ? " (" + error.message() + ")" : std::string()));
  }
  auto voices = options.voices.empty() ? std::vector<std::string>{"en-us"} : options.voices;
  errand::voice::Synthesizer synthesizer;
  std::map<std::string, Tally> by_voice;
  Json failures = Json::array();
  std::map<std::string, int> failure_audio_names;
  errand::Progress progress("eval listen", commands.size() * voices.size(), options.quiet);
  for (const auto& voice : voices) {
    auto& tally = by_voice[voice];
    errand::voice::VoiceSettings settings;
    settings.voice = voice;
    settings.words_per_minute = options.speed;
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const auto& command = commands[i];
      auto audio = synthesizer.synthesize(command.text, settings);
      audio = in_the_room(std::move(audio), options.room);
      if (options.noisy) audio = errand::voice::add_noise(audio, options.noise, options.seed * 1000003 + i);
      auto understanding = listener.listen(audio);
      auto got = errand::language::to_json(understanding.parse);
      std::string why;
      const auto reference = spoken_words(command.text);
      const bool frames_match = command.ok && understanding.parse.ok &&
                                errand::language::json_matches(command.expected, got["steps"], &why);
      const auto verdict = errand::voice::judge_spoken(understanding, command.ok, frames_match, reference);
      const bool right = verdict.right;
      if (!command.ok && verdict.acts) why = "acted on a request to refuse";
      if (verdict.asked_though_heard_right)
        why = "asked again (" + errand::voice::to_string(understanding.ask_back.reason) +
              ") though its frames were heard right";
      std::vector<std::string> heard;
      for (const auto& w : understanding.hearing.words) heard.push_back(w.word);
      // What the parser makes of the same words as text: the most speech can reach.
      auto from_text = errand::language::to_json(listener.parser().parse(command.text));
      bool text_right = command.ok ? from_text["ok"].get<bool>() && errand::language::json_matches(command.expected, from_text["steps"])
                                   : !from_text["ok"].get<bool>();
      tally.text_right += text_right ? 1 : 0;
      tally.right_where_text_right += text_right && right ? 1 : 0;
      ++tally.commands;
      progress.step(right);
      tally.frames_right += right ? 1 : 0;
      tally.empty += understanding.hearing.empty() ? 1 : 0;
      tally.ask_backs += understanding.ask_back.needed() ? 1 : 0;
      tally.wrong_acted += !right && verdict.acts ? 1 : 0;
      tally.refusals += command.ok ? 0 : 1;
      tally.refused_right += !command.ok && right ? 1 : 0;
      tally.confirmed_right += command.ok && right && verdict.confirmed ? 1 : 0;
      tally.asked_though_heard_right += verdict.asked_though_heard_right ? 1 : 0;
      tally.rescored += understanding.hearing.chosen > 0 ? 1 : 0;
      tally.by_fallback += understanding.hearing.by == errand::voice::HeardBy::language_model ? 1 : 0;
      tally.reference_words += reference.size();
      tally.word_errors += errand::edit_distance(reference, heard);  // the word error rate's numerator
      tally.audio_seconds += understanding.hearing.audio_seconds;
      tally.cpu_seconds += understanding.hearing.cpu_seconds;
      if (!right) {
        const auto wav =
            keep_failure_audio(options.failure_audio, command.id, voice, audio, failure_audio_names);
        // Each heard word with its confidence, so a wrong action can be traced to the words that led to it.
        Json words = Json::array();
        for (const auto& w : understanding.hearing.words) words.push_back({w.word, std::round(w.confidence * 1000.0) / 1000.0});
        failures.push_back({{"id", command.id},
                            {"voice", voice},
                            {"text", command.text},
                            {"heard", understanding.hearing.text},
                            {"heard_by", heard_by(understanding.hearing.by)},
                            {"words", words},
                            {"shapes_misfit", understanding.hearing.shapes_misfit},
                            {"ask_back", understanding.ask_back.question},
                            {"ask_reason", errand::voice::to_string(understanding.ask_back.reason)},
                            {"ask_word", understanding.ask_back.word},
                            {"why", why.empty() ? understanding.parse.error : why}});
        if (!wav.empty()) failures.back()["wav"] = wav;
      }
    }
  }
  Tally all;
  for (const auto& [_, t] : by_voice) {
    all.commands += t.commands;
    all.frames_right += t.frames_right;
    all.empty += t.empty;
    all.ask_backs += t.ask_backs;
    all.wrong_acted += t.wrong_acted;
    all.by_fallback += t.by_fallback;
    all.refusals += t.refusals;
    all.refused_right += t.refused_right;
    all.confirmed_right += t.confirmed_right;
    all.asked_though_heard_right += t.asked_though_heard_right;
    all.rescored += t.rescored;
    all.text_right += t.text_right;
    all.right_where_text_right += t.right_where_text_right;
    all.reference_words += t.reference_words;
    all.word_errors += t.word_errors;
    all.audio_seconds += t.audio_seconds;
    all.cpu_seconds += t.cpu_seconds;
  }
  progress.finish();
  errand::report::RunRecorder recorder(options.report, options.corpus);
  if (options.json || recorder.enabled()) {
    Json report;
    report["corpus"] = options.corpus;
    report["speed"] = options.speed;
    if (options.noisy) report["noise_db"] = options.noise;
    if (options.room[0] > 0 || options.room[1] > 0) report["room_seconds"] = options.room;
    report["seed"] = options.seed;
    // A recogniser adapted to a voice hears it better: a report says which adaptation it used.
    if (!options.mllr.empty()) report["mllr"] = options.mllr;
    auto& per_voice = report["voices"] = Json::object();
    for (const auto& [voice, t] : by_voice) per_voice[voice] = tally_json(t);
    report["all"] = tally_json(all);
    report["failures"] = failures;
    recorder.add(report);
    recorder.write();
    if (options.json) std::printf("%s\n", report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  }
  if (!options.json) {
    std::printf("%-18s %8s %8s %8s %7s %6s %6s %6s %7s %6s %6s %9s %10s\n", "voice", "commands", "frames",
                "served", "WER", "empty", "ask", "wrong", "wrong%", "lm", "RTF", "refused", "text/spoken");
    auto row = [](const std::string& name, const Tally& t) {
      auto percent = [](std::size_t a, std::size_t b) { return b == 0 ? 0.0 : 100.0 * static_cast<double>(a) / static_cast<double>(b); };
      std::printf(
          "%-18s %8zu %7.1f%% %7.1f%% %6.1f%% %6zu %6zu %6zu %6.1f%% %6zu %6.3f %4zu/%-4zu %4zu/%-4zu\n",
          name.c_str(), t.commands, percent(t.frames_right, t.commands),
          percent(t.served_right(), t.to_serve()), percent(t.word_errors, t.reference_words), t.empty,
          t.ask_backs, t.wrong_acted, percent(t.wrong_acted, t.commands), t.by_fallback,
          t.audio_seconds == 0 ? 0.0 : t.cpu_seconds / t.audio_seconds, t.refused_right, t.refusals,
          t.text_right, t.right_where_text_right);
    };
    for (const auto& [voice, t] : by_voice) row(voice, t);
    if (by_voice.size() > 1) row("all", all);
    if (options.show_failures)
      for (const auto& failure : failures) {
        std::printf("\nFAIL %s [%s] %s\n  heard: %s (%s)\n  ask:   %s\n  why:   %s\n", failure["id"].get<std::string>().c_str(),
                    failure["voice"].get<std::string>().c_str(), failure["text"].get<std::string>().c_str(),
                    failure["heard"].get<std::string>().c_str(), failure["heard_by"].get<std::string>().c_str(),
                    failure["ask_back"].get<std::string>().c_str(), failure["why"].get<std::string>().c_str());
        if (failure.contains("wav")) std::printf("  audio: %s\n", failure["wav"].get<std::string>().c_str());
      }
  }
  return 0;
}

void add_world_options(CLI::App* command, ListenOptions& options) {
  command->add_option("--world", options.world, "World folder (default: data/worlds/incheon2026) or a vocabulary YAML file");
  command->add_option("--language", options.language, "Language file (default: data/language/en.yaml)");
  command->add_option("--rewordings", options.rewordings,
                      "Reworded commands (JSON lines, field \"text\") for the fallback n-gram model (default: "
                      "data/corpora/rewordings.jsonl; 'none' for none)");
  command->add_option("--phrases-per-list", options.phrases_per_list,
                      "Listen for the first N phrases of each language-file list (verbs, articles, ...); 0: all");
  command->add_option(
      "--sound-margin", options.sound_margin,
      "The language model hears each utterance from this many seconds before its first loud 20 ms to as long "
      "after its last, cut or padded with silence; negative: as it is (default 0.15)");
  command->add_option(
      "--grammar-sound-margin", options.grammar_margin,
      "The grammars hear each utterance cut to this many seconds around its loud 20 ms frames, never padded; "
      "negative: as it is (default 0)");
  command->add_option("--padding", options.padding,
                      "Seconds of silence added around each utterance for every search (default 0)");
  command->add_option("--noise-floor", options.floor, "Faint noise floor (dBFS) mixed in before recognition; 0: none (default -40)")
      ->each([&options](const std::string&) { options.floor_set = true; });
  command->add_flag("--no-confidence", options.no_confidence, "Skip per-word posteriors (half the CPU; every word gets confidence 1)");
  command->add_flag("--no-shapes", options.no_shapes, "Listen with the clause grammar only, not the language file's spoken shapes first");
  command->add_option("--shapes-misfit-limit", options.misfit_limit,
                      "Also hear the clause grammar when the shapes fit this much worse than a phone loop (score per frame, default 20)");
  command->add_option("--shapes-doubt-from", options.doubt_from,
                      "Check shapes that fit worse than this (up to the misfit limit) against the language model, and ask "
                      "again when it hears another command (default 15; 0: no check)");
  command->add_option("--clauses-margin", options.clauses_margin,
                      "Take the clause grammar's words when they fit this much better than the shapes' (score per frame, default 2)");
  command->add_flag("--no-everyday-model", options.no_everyday_model,
                    "Listen with the old fallback model (grammar samples, only when no grammar reaches its end) instead of "
                    "the language model of what people say");
  command->add_option("--templates", options.templates,
                      "Templates of everyday wording for the language model (default: data/voice/said.yaml; 'none' for none)");
  command->add_option("--model-phrases-per-list", options.model_phrases,
                      "Phrases of each language-file list the language model's templates use (default 10)");
  command->add_option("--meaning-margin", options.meaning_margin,
                      "Take an n-best hypothesis that parses into grounded frames when it scores at most this much lower per "
                      "frame than the best (default 40)");
  command->add_option("--min-agreement", options.min_agreement,
                      "Ask again unless this share of the n-best hypotheses that make frames mean the same (default 0.8)");
  command->add_flag("--act-on-misfit-shapes", options.act_on_misfit_shapes,
                    "Act on a spoken shape that fits the audio badly when the language model makes no command (default: ask again)");
  command->add_option("--nbest", options.nbest, "Different hypotheses kept from the language model's n-best list (default 10)");
  command->add_flag("--clauses-with-model", options.clauses_with_model, "Also hear the clause grammar when the language model is heard");
  command->add_option("--name-threshold", options.name_threshold,
                      "Confirm a world name heard with a lower confidence before acting (default 0.35)");
  command->add_option("--word-threshold", options.word_threshold,
                      "Ask for the command again when a verb is heard with a lower confidence (default 0.6)");
  command->add_option(
      "--structure-word-threshold", options.structure_word_threshold,
      "Ask for the command again when another word that shapes the command (a filler, condition, negation, "
      "correction, order, quantity, question, preposition or connective) is heard with a lower confidence "
      "(default 0.3)");
  command->add_option(
      "--mllr", options.mllr,
      "Speaker adaptation of the acoustic model: an MLLR transform (scripts/voice/adapt_voice.sh)");
  command->add_option("--decoder", options.decoder, "pocketsphinx setting over errand's own, as -FLAG=VALUE (e.g. -beam=1e-40)");
}

// One utterance from the default capture device, cut by voice activity detection, then heard
// and parsed like a file; with keep_listening, one result per utterance until interrupted.
int listen_device(const ListenOptions& options, bool keep_listening) {
  std::unique_ptr<errand::voice::CaptureDevice> device;
  try {
    device = std::make_unique<errand::voice::CaptureDevice>();
  } catch (const errand::voice::AudioDeviceError& error) {
    spdlog::error("error: no capture device to listen on: {}", error.what());
    return 1;
  }
  auto listener = make_listener(options);
  errand::voice::UtteranceSegmenter segmenter;
  errand::voice::UtteranceListener utterances(*device, segmenter);
  spdlog::info("listening on {} ...", device->settings().device);
  int code = 1;
  while (auto utterance = utterances.next()) {
    auto understanding = listener->listen(utterance->audio);
    if (options.json) {
      const Json heard = to_json(understanding);
      std::printf("%s\n", heard.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    } else {
      print_text(understanding);
    }
    std::fflush(stdout);
    code = exit_code_of(understanding);
    if (!keep_listening) break;
  }
  return code;
}

void setup(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<ListenOptions>();
  auto* listen = root.add_subcommand("listen", "Recognise a spoken command (WAV file or the capture device) and parse it");
  add_world_options(listen, *options);
  listen->add_option("file", options->file, "WAV file with one command (none: the default capture device)");
  listen->add_flag("--json", options->json, "Print what was heard and the frames as JSON");
  listen->add_flag("--keep-listening", options->keep_listening, "Without a file: one result per utterance until interrupted");
  listen->add_option("--jsonl", options->jsonl, "IN OUT: every JSON line of IN with a \"wav\" field (relative to IN's folder) to OUT ('-': standard output)")
      ->expected(2);
  listen->add_flag("--quiet", options->quiet, "No progress on standard error (--jsonl)");
  listen->callback([options, &exit_code] {
    errand::app::guarded(exit_code, [&] {
      if (options->file.empty() && options->jsonl.empty()) return listen_device(*options, options->keep_listening);
      if (!options->file.empty() && !std::filesystem::exists(options->file)) {
        spdlog::error("error: {}: no such file", options->file);
        return 2;
      }
      auto listener = make_listener(*options);
      if (!options->jsonl.empty()) return listen_jsonl(*listener, options->jsonl[0], options->jsonl[1], options->quiet);
      return listen_file(*listener, *options);
    });
  });

  auto& eval = errand::app::eval_group(root);
  auto* eval_listen = eval.add_subcommand("listen", "Speak a corpus with espeak-ng, recognise and parse it, report accuracy per voice");
  add_world_options(eval_listen, *options);
  eval_listen->add_option("--corpus", options->corpus, "Corpus file (JSON lines with text and expected)")->required();
  eval_listen->add_option("--voice", options->voices, "espeak-ng voice(s), e.g. en-us en-gb en-us+f3 (default en-us)");
  eval_listen->add_option("--speed", options->speed, "Words per minute (default 175)")->check(CLI::Range(80, 450));
  eval_listen->add_option("--noise", options->noise, "White noise floor in dBFS, e.g. -45 (default: none)")
      ->check(CLI::Range(-120.0, 0.0))
      ->each([options](const std::string&) { options->noisy = true; });
  eval_listen
      ->add_option(
          "--room", options->room,
          "Seconds of quiet before and after each command, as a segmenter cuts an utterance (0.3 0.7); "
          "--noise fills it like a room (default 0 0)")
      ->expected(2)
      ->check(CLI::Range(0.0, 10.0));
  eval_listen->add_option("--seed", options->seed, "Seed of the noise and of the --limit sample (default 1)");
  eval_listen->add_option("--limit", options->limit, "Evaluate a fixed sample of this many commands (default: all)");
  eval_listen->add_flag("--failures", options->show_failures, "List the commands whose frames were wrong");
  eval_listen->add_flag("--json", options->json, "Print the report as JSON");
  eval_listen->add_flag("--quiet", options->quiet, "No progress on standard error");
  eval_listen->add_option("--report", options->report, "Also write an HTML report (one self-contained file)");
  eval_listen->add_option(
      "--failure-audio", options->failure_audio,
      "Write what was heard of every failing command as DIR/ID.VOICE.wav, to replay with errand listen");
  eval_listen->callback([options, &exit_code] {
    errand::app::guarded(exit_code, [&] {
      auto listener = make_listener(*options);
      return evaluate(*listener, *options);
    });
  });
}

}  // namespace

ERRAND_COMMAND(listen, setup);
