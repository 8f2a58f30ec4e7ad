#pragma once
// The lexicon: every phrase the parser knows, from the world's Vocabulary and the language file,
// in a trie over words so that multi-word names ("laundry trash bin", "raising their left arm")
// are found by longest match in time linear in the command's length. Words not in the lexicon
// but close to one that is (edit distance, Soundex key) are corrected with a confidence.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"

namespace errand::language {

enum class WordKind : std::uint8_t {
  room,
  location,
  object,
  category,
  person_name,
  gesture,
  pose,
  color,
  garment,
  topic,
  verb,          // value: verb class ("navigate", "grab", ...)
  simple_task,   // value: task name ("learn", ...)
  preposition,   // value: role ("to", "from", "on", "at", "of", "with", "for")
  pronoun,       // value: "it", "person", "me", "here", "there", "self"
  article,
  filler,
  connective,
  person_noun,
  object_noun,
  wearing,
  relative,
  how_many,      // "how many", "the number of": a question of quantity
  info,          // value: "name", "pose", "gesture"
  property,      // value: "biggest", ...
  answer_kind,   // value: "question", "quiz"
  condition,     // "if"
  negation,      // "cannot"
  otherwise,     // "otherwise", "or else"
  number,        // value: the number ("2", "30")
  // Version 2: everyday requests.
  quantity,      // value: "all" or a number >= 2 ("both", "a couple of", "every")
  duration,      // value: "second", "minute", "hour", "half" ("and a half")
  ask,           // value: "location", "contents", "presence" ("where is", "what is on", "is there")
  correction,    // "no", "sorry", "i mean": what follows replaces what was said before
  except,        // "but not", "except": the object after it must not be chosen
  order,         // value: "first" ("but first"), "before", "after" ("once you", "after you")
  arrival,       // value: "" ("comes", "shows up") or "me" ("i come back", "im back")
};

// True for the meanings a world gives names to (what a mishearing would swap for another).
[[nodiscard]] inline bool is_world_name(WordKind kind) {
  switch (kind) {
    case WordKind::room:
    case WordKind::location:
    case WordKind::object:
    case WordKind::category:
    case WordKind::person_name:
    case WordKind::gesture:
    case WordKind::pose:
    case WordKind::color:
    case WordKind::garment:
    case WordKind::topic:
      return true;
    default:
      return false;
  }
}

struct Meaning {
  WordKind kind{};
  std::string value;     // canonical name or id
  std::string category;  // object: its category
  bool plural = false;   // category, garment, person noun
  bool placeable = false;
  bool of_place = false;  // simple_task: said of one place or of where the robot is ("open the door")
  // An object whose name is also "<color> <garment>" ("white shirt"): that clothing reading.
  std::string clothing_color;
  std::string clothing_garment;
};

struct LexiconMatch {
  int length = 0;  // words matched; 0 when none
  const std::vector<Meaning>* meanings = nullptr;
};

struct WordCorrection {
  std::string word;
  double confidence = 0.0;
};

class Lexicon {
 public:
  Lexicon(const Vocabulary& vocabulary, const LanguageFile& language);

  // Word id of a known word, or -1.
  [[nodiscard]] int word_id(std::string_view word) const;
  // The longest phrase starting at words[pos] (ids from word_id), with all its meanings.
  [[nodiscard]] LexiconMatch longest_match(const std::vector<int>& words, std::size_t pos) const;
  // The known content word (name, attribute or verb word) closest to an unknown word, if it is
  // close enough to be a mishearing of it.
  [[nodiscard]] std::optional<WordCorrection> correct(std::string_view word) const;

  // True for a word of a name, attribute or verb (what corrections may produce).
  [[nodiscard]] bool correctable(std::string_view word) const {
    int id = word_id(word);
    return id >= 0 && fuzzy_marked_[static_cast<std::size_t>(id)];
  }
  [[nodiscard]] const std::string& word(int id) const { return words_[static_cast<std::size_t>(id)]; }
  [[nodiscard]] std::string question(const std::string& slot, const std::string& thing = "") const;
  [[nodiscard]] std::size_t phrase_count() const { return phrase_count_; }

 private:
  int intern(const std::string& word);
  void add(std::string_view phrase, Meaning meaning, bool correctable = false);

  struct Node {
    std::vector<Meaning> meanings;
  };
  std::unordered_map<std::string, int> word_ids_;
  std::vector<std::string> words_;
  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, int> edges_;  // (node << 32 | word) -> child node
  struct FuzzyWord {
    int id;
    std::string soundex;
  };
  std::vector<FuzzyWord> fuzzy_words_;
  std::vector<bool> fuzzy_marked_;
  std::map<std::string, std::string> questions_;
  std::size_t phrase_count_ = 0;
};

// Lower-case words of a command: letters and digits; apostrophes dropped ("team's" -> "teams");
// '-', '_' and other symbols split words; sentence punctuation (, . ; : ! ?) becomes the word ",".
[[nodiscard]] std::vector<std::string> tokenize(std::string_view text);

// American Soundex key ("robert" -> "R163"), the phonetic key for misheard words.
[[nodiscard]] std::string soundex(std::string_view word);

}  // namespace errand::language
