#pragma once
// Parsing what a speech recogniser heard: the words plus how sure the recogniser is of each.
// A world name (room, location, object, category, person name, attribute) heard with a
// confidence below the threshold is treated like a misheard word: it is reported in
// ParseResult::corrections (heard and taken_for the same word, with the recogniser's confidence)
// and lowers ParseResult::confidence, so that whoever acts on the frames can ask back ("Did you
// say the sponge?") instead of acting on a guess. Header-only so that it adds nothing to the
// language library's build.

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "errand/language/json.hpp"
#include "errand/language/parser.hpp"

namespace errand::language {

struct ConfidentWord {
  std::string word;
  double confidence = 1.0;  // 0..1
};

namespace detail {

// One lexicon phrase of heard words ("cooking table"), or one word the lexicon does not know
// (meanings null): heard words read phrase by phrase, longest first, as the parser reads them.
struct HeardPhrase {
  std::size_t begin = 0, end = 0;
  const std::vector<Meaning>* meanings = nullptr;
};

inline std::vector<HeardPhrase> heard_phrases(const Lexicon& lexicon, const std::vector<std::string>& heard) {
  std::vector<int> ids;
  ids.reserve(heard.size());
  for (const auto& word : heard) ids.push_back(lexicon.word_id(word));
  std::vector<HeardPhrase> phrases;
  for (std::size_t pos = 0; pos < heard.size();) {
    auto match = ids[pos] < 0 ? LexiconMatch{} : lexicon.longest_match(ids, pos);
    const bool known = match.length > 0 && match.meanings != nullptr;
    const std::size_t end = pos + (known ? static_cast<std::size_t>(match.length) : 1);
    phrases.push_back({pos, end, known ? match.meanings : nullptr});
    pos = end;
  }
  return phrases;
}

inline std::string words_of(const std::vector<std::string>& heard, const HeardPhrase& phrase) {
  std::string said;
  for (std::size_t i = phrase.begin; i < phrase.end; ++i) said += (said.empty() ? "" : " ") + heard[i];
  return said;
}

}  // namespace detail

// Parses the heard words as a command. A name phrase's confidence is that of its least sure
// word; phrases below `threshold` become corrections as described above. Words the lexicon
// does not know are left to the parser's own misheard-word handling.
[[nodiscard]] inline ParseResult parse_heard(const Parser& parser, const std::vector<ConfidentWord>& heard,
                                             double threshold = 0.5) {
  std::string text;
  std::vector<std::string> words;
  words.reserve(heard.size());
  for (const auto& w : heard) {
    text += (text.empty() ? "" : " ") + w.word;
    words.push_back(w.word);
  }
  ParseResult result = parser.parse(text);
  for (const auto& phrase : detail::heard_phrases(parser.lexicon(), words)) {
    if (phrase.meanings == nullptr) continue;
    bool names = std::any_of(phrase.meanings->begin(), phrase.meanings->end(),
                             [](const Meaning& m) { return is_world_name(m.kind); });
    if (!names) continue;
    double least = 1.0;
    for (std::size_t i = phrase.begin; i < phrase.end; ++i) least = std::min(least, heard[i].confidence);
    if (least < threshold) {
      const auto said = detail::words_of(words, phrase);
      result.corrections.push_back(Correction{said, said, least});
      result.confidence = std::min(result.confidence, least);
    }
  }
  return result;
}

namespace detail {

inline void collect_strings(const nlohmann::ordered_json& value, std::set<std::string>& names,
                            std::vector<std::string>& texts) {
  if (value.is_string()) {
    names.insert(value.get<std::string>());
    texts.push_back(" " + value.get<std::string>() + " ");
  } else if (value.is_array() || value.is_object()) {
    for (const auto& item : value) collect_strings(item, names, texts);
  }
}

}  // namespace detail

// The world names heard ("the cooking table", "plate") that no step of the parse holds: neither
// as a value of a frame, nor (for an object) by its category, nor inside words a step says. A
// parse that leaves out a name it heard rests on the other words alone: "tail the person at the
// dishwasher but over the person at the cooking table" is no command about the cooking table.
// Empty when the words say no to something or correct themselves ("don't ...", "no, the pepsi",
// "but not the milk"): what they leave out is then what was said no to.
[[nodiscard]] inline std::vector<std::string> names_left_out(const Lexicon& lexicon, const std::vector<std::string>& heard,
                                                             const ParseResult& result) {
  std::vector<std::string> left_out;
  if (!result.ok || result.steps.empty()) return left_out;
  std::set<std::string> values;
  std::vector<std::string> texts;
  for (const auto& step : result.steps) detail::collect_strings(to_json(step), values, texts);
  for (const auto& heard_phrase : detail::heard_phrases(lexicon, heard)) {
    if (heard_phrase.meanings == nullptr) continue;
    const auto phrase = detail::words_of(heard, heard_phrase);
    bool name = false, held = false;
    for (const auto& meaning : *heard_phrase.meanings) {
      if (meaning.kind == WordKind::negation || meaning.kind == WordKind::correction ||
          meaning.kind == WordKind::except)
        return {};
      if (!is_world_name(meaning.kind)) continue;
      name = true;
      held = held || values.count(meaning.value) > 0 || (!meaning.category.empty() && values.count(meaning.category) > 0) ||
             (!meaning.clothing_color.empty() && values.count(meaning.clothing_color) > 0);  // "a white shirt" worn
    }
    held = held || std::any_of(texts.begin(), texts.end(),
                               [&](const std::string& text) { return text.find(" " + phrase + " ") != std::string::npos; });
    if (name && !held) left_out.push_back(phrase);
  }
  return left_out;
}

// "a" or "an" heard before a name said only in the plural ("grab a drinks from the cabinet") or
// before a person's name ("spot a angel"), or
// "both" ("both the", "both of") before one said only in the singular ("put both milk in the dishwasher")
// or before "a" ("anything both a soju", heard for "anything but the soju"):
// people do not say it, a recogniser does, when it fits "all the drinks" or "both of them" into
// the words it knows. Each is returned as heard ("a drinks").
[[nodiscard]] inline std::vector<std::string> articles_that_disagree(const Lexicon& lexicon,
                                                                     const std::vector<std::string>& heard) {
  std::vector<std::string> found;
  const auto phrases = detail::heard_phrases(lexicon, heard);
  for (std::size_t i = 0; i + 1 < phrases.size(); ++i) {
    // Only "a" said as a word of its own: not inside "a couple of", "a single" or a name.
    const auto& first = phrases[i];
    const std::string said = detail::words_of(heard, first);
    const bool of_one = said == "a" || said == "an";
    // "both of milk" too, heard for "both of them".
    const bool of_two = said == "both" || said == "both the" || said == "both of" || said == "both of the";
    const auto& next = phrases[i + 1];
    const std::string next_said = detail::words_of(heard, next);
    // "both a soju": never said; "both a coke and a pepsi" is.
    const bool and_follows = std::find(heard.begin() + static_cast<std::ptrdiff_t>(next.end), heard.end(), "and") != heard.end();
    // "both some milk" (heard for "both of them") is never said either.
    if (of_two && (next_said == "some" || ((next_said == "a" || next_said == "an") && !and_follows))) {
      found.push_back(said + " " + next_said);
      continue;
    }
    if ((!of_one && !of_two) || next.meanings == nullptr) continue;
    // "spot a angel" (heard for "follow angel"): a person is not "a" anyone.
    const bool only_a_person = std::all_of(next.meanings->begin(), next.meanings->end(),
                                           [](const Meaning& m) { return m.kind == WordKind::person_name; });
    if (of_one && only_a_person) {
      found.push_back(said + " " + next_said);
      continue;
    }
    bool plural = false, singular = false;
    for (const auto& meaning : *next.meanings) {
      if (!is_world_name(meaning.kind)) continue;
      (meaning.plural ? plural : singular) = true;
    }
    // A name said in the singular that ends in "s" ("cornflakes") is its plural too.
    const bool ends_in_s = !next_said.empty() && next_said.back() == 's';
    if (of_one ? plural && !singular : singular && !plural && !ends_in_s)
      found.push_back(said + " " + next_said);
  }
  return found;
}

}  // namespace errand::language
