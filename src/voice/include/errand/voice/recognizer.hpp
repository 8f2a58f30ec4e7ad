#pragma once
// Speech to words with pocketsphinx through its C library: the acoustic model is loaded once per
// Recognizer and reused for every utterance. The search is the command grammar (JSGF from
// make_speech_grammar); when the grammar search does not reach the end of a command, a small
// n-gram model made from sentences of the same grammar (and any extra sentences, such as reworded
// commands) gives the words instead, so that a command is never heard as nothing unless nothing
// was said.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "errand/voice/audio.hpp"
#include "errand/voice/speech_grammar.hpp"

namespace errand::voice {

struct RecognizerOptions {
  std::filesystem::path acoustic_model;  // empty: default_acoustic_model()
  std::filesystem::path dictionary;      // empty: default_pronunciation_dictionary()
  std::filesystem::path cache_dir;       // empty: default_cache_dir()
  // Sentences for the fallback n-gram model beside the grammar's own samples; with
  // fallback false no n-gram model is made.
  bool fallback = true;
  std::vector<std::string> extra_sentences;
  std::size_t sampled_sentences = 20000;
  // The language model's own sentences (language_model_sentences: generator shapes, clauses,
  // everyday templates, rewordings) instead of sampled_sentences of the grammar. Called only when
  // the model is not cached yet; model_key names what they are made of in the cache folder's hash.
  // With a model made of them, it is heard whenever the spoken shapes do not fit the audio, and
  // its n-best list is kept for the listener to check against meaning (Hearing::alternatives).
  std::function<std::vector<std::string>()> model_sentences;
  std::string model_key;
  // Also hear the clause grammar when the model is heard (more CPU; docs/voice.md has figures).
  bool clauses_with_model = false;
  // Different word sequences kept from the model's n-best list.
  std::size_t nbest = 10;
  // A faint noise floor (dBFS) mixed into every utterance before recognition; nothing when
  // not below 0. pocketsphinx's noise and silence estimation was made for real microphones,
  // which always have a floor: on audio that is digitally clean (synthesized, or a quiet
  // line-in) it mishears the first words badly, and a floor far below speech fixes that
  // (docs/voice.md has the figures).
  double noise_floor_db = -40.0;
  // Per-word posteriors from the search lattice; without them every heard word has confidence 1
  // and only the parser's own corrections lead to "Did you say ...?". They cost about as much
  // CPU as the search itself.
  bool word_confidence = true;
  // Audio whose loudest 20 ms stays below this level (dBFS) holds no speech: it is heard as
  // nothing, without a search that could make words out of silence.
  double speech_threshold_db = -45.0;
  // ... and audio whose loudest frame is less than this far above its quietest tenth is a
  // steady sound (hum, hiss, fan), not speech.
  double speech_range_db = 12.0;
  // The language model hears each utterance framed the same way however it was cut (frame_sound):
  // this many seconds before its first and after its last loud frame, cut or padded with
  // silence; negative: as it is. A synthesized command starts on its first sample, and the
  // n-gram search lost the first word of it ("if" of "if there's milk in the refrigerator ...").
  double sound_margin_seconds = 0.15;
  // The grammars hear it cut to its loud frames with this margin, never padded; negative: as it
  // is. They take no filler words, so quiet before the first word is stretched into it: with a
  // segmenter's 0.3 s of the room before the speech, "meet robin" was heard "greet robin". Cut,
  // they hear what their misfit limits were measured on, tight audio (docs/voice.md).
  double grammar_sound_margin_seconds = 0.0;
  // Seconds of that floor added before and after each utterance (0: none).
  double padding_seconds = 0.0;
  // pocketsphinx settings by flag ("-beam" -> "1e-60"), over errand's defaults.
  std::map<std::string, std::string> decoder_settings;
  // A speaker adaptation of the acoustic model (an MLLR transform, errand/voice/mllr.hpp), made
  // from recordings of the operator or the microphone; empty: none. Read and checked against the
  // model's feature streams before pocketsphinx is given it (RecognizerError if it does not fit).
  std::filesystem::path mllr;
  // Beams of the spoken-shapes search only (float settings; decoder_settings win). Wider than
  // pocketsphinx's defaults (1e-48, 1e-48, 7e-29): with those the right path of a long command
  // ("tell the gesture of the person at the bed to the person at the exit") is pruned in its
  // first second and the search ends in a shorter shape that stretches its last word over the
  // rest. The shapes are tight enough to afford it; the broader grammar is not (docs/voice.md).
  // When the shapes' path score per frame falls this far below a free phone loop's, the command
  // may have been said in other words: the clause grammar is heard too ... Generator commands
  // measure 3-20 in en-us; 20 rather than 24 lets the language model hear everyday requests and
  // rewordings forced into a shape at 20-24, which the robot acted on wrongly (docs/voice.md).
  double shapes_misfit_limit = 20.0;
  // A word of the shapes that lasts longer than this many seconds, plus the second figure a letter,
  // has been stretched over speech the shape has no words for: "bring me a coke from the cabinet.
  // No, from the refrigerator" heard as a shape that ends in "cabinet" lasting 2.7 s. The average
  // misfit hides it (one word of a long command); acting on it drops what was said after, so the
  // shapes do not fit then. No English word takes longer at any speaking rate errand hears
  // (80 to 450 words a minute; 0: no limit).
  double stretched_word_seconds = 0.6;
  double stretched_word_seconds_per_letter = 0.15;
  // Shapes that fit, but only just (a misfit above this and at most the limit), are checked
  // against the language model: its n-best list follows the shapes' words in
  // Hearing::alternatives, and the listener acts on the shapes only when the model means the same
  // or makes no command at all. Generator commands measure 3-20, but shapes that forced a
  // reworded or everyday command into a nearby shape ("take ... to the sofa" for "... to the
  // shelf") measure 15-20 too; there the shapes' word posteriors say nothing (docs/voice.md).
  // 0: no check.
  double shapes_doubt_from = 15.0;
  // ... and its words are taken when its path score per frame beats the shapes' by this much.
  // Measured on generator commands in four voices and on reworded ones (docs/voice.md).
  double clauses_margin = 2.0;
  std::map<std::string, std::string> shapes_decoder_settings{{"-beam", "1e-70"}, {"-pbeam", "1e-70"}, {"-wbeam", "1e-50"}};
  // Beams of the phone loop the shapes are measured against: narrow, as only its score is used.
  std::map<std::string, std::string> phone_loop_decoder_settings{{"-beam", "1e-20"}, {"-pbeam", "1e-20"}};
};

struct HeardWord {
  std::string word;
  double confidence = 0.0;  // posterior probability, 0..1
  double start = 0.0, end = 0.0;  // seconds
};

// Which search heard the words: the spoken shapes, the broader clause grammar or the n-gram model.
enum class HeardBy { nothing, shapes, grammar, language_model };

// One way of hearing an utterance: words with their confidences and how well they fit the audio.
struct Hypothesis {
  std::vector<HeardWord> words;
  std::string text;
  HeardBy by = HeardBy::nothing;
  // pocketsphinx path score per 10 ms frame (log base 1.0001, acoustic and language model);
  // comparable between hypotheses of one search only.
  double score_per_frame = 0.0;
};

struct Hearing {
  std::vector<HeardWord> words;
  std::string text;  // the words, space-separated
  HeardBy by = HeardBy::nothing;
  double audio_seconds = 0.0;
  double cpu_seconds = 0.0;  // process CPU time spent recognising (both searches when both ran)
  // How much worse than a free phone loop the spoken shapes fit the audio (path score per frame;
  // 0 when the shapes heard nothing).
  double shapes_misfit = 0.0;
  // The shapes' word stretched over speech they have no words for (RecognizerOptions), if any.
  std::string stretched_word;
  // The language model's n-best list, best first (the first is `words`), then the spoken shapes'
  // words when they were heard but did not fit; or, for shapes that fit only just
  // (RecognizerOptions::shapes_doubt_from), the shapes' words first and the model's list after
  // them as a check. Empty when only one search heard anything.
  std::vector<Hypothesis> alternatives;
  // Which alternative a listener took (0: the recogniser's own best).
  std::size_t chosen = 0;
  [[nodiscard]] bool empty() const { return words.empty(); }
};

// Where errand keeps generated files (grammar dictionaries, n-gram models): ERRAND_CACHE_DIR,
// else $XDG_CACHE_HOME/errand, else ~/.cache/errand, else the system's temporary folder.
[[nodiscard]] std::filesystem::path default_cache_dir();

// The recogniser could not be set up: the model or dictionary is missing or pocketsphinx refused
// the grammar. The message says which file or what.
class RecognizerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Recognizer {
 public:
  Recognizer(const SpeechGrammar& grammar, const RecognizerOptions& options = {});
  ~Recognizer();
  Recognizer(const Recognizer&) = delete;
  Recognizer& operator=(const Recognizer&) = delete;

