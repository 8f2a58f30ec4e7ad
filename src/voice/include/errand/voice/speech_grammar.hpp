#pragma once
// What the robot listens for: a grammar of the command shapes people use with a service robot
// (the RoboCup@Home GPSR generator's clauses: go to a place, take a thing from a place, bring it
// to a person, find a person wearing something in a room, tell a topic to someone, count things
// on a place, ...), built from a world's Vocabulary and the language file, so another world or
// another list of verbs changes what is listened for without any code change. The same grammar
// is written as JSGF for pocketsphinx, sampled into sentences for the fallback n-gram model, and
// lists every word for the pronunciation dictionary.

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"

namespace errand::voice {

// One piece of a rule's alternative: a word, or a reference to another rule; optional pieces
// may be left out.
struct GrammarSymbol {
  std::string name;  // word, or rule name when rule is true
  bool rule = false;
  bool optional = false;
  bool repeat = false;  // rule only: zero or more more times after the first (JSGF "*")
};

using GrammarAlternative = std::vector<GrammarSymbol>;

struct SpeechGrammar {
  std::map<std::string, std::vector<GrammarAlternative>> rules;
  // The broad grammar: every clause chain the parser understands.
  std::string top_rule = "command";
  // The shapes commands are usually said in (the language file's "spoken" section), listened
  // for first; empty when the language file has none.
  std::string shaped_rule;
  // A stable hash of everything the grammar was made from: the cache key of its files.
  std::string key;

  // The grammar of one top rule (default top_rule) in JSGF ("#JSGF V1.0; grammar errand;
  // public <command> = ..."), with only the rules it needs.
  [[nodiscard]] std::string to_jsgf(const std::string& top = {}) const;
  // Whether the rule (default top_rule) can say exactly these words.
  [[nodiscard]] bool accepts(const std::vector<std::string>& words, const std::string& top = {}) const;
  // Every word any rule can produce, sorted, without duplicates.
  [[nodiscard]] std::vector<std::string> words() const;
  // `count` random sentences of the grammar, reproducible for a seed.
  [[nodiscard]] std::vector<std::string> sample(std::size_t count, std::uint64_t seed) const;
  // The grammar without any alternative that needs one of these words (words nothing can
  // pronounce), and without rules left with nothing to say.
  [[nodiscard]] SpeechGrammar without_words(const std::set<std::string>& words) const;
};

struct GrammarOptions {
  // How many phrases of each language-file list (verb class, preposition, article, filler, ...)
  // the grammar listens for, first ones first: the language file lists the usual words first,
  // and every rarer synonym makes the usual ones easier to mishear. 0: all of them. World names
  // are never cut.
  std::size_t phrases_per_list = 6;
  // Listen for the language file's spoken shapes first (when it has them).
  bool shapes = true;
};

// The language file's spoken shapes are wrong: a reference to no rule errand knows.
class GrammarError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The command grammar of a world. Phrases are tokenised as the parser tokenises commands.
// Throws GrammarError when a spoken shape names a rule that is not there.
[[nodiscard]] SpeechGrammar make_speech_grammar(const language::Vocabulary& vocabulary,
                                                const language::LanguageFile& language,
                                                const GrammarOptions& options = {});

// A back-off trigram model in ARPA format (absolute discounting) over the sentences, each word a
// token; sentences are wrapped in <s> ... </s>. The vocabulary is exactly the sentences' words.
[[nodiscard]] std::string make_arpa_model(const std::vector<std::string>& sentences);

// FNV-1a 64 of the text, as 16 hex digits: stable across runs, machines and compilers.
[[nodiscard]] std::string stable_hash(const std::string& text);

}  // namespace errand::voice
