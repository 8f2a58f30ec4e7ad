// pocketsphinx behind errand's Recognizer: one decoder, two searches (the command grammar and the
// fallback n-gram model), files generated into a cache folder named by the grammar's hash.
#include "errand/voice/recognizer.hpp"

#include <pocketsphinx.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/voice/mllr.hpp"
#include "errand/voice/pronunciation.hpp"

// Debian's pocketsphinx 5prealpha leaks the JSGF grammar it parses in ps_set_jsgf_string (the
// links jsgf_add_link makes are never freed; fixed upstream in later releases). It is a few
// hundred kilobytes once per grammar, but LeakSanitizer would fail every test that loads one,
// so leaks allocated inside libsphinxbase are not reported. Our own allocations still are.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ERRAND_VOICE_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define ERRAND_VOICE_UNDER_ASAN 1
#endif
#ifdef ERRAND_VOICE_UNDER_ASAN
extern "C" const char* __lsan_default_suppressions() { return "leak:libsphinxbase.so\n"; }
#endif

namespace errand::voice {
namespace {

constexpr const char* shapes_search = "errand_shapes";
constexpr const char* grammar_search = "errand_grammar";
constexpr const char* phones_search = "errand_phones";
constexpr const char* fallback_search = "errand_fallback";

double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
}

// errand's decoder settings: measured on synthesized and noisy commands (docs/voice.md). The
// language model's search skips pocketsphinx's second, flat pass (-fwdflat): on reworded
// commands it was slower and no more accurate (82.5% against 77.5% of 40 without it).
std::map<std::string, std::string> default_settings() {
  return {{"-logfn", "/dev/null"}, {"-bestpath", "yes"}, {"-remove_noise", "yes"}, {"-dither", "yes"}, {"-seed", "1"},
          {"-fsgusefiller", "no"},  {"-allphone_ci", "yes"}, {"-fwdflat", "no"}};
}

std::string word_of(const char* segment_word) {
  std::string word(segment_word);
  if (auto paren = word.find('('); paren != std::string::npos && paren > 0) word.resize(paren);
  return word;
}

bool is_filler(const std::string& word) {
  return word.empty() || word.front() == '<' || word.front() == '[' || word.front() == '+' || word.front() == '(';
}

// The words the n-gram model may use: those of its sentences that have pronunciations.
std::vector<std::string> sentence_words(const std::vector<std::string>& sentences) {
  std::set<std::string> words;
  for (const auto& sentence : sentences) {
    std::istringstream in(sentence);
    for (std::string w; in >> w;) words.insert(w);
  }
  return {words.begin(), words.end()};
}

// Sentences with a word outside `allowed` are dropped: the model may only hold dictionary words.
std::vector<std::string> sentences_within(const std::vector<std::string>& sentences, const std::set<std::string>& allowed) {
  std::vector<std::string> kept;
  for (const auto& sentence : sentences) {
    std::istringstream in(sentence);
    bool ok = true;
    for (std::string w; ok && in >> w;) ok = allowed.contains(w);
    if (ok) kept.push_back(sentence);
  }
  return kept;
}

// Makes a search with its own float settings (beams) over the decoder's, settings given explicitly
// winning, and puts the decoder's back for the searches made after it: pocketsphinx reads them
// from the configuration when a search is made, and each search keeps the values it was made with.
template <typename MakeSearch>
int with_float_settings(cmd_ln_t* config, const std::map<std::string, std::string>& own,
                        const std::map<std::string, std::string>& explicit_settings, MakeSearch make_search) {
  std::vector<std::pair<std::string, double>> restore;
  for (const auto& [flag, value] : own) {
    if (explicit_settings.contains(flag)) continue;
    if (!cmd_ln_exists_r(config, flag.c_str())) throw RecognizerError("pocketsphinx has no setting " + flag);
    double number = 0;
    try {
      number = std::stod(value);
    } catch (const std::exception&) {
      throw RecognizerError("the decoder setting " + flag + " needs a number, got '" + value + "'");
    }
    restore.emplace_back(flag, cmd_ln_float_r(config, flag.c_str()));
    cmd_ln_set_float_r(config, flag.c_str(), number);
  }
  int result = make_search();
  for (const auto& [flag, number] : restore) cmd_ln_set_float_r(config, flag.c_str(), number);
  return result;
}

// The transform, once errand has read it and found that it fits the model's feature streams.
std::filesystem::path checked_mllr(const std::filesystem::path& file, const std::filesystem::path& model) {
  auto text = [](const std::vector<std::size_t>& lengths) {
    std::string joined;
    for (auto length : lengths) joined += (joined.empty() ? "" : "/") + std::to_string(length);
    return joined;
  };
  try {
    auto lengths = read_mllr(file).stream_lengths();
    auto expected = model_stream_lengths(model);
    if (lengths != expected)
      throw RecognizerError("the MLLR transform " + file.string() + " is for feature streams of lengths " +
                            text(lengths) + ", but the acoustic model " + model.string() +
                            " has streams of " + text(expected));
  } catch (const LoadError& error) {
    throw RecognizerError(error.what());
  }
  return file;
}

}  // namespace

