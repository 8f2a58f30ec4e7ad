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

// Parses the heard words as a command. A name phrase's confidence is that of its least sure
// word; phrases below `threshold` become corrections as described above. Words the lexicon
// does not know are left to the parser's own misheard-word handling.
[[nodiscard]] inline ParseResult parse_heard(const Parser& parser, const std::vector<ConfidentWord>& heard,
                                             double threshold = 0.5) {
  std::string text;
  for (const auto& w : heard) text += (text.empty() ? "" : " ") + w.word;
  ParseResult result = parser.parse(text);
  const Lexicon& lexicon = parser.lexicon();
  std::vector<int> ids;
  ids.reserve(heard.size());
  for (const auto& w : heard) ids.push_back(lexicon.word_id(w.word));
  for (std::size_t pos = 0; pos < heard.size();) {
    if (ids[pos] < 0) {
      ++pos;
      continue;
    }
    auto match = lexicon.longest_match(ids, pos);
    if (match.length <= 0 || match.meanings == nullptr) {
      ++pos;
      continue;
    }
    auto end = pos + static_cast<std::size_t>(match.length);
    bool names = std::any_of(match.meanings->begin(), match.meanings->end(),
                             [](const Meaning& m) { return is_world_name(m.kind); });
    if (names) {
      double least = 1.0;
      std::string phrase;
      for (std::size_t i = pos; i < end; ++i) {
        least = std::min(least, heard[i].confidence);
        phrase += (phrase.empty() ? "" : " ") + heard[i].word;
      }
      if (least < threshold) {
        result.corrections.push_back(Correction{phrase, phrase, least});
        result.confidence = std::min(result.confidence, least);
      }
    }
    pos = end;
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
  std::vector<int> ids;
  ids.reserve(heard.size());
  for (const auto& word : heard) ids.push_back(lexicon.word_id(word));
  std::set<std::string> values;
  std::vector<std::string> texts;
  for (const auto& step : result.steps) detail::collect_strings(to_json(step), values, texts);
  for (std::size_t pos = 0; pos < heard.size();) {
    auto match = ids[pos] < 0 ? LexiconMatch{} : lexicon.longest_match(ids, pos);
    if (match.length <= 0 || match.meanings == nullptr) {
      ++pos;
      continue;
    }
    const auto end = pos + static_cast<std::size_t>(match.length);
    std::string phrase;
    for (std::size_t i = pos; i < end; ++i) phrase += (phrase.empty() ? "" : " ") + heard[i];
    pos = end;
    bool name = false, held = false;
    for (const auto& meaning : *match.meanings) {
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

// "a" or "an" heard before a name said only in the plural ("grab a drinks from the cabinet"):
// people do not say it, a recogniser does, when it fits "all the drinks" into the words it knows.
// Each is returned as heard ("a drinks").
[[nodiscard]] inline std::vector<std::string> articles_that_disagree(const Lexicon& lexicon,
                                                                     const std::vector<std::string>& heard) {
  std::vector<std::string> found;
  std::vector<int> ids;
  ids.reserve(heard.size());
  for (const auto& word : heard) ids.push_back(lexicon.word_id(word));
  auto match_at = [&](std::size_t pos) { return ids[pos] < 0 ? LexiconMatch{} : lexicon.longest_match(ids, pos); };
  for (std::size_t pos = 0; pos + 1 < heard.size();) {
    const auto here = match_at(pos);
    const auto length = static_cast<std::size_t>(std::max(here.length, 1));
    // Only "a" said as a word of its own: not inside "a couple of", "a single" or a name.
    const bool article = length == 1 && (heard[pos] == "a" || heard[pos] == "an");
    pos += length;
    if (!article || pos >= heard.size()) continue;
    auto next = match_at(pos);
    if (next.length <= 0 || next.meanings == nullptr) continue;
    bool plural = false, singular = false;
    for (const auto& meaning : *next.meanings) {
      if (!is_world_name(meaning.kind)) continue;
      (meaning.plural ? plural : singular) = true;
    }
    if (!plural || singular) continue;
    std::string said = heard[pos - 1];
    for (std::size_t i = pos; i < pos + static_cast<std::size_t>(next.length); ++i) said += " " + heard[i];
    found.push_back(std::move(said));
  }
  return found;
}

}  // namespace errand::language