  // One utterance (resampled to 16 kHz when it is not). Not thread-safe: one Recognizer per thread.
  [[nodiscard]] Hearing recognize(const Audio& audio);

  // The folder holding this grammar's generated files.
  [[nodiscard]] const std::filesystem::path& cache_folder() const { return cache_folder_; }
  // Grammar words no pronunciation was found for (left out of what is listened for).
  [[nodiscard]] const std::vector<std::string>& unpronounceable() const { return unpronounceable_; }

 private:
  struct Decoder;
  // One utterance as the searches hear it (recognize): the grammars cut to its sound
  // (grammar_sound_margin_seconds), the language model framed (sound_margin_seconds); model_start
  // is where the model's audio starts in the grammars' (seconds, negative when silence was
  // added), so that its word times are on the same clock.
  struct SearchAudio {
    std::vector<std::int16_t> grammars, model;
    double model_start = 0.0;
  };
  void hear_shapes_or_clauses(const SearchAudio& audio, int frame_rate, Hearing& hearing);
  // The first of `words` lasting longer than a word can (stretched_word_seconds), or nothing.
  [[nodiscard]] std::string stretched_word(const std::vector<HeardWord>& words) const;
  void hear_model(const SearchAudio& audio, int frame_rate, Hearing& hearing);
  // The shapes heard again for their words' posteriors, when they did not fit but the language
  // model heard nothing.
  void shapes_posteriors_again(const std::vector<std::int16_t>& samples, int frame_rate, Hearing& hearing);
  // The language model's n-best list after the words of shapes that fit only just.
  void check_shapes_with_model(const SearchAudio& audio, int frame_rate, double shapes_score_per_frame,
                               Hearing& hearing);
  std::unique_ptr<Decoder> decoder_;
  std::filesystem::path cache_folder_;
  std::vector<std::string> unpronounceable_;
  bool has_fallback_ = false;
  bool has_shapes_ = false;
  bool model_first_ = false;
  bool clauses_with_model_ = false;
  std::size_t nbest_ = 10;
  double noise_floor_db_ = 0.0;
  bool word_confidence_ = true;
  double speech_threshold_db_ = -45.0;
  double speech_range_db_ = 12.0;
  double sound_margin_seconds_ = 0.15;
  double grammar_sound_margin_seconds_ = 0.0;
  double padding_seconds_ = 0.0;
  double shapes_misfit_limit_ = 20.0;
  double shapes_doubt_from_ = 15.0;
  double stretched_word_seconds_ = 0.6;
  double stretched_word_seconds_per_letter_ = 0.15;
  double clauses_margin_ = 2.0;
};

}  // namespace errand::voice