std::filesystem::path default_cache_dir() {
  if (const char* dir = std::getenv("ERRAND_CACHE_DIR"); dir != nullptr && *dir != '\0') return dir;
  if (const char* dir = std::getenv("XDG_CACHE_HOME"); dir != nullptr && *dir != '\0')
    return std::filesystem::path(dir) / "errand";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".cache" / "errand";
  return std::filesystem::temp_directory_path() / "errand-cache";
}

struct Recognizer::Decoder {
  cmd_ln_t* config = nullptr;
  ps_decoder_t* ps = nullptr;
  ~Decoder() {
    if (ps != nullptr) ps_free(ps);
    if (config != nullptr) cmd_ln_free_r(config);
  }
};

Recognizer::Recognizer(const SpeechGrammar& grammar, const RecognizerOptions& options)
    : decoder_(std::make_unique<Decoder>()),
      noise_floor_db_(options.noise_floor_db),
      word_confidence_(options.word_confidence),
      speech_threshold_db_(options.speech_threshold_db),
      speech_range_db_(options.speech_range_db),
      sound_margin_seconds_(options.sound_margin_seconds),
      grammar_sound_margin_seconds_(options.grammar_sound_margin_seconds),
      padding_seconds_(options.padding_seconds),
      shapes_misfit_limit_(options.shapes_misfit_limit),
      shapes_doubt_from_(options.shapes_doubt_from),
      stretched_word_seconds_(options.stretched_word_seconds),
      stretched_word_seconds_per_letter_(options.stretched_word_seconds_per_letter),
      clauses_margin_(options.clauses_margin) {
  clauses_with_model_ = options.clauses_with_model;
  nbest_ = options.nbest;
  auto model = options.acoustic_model.empty() ? default_acoustic_model() : options.acoustic_model;
  auto dictionary_file = options.dictionary.empty() ? default_pronunciation_dictionary() : options.dictionary;
  if (!std::filesystem::exists(model / "mdef"))
    throw RecognizerError("no pocketsphinx acoustic model in " + model.string() +
                          " (install pocketsphinx-en-us or set ERRAND_SPEECH_MODEL)");
  // Checked first: a transform that does not fit should not wait for the language model's build.
  if (options.decoder_settings.contains("-mllr"))
    throw RecognizerError(
        "a speaker adaptation is given as RecognizerOptions::mllr (--mllr), which errand checks "
        "against the model, not as the decoder setting -mllr");
  const auto mllr = options.mllr.empty() ? std::filesystem::path{} : checked_mllr(options.mllr, model);
  // The model's sentences are made only when the model or dictionary is not cached yet (the cache
  // folder's name covers the grammar, the sentences' sources and how many are sampled).
  std::string key_text = grammar.key + "\n" + dictionary_file.string() + "\n";
  for (const auto& sentence : options.extra_sentences) key_text += sentence + "\n";
  key_text += std::to_string(options.sampled_sentences) + (options.fallback ? "+lm" : "");
  if (options.model_sentences) key_text += "\nmodel " + options.model_key;
  cache_folder_ = (options.cache_dir.empty() ? default_cache_dir() : options.cache_dir) / "voice" / stable_hash(key_text);
  auto dict_path = cache_folder_ / "words.dict";
  auto missing_path = cache_folder_ / "unpronounceable.txt";
  auto arpa_path = cache_folder_ / (options.model_sentences ? "said.arpa" : "fallback.arpa");
  std::error_code error;
  std::filesystem::create_directories(cache_folder_, error);
  if (error) throw RecognizerError("cannot create the cache folder " + cache_folder_.string() + ": " + error.message());

  std::vector<std::string> model_sentences;
  bool sentences_made = false;
  auto make_sentences = [&] {
    if (sentences_made || !options.fallback) return;
    model_sentences = options.model_sentences ? options.model_sentences() : grammar.sample(options.sampled_sentences, 1);
    model_sentences.insert(model_sentences.end(), options.extra_sentences.begin(), options.extra_sentences.end());
    sentences_made = true;
  };
  const bool model_cached = !options.fallback || std::filesystem::exists(arpa_path);

  // Grammar words first; words of the model's sentences only where a pronunciation exists. The
  // whole pronunciation dictionary is read only when this grammar's own is not cached yet.
  std::vector<std::string> missing;
  auto grammar_words = grammar.words();
  if (!std::filesystem::exists(dict_path) || !std::filesystem::exists(missing_path) || !model_cached) {
    make_sentences();
    std::set<std::string> all_words(grammar_words.begin(), grammar_words.end());
    for (const auto& w : sentence_words(model_sentences)) all_words.insert(w);
    for (const auto& w : sentence_words(options.extra_sentences)) all_words.insert(w);
    std::vector<std::string> word_list(all_words.begin(), all_words.end());
    PronunciationDictionary known(dictionary_file);
    auto entries = pronunciation_entries(word_list, known, &missing);
    std::string missing_text;
    for (const auto& w : missing) missing_text += w + "\n";
    write_file_atomically(missing_path, missing_text);
    write_file_atomically(dict_path, entries);
  } else {
    std::istringstream in(read_file(missing_path));
    for (std::string w; in >> w;) missing.push_back(w);
  }
  std::set<std::string> missing_set(missing.begin(), missing.end());
  for (const auto& w : grammar_words)
    if (missing_set.contains(w)) unpronounceable_.push_back(w);
  SpeechGrammar listened = grammar.without_words(missing_set);

  if (options.fallback && model_cached) {
    has_fallback_ = true;
  } else if (options.fallback) {
    // A sentence with a word nothing can pronounce is left out: the model holds dictionary words only.
    std::set<std::string> pronounceable;
    for (const auto& w : sentence_words(model_sentences))
      if (!missing_set.contains(w)) pronounceable.insert(w);
    model_sentences = sentences_within(model_sentences, pronounceable);
    has_fallback_ = !model_sentences.empty();
    if (has_fallback_) write_file_atomically(arpa_path, make_arpa_model(model_sentences));
  }
  model_first_ = has_fallback_ && static_cast<bool>(options.model_sentences);

  auto settings = default_settings();
  for (const auto& [flag, value] : options.decoder_settings) settings[flag] = value;
  settings["-hmm"] = model.string();
  settings["-dict"] = dict_path.string();
  if (!mllr.empty()) settings["-mllr"] = mllr.string();
  // cmd_ln_parse_r reads arguments from argv[1], as a program's main would.
  std::vector<std::string> arguments{"errand"};
  for (const auto& [flag, value] : settings) {
    arguments.push_back(flag);
    arguments.push_back(value);
  }
  std::vector<char*> argv;
  for (auto& a : arguments) argv.push_back(a.data());
  decoder_->config = cmd_ln_parse_r(nullptr, ps_args(), static_cast<int32>(argv.size()), argv.data(), FALSE);
  if (decoder_->config == nullptr) throw RecognizerError("pocketsphinx refused errand's decoder settings");
  decoder_->ps = ps_init(decoder_->config);
  if (decoder_->ps == nullptr)
    throw RecognizerError("pocketsphinx could not load the acoustic model " + model.string() + " with the dictionary " +
                          dict_path.string());
  // The grammar is kept beside the dictionary so that what errand listens for can be read.
  auto jsgf = listened.to_jsgf();
  if (auto grammar_path = cache_folder_ / "grammar.jsgf"; !std::filesystem::exists(grammar_path))
    write_file_atomically(grammar_path, jsgf);
  if (ps_set_jsgf_string(decoder_->ps, grammar_search, jsgf.c_str()) != 0)
    throw RecognizerError("pocketsphinx refused the command grammar (cache " + cache_folder_.string() + ")");
  if (!listened.shaped_rule.empty()) {
    auto shapes = listened.to_jsgf(listened.shaped_rule);
    if (auto shapes_path = cache_folder_ / "shapes.jsgf"; !std::filesystem::exists(shapes_path))
      write_file_atomically(shapes_path, shapes);
    int refused = with_float_settings(decoder_->config, options.shapes_decoder_settings, options.decoder_settings, [&] {
      return ps_set_jsgf_string(decoder_->ps, shapes_search, shapes.c_str());
    });
    if (refused != 0)
      throw RecognizerError("pocketsphinx refused the spoken shapes grammar (cache " + cache_folder_.string() + ")");
    has_shapes_ = true;
    // A loop of context-independent phones (-allphone_ci), the yardstick of how well the shapes fit.
    if (with_float_settings(decoder_->config, options.phone_loop_decoder_settings, options.decoder_settings,
                            [&] { return ps_set_allphone(decoder_->ps, phones_search, nullptr); }) != 0)
      throw RecognizerError("pocketsphinx could not make its phone loop search");
  }
  if (has_fallback_ && ps_set_lm_file(decoder_->ps, fallback_search, arpa_path.c_str()) != 0)
    throw RecognizerError("pocketsphinx refused the n-gram model " + arpa_path.string());
  ps_set_search(decoder_->ps, grammar_search);
}

