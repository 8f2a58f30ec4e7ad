#pragma once
// Hearing feeds understanding: a Listener recognises an utterance with the command grammar of a
// world, parses the words with their confidences (language::parse_heard) and decides whether the
// robot may act or must ask back first: nothing heard -> "Please repeat the command", a world
// name heard with low confidence -> "Did you say the sponge?", a missing slot -> the parser's own
// question, words that make no command -> "Please repeat the command", and so do words that make
// a command only by leaving heard words unexplained.

#include <memory>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/language/heard.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/vocabulary.hpp"
#include "errand/voice/language_model.hpp"
#include "errand/voice/recognizer.hpp"
#include "errand/voice/speech_grammar.hpp"

namespace errand::voice {

struct AskBack {
  // unsure_names: more than one name heard with a low confidence, so the robot asks for the
  // command again (in other words) rather than confirming each guess.
  // unsure_meaning: the words make a command, but the recogniser's other hypotheses mostly mean
  // something else (or only a shape that fits the audio badly made one): asked again.
  // unexplained_words: the words make a command only by leaving out heard words (words the
  // parser does not know, or names no step holds) or by taking unknown words for a name; in a
  // text that may be an "um" or a new name, in what a recogniser heard it is most often a
  // garbled hypothesis: asked again.
  // unsure_word: a word that says what is done (a verb) or that the parser drops (a filler such
  // as "okay") heard with a low confidence: what was said there is a guess ("okay, what's on
  // the counter" heard for "tell Jane what's on the counter"), so the command is asked again.
  enum class Reason {
    none,
    nothing_heard,
    unexplained_words,
    unsure_name,
    unsure_names,
    unsure_word,
    unsure_meaning,
    missing_slot,
    not_understood
  };
  Reason reason = Reason::none;
  std::string question;  // what the robot says; empty when it may act
  std::string word;      // unsure_name: the name it is not sure of; unexplained_words: the first
  [[nodiscard]] bool needed() const { return reason != Reason::none; }
};

[[nodiscard]] std::string to_string(AskBack::Reason reason);

struct Understanding {
  Hearing hearing;
  language::ParseResult parse;
  AskBack ask_back;
};

struct ListenerOptions {
  GrammarOptions grammar;
  RecognizerOptions recognizer;
  // World names heard with a lower posterior are confirmed before acting.
  double name_confidence_threshold = 0.35;
  // A verb heard with a lower confidence has the command asked again (unsure_word): one that
  // half the hypotheses hear otherwise is a coin flip on what is done.
  double deciding_word_threshold = 0.6;
  // Any other word that shapes the command (a filler, condition, negation, correction, order,
  // quantity, question, preposition or connective) heard with a lower confidence: asked again.
  // Lower than for verbs: counted as the robot serves a command (asked again is not served),
  // 0.6 asked again for one in three everyday requests heard right, and the extra commands acted
  // on at 0.3 were verbs heard between 0.3 and 0.6 (docs/voice.md, fifth session).
  double structure_word_threshold = 0.3;
  // Rewordings of commands for the n-gram model (JSON lines with a "text" field, e.g.
  // data/corpora/rewordings.jsonl); missing file: none.
  std::filesystem::path rewordings;
  // The language model of what people say (language_model.hpp), heard when the spoken shapes do
  // not fit, its n-best list checked against meaning. Off: the old fallback model of grammar
  // samples, heard only when no grammar reaches its end.
  bool everyday_model = true;
  LanguageModelSources model = with_default_templates();
  // A hypothesis of the n-best list that parses into grounded frames is taken over the best one
  // when its path score per frame is at most this much lower (pocketsphinx's log units).
  double meaning_margin = 40.0;
  // The taken hypothesis's frames must be those of at least this share of the n-best hypotheses
  // that make frames; else the robot asks for the command again. 0.6 served one in eight more
  // everyday requests, but acted on as many more wrongly as it served in other voices (en-gb,
  // en-us+f3), and on an unknown place or name taken for a known one (docs/voice.md, fifth session).
  double min_agreement = 0.8;
  // Act on the words of a spoken shape that fits the audio badly when the language model's
  // hypotheses make no command (else ask for the command again).
  bool act_on_misfit_shapes = false;
};

// The ask-back decision for a parse of heard words. The questions come from the language file
// ("repeat" and "confirm" under questions, "{thing}" filled in), in English when it has none.
// With a lexicon, a person's name is asked about without an article ("Did you say Robin?"), and
// a verb heard with a confidence below word_threshold, or another word that shapes the command
// below structure_word_threshold, has the command asked again.
[[nodiscard]] AskBack decide_ask_back(const Hearing& hearing, const language::ParseResult& parse,
                                      const language::LanguageFile& language,
                                      const language::Lexicon* lexicon = nullptr, double word_threshold = 0.0,
                                      double structure_word_threshold = 0.0);

class Listener {
 public:
  Listener(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
           const ListenerOptions& options = {});

  [[nodiscard]] Understanding listen(const Audio& audio);
  // Understanding of words already heard (by this listener's recogniser or any other).
  [[nodiscard]] Understanding understand(Hearing hearing) const;
  // Of a hearing's alternatives, the first that parses into grounded frames (ok, no guessed word)
  // within meaning_margin of its own search's best; else the first that parses at all; else the
  // best. Shapes that fit only just (their words first, the language model's list after them) are
  // taken, or asked again when the model makes only other frames.
  [[nodiscard]] Understanding understand_best(Hearing hearing) const;

  [[nodiscard]] const SpeechGrammar& grammar() const { return grammar_; }
  [[nodiscard]] Recognizer& recognizer() { return *recognizer_; }
  [[nodiscard]] const language::Parser& parser() const { return parser_; }

 private:
  language::LanguageFile language_;
  language::Parser parser_;
  SpeechGrammar grammar_;
  std::unique_ptr<Recognizer> recognizer_;
  double threshold_;
  double deciding_word_threshold_;
  double structure_word_threshold_;
  double meaning_margin_;
  double min_agreement_;
  bool act_on_misfit_shapes_;
};

// The "text" of every JSON line of a corpus (rewordings for the n-gram model), tokenised as the
// parser does. Throws LoadError, naming the line, for a file that cannot be read or a line
// without a text (errand/common/corpus.hpp): a model is never built from part of a corpus.
[[nodiscard]] std::vector<std::string> corpus_sentences(const std::filesystem::path& jsonl);

}  // namespace errand::voice