Recognizer::~Recognizer() = default;

namespace {

// Word posteriors from the search's lattice (pocketsphinx's forward-backward after a best-path
// search): for a heard word, the summed posterior of the lattice nodes of the same word that
// span the middle of its segment. Grammar searches give no per-segment posterior of their own.
// The lattice of a grammar search does not always link the last word to its end; a last word
// the lattice gives nothing for keeps confidence 1 rather than being taken for a mishearing.
// With the language model (lm), its scores take part, as in the search itself.
struct LatticeNode {
  std::string word;
  int start, last_end;
  double posterior;
};

std::vector<LatticeNode> lattice_posteriors(ps_decoder_t* ps, cmd_ln_t* config, ngram_model_t* lm) {
  std::vector<LatticeNode> nodes;
  ps_lattice_t* dag = ps_get_lattice(ps);
  if (dag == nullptr) return nodes;
  float32 ascale = cmd_ln_float32_r(config, "-ascale");
  float32 ratio = lm == nullptr ? 1.0f : cmd_ln_float32_r(config, "-bestpathlw") / cmd_ln_float32_r(config, "-lw");
  ps_lattice_bestpath(dag, lm, ratio, ascale);
  ps_lattice_posterior(dag, lm, ascale);
  logmath_t* logmath = ps_get_logmath(ps);
  for (ps_latnode_iter_t* it = ps_latnode_iter(dag); it != nullptr; it = ps_latnode_iter_next(it)) {
    ps_latnode_t* node = ps_latnode_iter_node(it);
    int16 first_end = 0, last_end = 0;
    int start = ps_latnode_times(node, &first_end, &last_end);
    ps_latlink_t* best = nullptr;
    double posterior = logmath_exp(logmath, ps_latnode_prob(dag, node, &best));
    if (!std::isfinite(posterior)) posterior = 0.0;
    nodes.push_back({word_of(ps_latnode_baseword(dag, node)), start, last_end, posterior});
  }
  return nodes;
}

void apply_posteriors(const std::vector<LatticeNode>& nodes, std::vector<HeardWord>& words, int frame_rate) {
  if (nodes.empty()) return;
  for (std::size_t i = 0; i < words.size(); ++i) {
    auto& word = words[i];
    int middle = static_cast<int>((word.start + word.end) / 2.0 * frame_rate);
    double sum = 0.0;
    for (const auto& node : nodes)
      if (node.word == word.word && node.start <= middle && middle <= node.last_end) sum += node.posterior;
    word.confidence = std::clamp(sum, 0.0, 1.0);
    if (i + 1 == words.size() && sum == 0.0) word.confidence = 1.0;
  }
}

void add_posteriors(ps_decoder_t* ps, cmd_ln_t* config, std::vector<HeardWord>& words, int frame_rate) {
  if (words.empty()) return;
  apply_posteriors(lattice_posteriors(ps, config, nullptr), words, frame_rate);
}

// The words of a segmentation, without silences and fillers; frees the iterator.
std::vector<HeardWord> segment_words(ps_seg_t* seg, int frame_rate) {
  std::vector<HeardWord> words;
  for (; seg != nullptr; seg = ps_seg_next(seg)) {
    std::string word = word_of(ps_seg_word(seg));
    if (is_filler(word)) continue;
    int start = 0, end = 0;
    ps_seg_frames(seg, &start, &end);
    words.push_back({word, 1.0, static_cast<double>(start) / frame_rate, static_cast<double>(end + 1) / frame_rate});
  }
  return words;
}

// Word confidences of an n-best list: the share of the list's hypotheses that hear the same word
// over the middle of its time. The n-gram search's lattice posteriors come out of Debian's
// pocketsphinx 5prealpha unusable (overflowed, every word 0), so the list is the measure: a name
// half the list hears otherwise is a guess. With one hypothesis every word keeps 1.
void agreement_confidences(std::vector<Hypothesis>& hypotheses) {
  if (hypotheses.size() < 2) return;
  for (auto& hypothesis : hypotheses)
    for (auto& word : hypothesis.words) {
      double middle = (word.start + word.end) / 2.0;
      std::size_t agree = 0;
      for (const auto& other : hypotheses)
        agree += std::any_of(other.words.begin(), other.words.end(), [&](const HeardWord& w) {
                   return w.word == word.word && w.start <= middle && middle <= w.end;
                 })
                     ? 1
                     : 0;
      word.confidence = static_cast<double>(agree) / static_cast<double>(hypotheses.size());
    }
}

std::string text_of(const std::vector<HeardWord>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : " ") + word.word;
  return text;
}

// Up to `count` different word sequences of the last search's n-best list (A* over its lattice),
// best first. pocketsphinx lists the same words many times over with other timings or fillers;
// only so many entries are read, so a long lattice cannot take long.
std::vector<Hypothesis> nbest_hypotheses(ps_decoder_t* ps, int frame_rate, std::size_t count, double frames) {
  std::vector<Hypothesis> hypotheses;
  std::set<std::string> seen;
  ps_nbest_t* nbest = ps_nbest(ps);
  for (std::size_t read = 0; nbest != nullptr && hypotheses.size() < count && read < 8 * count; ++read) {
    nbest = ps_nbest_next(nbest);
    if (nbest == nullptr) break;
    int32 score = 0;
    if (ps_nbest_hyp(nbest, &score) == nullptr) continue;
    Hypothesis hypothesis;
    hypothesis.words = segment_words(ps_nbest_seg(nbest), frame_rate);
    hypothesis.text = text_of(hypothesis.words);
    hypothesis.by = HeardBy::language_model;
    hypothesis.score_per_frame = frames > 0 ? score / frames : 0.0;
    if (hypothesis.words.empty() || !seen.insert(hypothesis.text).second) continue;
    hypotheses.push_back(std::move(hypothesis));
  }
  if (nbest != nullptr) ps_nbest_free(nbest);
  return hypotheses;
}

// Runs one search over the samples and collects its words with their posteriors.
std::vector<HeardWord> run_search(ps_decoder_t* ps, cmd_ln_t* config, const char* search,
                                  const std::vector<std::int16_t>& samples, int frame_rate, bool confidence,
                                  int* path_score = nullptr) {
  ps_set_search(ps, search);
  ps_start_utt(ps);
  ps_process_raw(ps, samples.data(), samples.size(), FALSE, TRUE);
  ps_end_utt(ps);
  std::vector<HeardWord> words;
  int32 score = 0;
  const char* hyp = ps_get_hyp(ps, &score);
  if (path_score != nullptr) *path_score = score;
  if (hyp == nullptr || *hyp == '\0') return words;
  words = segment_words(ps_seg_iter(ps), frame_rate);
  if (confidence) add_posteriors(ps, config, words, frame_rate);
  return words;
}

// Whether audio may hold speech: its loudest 20 ms frame is loud enough, and far enough above
// its quiet frames. Speech comes and goes (syllables, gaps between words); a steady hum, hiss or
// fan does not, and searching it only makes up words.
bool may_hold_speech(const std::vector<std::int16_t>& samples, double threshold_db, double range_db) {
  constexpr std::size_t frame = recognition_sample_rate / 50;
  std::vector<double> levels;
  for (std::size_t at = 0; at + frame <= samples.size(); at += frame)
    levels.push_back(rms_dbfs(std::span(samples).subspan(at, frame)));
  if (levels.empty()) return false;
  std::sort(levels.begin(), levels.end());
  double loudest = levels.back();
  double quiet = levels[levels.size() / 10];
  return loudest >= threshold_db && loudest - quiet >= range_db;
}

}  // namespace

// The spoken shapes first. A reworded command still ends in some shape, but one that fits the
// audio far worse than a free loop of phones does; then the broader clause grammar is heard too,
// and kept when it fits clearly better. Scores are pocketsphinx path scores per 10 ms frame.
void Recognizer::hear_shapes_or_clauses(const SearchAudio& audio, int frame_rate, Hearing& hearing) {
  const auto& samples = audio.grammars;
  const double frames = static_cast<double>(samples.size()) / recognition_sample_rate * frame_rate;
  int shapes_score = 0, phones_score = 0, clauses_score = 0;
  // The phone loop first, so that the shapes' lattice is still there for their word posteriors.
  // They are worth their CPU unless the language model hears the command instead: the lattice of
  // shapes that do not fit is many times larger, and their words then only follow the model's
  // hypotheses.
  (void)run_search(decoder_->ps, decoder_->config, phones_search, samples, frame_rate, false, &phones_score);
  hearing.words = run_search(decoder_->ps, decoder_->config, shapes_search, samples, frame_rate, false, &shapes_score);
  if (!hearing.words.empty()) {
    hearing.by = HeardBy::shapes;
    hearing.shapes_misfit = (phones_score - shapes_score) / frames;
    hearing.stretched_word = stretched_word(hearing.words);
    const bool fits = hearing.shapes_misfit <= shapes_misfit_limit_ && hearing.stretched_word.empty();
    if (word_confidence_ && (fits || !model_first_)) add_posteriors(decoder_->ps, decoder_->config, hearing.words, frame_rate);
    if (fits) {
      if (model_first_ && shapes_doubt_from_ > 0 && hearing.shapes_misfit > shapes_doubt_from_)
        check_shapes_with_model(audio, frame_rate, shapes_score / frames, hearing);
      return;
    }
  }
  if (model_first_) {
    hear_model(audio, frame_rate, hearing);
    // The model heard nothing: the shapes' words stand alone after all, so they need posteriors.
    if (hearing.by == HeardBy::shapes && word_confidence_) shapes_posteriors_again(samples, frame_rate, hearing);
    if (!clauses_with_model_ || hearing.by != HeardBy::language_model) return;
    shapes_score = static_cast<int>(hearing.alternatives.front().score_per_frame * frames);
  }
  auto clauses = run_search(decoder_->ps, decoder_->config, grammar_search, samples, frame_rate, word_confidence_, &clauses_score);
  if (!clauses.empty() && (hearing.words.empty() || (clauses_score - shapes_score) / frames > clauses_margin_)) {
    if (model_first_) hearing.alternatives.insert(hearing.alternatives.begin(), {clauses, text_of(clauses), HeardBy::grammar, clauses_score / frames});
    hearing.words = std::move(clauses);
    hearing.by = HeardBy::grammar;
  }
}

std::string Recognizer::stretched_word(const std::vector<HeardWord>& words) const {
  if (stretched_word_seconds_ <= 0) return {};
  for (const auto& word : words) {
    const double longest = stretched_word_seconds_ + stretched_word_seconds_per_letter_ * static_cast<double>(word.word.size());
    if (word.end - word.start > longest) return word.word;
  }
  return {};
}

namespace {
// Moves heard words' times by `by` seconds from one search's audio to another clock, never
// outside [earliest, latest].
void move_word_times(std::vector<HeardWord>& words, double by,
                     double earliest = -std::numeric_limits<double>::infinity(),
                     double latest = std::numeric_limits<double>::infinity()) {
  for (auto& word : words) {
    word.start = std::clamp(word.start + by, earliest, latest);
    word.end = std::clamp(word.end + by, earliest, latest);
  }
}
}  // namespace

// The language model with its n-best list, each hypothesis with word posteriors from the model's
// lattice. Words the spoken shapes heard (a shape that did not fit) stay as the last alternative.
void Recognizer::hear_model(const SearchAudio& audio, int frame_rate, Hearing& hearing) {
  const auto& samples = audio.model;
  const double frames = static_cast<double>(samples.size()) / recognition_sample_rate * frame_rate;
  int score = 0;
  auto best = run_search(decoder_->ps, decoder_->config, fallback_search, samples, frame_rate, false, &score);
  if (best.empty()) return;
  auto alternatives = nbest_hypotheses(decoder_->ps, frame_rate, nbest_, frames);
  // On the grammars' clock, which the shapes' words are on.
  move_word_times(best, audio.model_start);
  for (auto& alternative : alternatives) move_word_times(alternative.words, audio.model_start);
  // The search's own best path first. Its score is not on the n-best list's scale (the A* search
  // over the lattice scores language and acoustics its own way): it takes the list's best score.
  auto text = text_of(best);
  if (alternatives.empty() || alternatives.front().text != text) {
    double top = alternatives.empty() ? score / frames : alternatives.front().score_per_frame;
    std::erase_if(alternatives, [&](const Hypothesis& h) { return h.text == text; });
    alternatives.insert(alternatives.begin(), {best, text, HeardBy::language_model, top});
  }
  if (word_confidence_) agreement_confidences(alternatives);
  if (!hearing.words.empty())
    alternatives.push_back({hearing.words, text_of(hearing.words), hearing.by, 0.0});
  hearing.words = alternatives.front().words;
  hearing.by = HeardBy::language_model;
  hearing.alternatives = std::move(alternatives);
}

void Recognizer::shapes_posteriors_again(const std::vector<std::int16_t>& samples, int frame_rate, Hearing& hearing) {
  auto again = run_search(decoder_->ps, decoder_->config, shapes_search, samples, frame_rate, true);
  if (text_of(again) == text_of(hearing.words)) {
    hearing.words = std::move(again);
    return;
  }
  // Heard otherwise the second time: no word of it is sure.
  for (auto& word : hearing.words) word.confidence = 0.0;
}

void Recognizer::check_shapes_with_model(const SearchAudio& audio, int frame_rate,
                                         double shapes_score_per_frame, Hearing& hearing) {
  Hearing check;
  hear_model(audio, frame_rate, check);
  if (check.alternatives.empty()) return;
  hearing.alternatives.clear();
  hearing.alternatives.push_back({hearing.words, text_of(hearing.words), HeardBy::shapes, shapes_score_per_frame});
  hearing.alternatives.insert(hearing.alternatives.end(), std::make_move_iterator(check.alternatives.begin()),
                              std::make_move_iterator(check.alternatives.end()));
}

namespace {
// The audio as a search hears it: padded with silence, then the faint noise floor added.
std::vector<std::int16_t> padded_and_floored(std::vector<std::int16_t> samples, double padding_seconds,
                                             double floor_db) {
  if (!samples.empty() && padding_seconds > 0) {
    auto pad = make_silence(padding_seconds);
    samples.insert(samples.begin(), pad.samples.begin(), pad.samples.end());
    samples.insert(samples.end(), pad.samples.begin(), pad.samples.end());
  }
  // The same floor for the same audio every time, so that recognition is reproducible.
  if (!samples.empty() && floor_db < 0)
    samples = add_noise({recognition_sample_rate, std::move(samples)}, floor_db, 0x5eed).samples;
  return samples;
}
}  // namespace

Hearing Recognizer::recognize(const Audio& audio) {
  Hearing hearing;
  Audio resampled;
  if (audio.sample_rate != recognition_sample_rate) resampled = resample(audio, recognition_sample_rate);
  const Audio& given = audio.sample_rate == recognition_sample_rate ? audio : resampled;
  const auto& spoken = given.samples;
  hearing.audio_seconds = static_cast<double>(spoken.size()) / recognition_sample_rate;
  if (!may_hold_speech(spoken, speech_threshold_db_, speech_range_db_)) return hearing;
  SearchAudio heard;
  // The sound found once: the grammars hear it cut, never padded, as tight as the audio their
  // misfit limits were measured on, however much of the room came with it; the language model
  // hears it framed alike however it was cut.
  const auto sound = find_sound(given);
  double grammars_start = 0.0;
  heard.grammars = padded_and_floored(
      frame_within(given, sound, grammar_sound_margin_seconds_, false, &grammars_start).samples,
      padding_seconds_, noise_floor_db_);
  if (model_first_) {
    heard.model = padded_and_floored(
        frame_within(given, sound, sound_margin_seconds_, true, &heard.model_start).samples, padding_seconds_,
        noise_floor_db_);
    heard.model_start -= grammars_start;
  }
  const auto& samples = heard.grammars;
  double started = thread_cpu_seconds();
  int frame_rate = cmd_ln_int32_r(decoder_->config, "-frate");
  if (!samples.empty()) {
    // The usual shapes first: they are tight, so words are hardly ever swapped for others; the
    // broader clause grammar hears what they do not fit.
    if (has_shapes_) {
      hear_shapes_or_clauses(heard, frame_rate, hearing);
    } else if (model_first_) {
      hear_model(heard, frame_rate, hearing);
    } else {
      hearing.words = run_search(decoder_->ps, decoder_->config, grammar_search, samples, frame_rate, word_confidence_);
      if (!hearing.words.empty()) hearing.by = HeardBy::grammar;
    }
    if (hearing.words.empty() && has_fallback_ && !model_first_) {
      hearing.words = run_search(decoder_->ps, decoder_->config, fallback_search, samples, frame_rate, word_confidence_);
      if (!hearing.words.empty()) hearing.by = HeardBy::language_model;
    }
  }
  hearing.cpu_seconds = thread_cpu_seconds() - started;
  hearing.text = text_of(hearing.words);
  // Word times in the audio given, not the padded one; a word heard in the silence added before
  // the audio begins with it.
  const double shift = grammars_start - (spoken.empty() ? 0.0 : std::max(0.0, padding_seconds_));
  move_word_times(hearing.words, shift, 0.0, hearing.audio_seconds);
  for (auto& alternative : hearing.alternatives)
    move_word_times(alternative.words, shift, 0.0, hearing.audio_seconds);
  return hearing;
}

}  // namespace errand::voice
