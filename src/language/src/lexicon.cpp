#include "errand/language/lexicon.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "errand/common/edit_distance.hpp"
#include "errand/common/text.hpp"

namespace errand::language {

std::vector<std::string> tokenize(std::string_view text) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(std::move(word));
    word.clear();
  };
  for (char raw : text) {
    auto c = static_cast<unsigned char>(raw);
    if (std::isalnum(c) != 0) {
      word += static_cast<char>(std::tolower(c));
    } else if (c == '\'' || c == '`') {
      // "team's" -> "teams", "i'd" -> "id": the language file spells contractions that way.
    } else if (c == ',' || c == ':' || c == '.' || c == ';' || c == '!' || c == '?') {
      flush();
      const char* mark = (c == ',' || c == ':') ? "," : ".";
      if (words.empty() || (words.back() != "," && words.back() != ".")) words.emplace_back(mark);
      else if (mark[0] == '.') words.back() = ".";
    } else if (c >= 0x80) {
      // Bytes of UTF-8 letters (or of binary input) stay part of the word: such a word is simply
      // unknown, and is reported as not understood.
      word += static_cast<char>(c);
    } else {
      flush();
    }
  }
  flush();
  return words;
}

std::string soundex(std::string_view word) {
  auto code = [](char c) -> char {
    switch (c) {
      case 'b': case 'f': case 'p': case 'v': return '1';
      case 'c': case 'g': case 'j': case 'k': case 'q': case 's': case 'x': case 'z': return '2';
      case 'd': case 't': return '3';
      case 'l': return '4';
      case 'm': case 'n': return '5';
      case 'r': return '6';
      case 'h': case 'w': return '-';  // transparent
      default: return '0';             // vowels separate equal codes
    }
  };
  std::string key;
  char last = 0;
  for (char raw : word) {
    char c = static_cast<char>(std::tolower(static_cast<unsigned char>(raw)));
    if (c < 'a' || c > 'z') continue;
    char digit = code(c);
    if (key.empty()) {
      key += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      last = digit;
      continue;
    }
    if (digit == '-') continue;
    if (digit != '0' && digit != last) key += digit;
    last = digit;
    if (key.size() == 4) break;
  }
  if (key.empty()) return key;
  while (key.size() < 4) key += '0';
  return key;
}

namespace {

std::vector<std::string> split(std::string_view phrase) { return split_words(phrase); }

// "raising their left arm" is also said with his, her, the, or no possessive at all.
std::vector<std::string> possessive_variants(const std::string& phrase) {
  std::vector<std::string> variants{phrase};
  auto words = split(phrase);
  auto at = std::find(words.begin(), words.end(), "their");
  if (at == words.end()) return variants;
  for (const char* other : {"his", "her", "the", "its", "a", ""}) {
    auto copy = words;
    copy[static_cast<std::size_t>(at - words.begin())] = other;
    std::string joined;
    for (const auto& w : copy) {
      if (w.empty()) continue;
      if (!joined.empty()) joined += ' ';
      joined += w;
    }
    variants.push_back(joined);
  }
  return variants;
}

}  // namespace

int Lexicon::intern(const std::string& word) {
  auto [it, inserted] = word_ids_.try_emplace(word, static_cast<int>(words_.size()));
  if (inserted) {
    words_.push_back(word);
    fuzzy_marked_.push_back(false);
  }
  return it->second;
}

void Lexicon::add(std::string_view phrase, Meaning meaning, bool correctable) {
  auto words = split(phrase);
  if (words.empty()) return;
  int node = 0;
  for (const auto& word : words) {
    int id = intern(word);
    if (correctable && word.size() >= 3 && !fuzzy_marked_[static_cast<std::size_t>(id)]) {
      fuzzy_marked_[static_cast<std::size_t>(id)] = true;
      fuzzy_words_.push_back({id, soundex(word)});
    }
    auto key = (static_cast<std::uint64_t>(node) << 32) | static_cast<std::uint32_t>(id);
    auto edge = edges_.find(key);
    if (edge == edges_.end()) {
      nodes_.emplace_back();
      edge = edges_.emplace(key, static_cast<int>(nodes_.size() - 1)).first;
    }
    node = edge->second;
  }
  auto& meanings = nodes_[static_cast<std::size_t>(node)].meanings;
  for (const auto& existing : meanings)
    if (existing.kind == meaning.kind && existing.value == meaning.value) return;
  meanings.push_back(std::move(meaning));
  ++phrase_count_;
}

Lexicon::Lexicon(const Vocabulary& vocabulary, const LanguageFile& language) : questions_(language.questions) {
  nodes_.emplace_back();  // the root
  auto entity = [&](WordKind kind, const std::string& name, const std::vector<std::string>& synonyms, Meaning meaning = {}) {
    meaning.kind = kind;
    meaning.value = normalize_name(name);
    add(meaning.value, meaning, true);
    for (const auto& synonym : synonyms) add(normalize_name(synonym), meaning, true);
  };
  for (const auto& room : vocabulary.rooms) entity(WordKind::room, room.name, room.synonyms);
  for (const auto& location : vocabulary.locations) {
    Meaning meaning;
    meaning.placeable = location.placeable;
    entity(WordKind::location, location.name, location.synonyms, meaning);
  }
  for (const auto& person : vocabulary.people) entity(WordKind::person_name, person.name, person.synonyms);
  for (const auto& category : vocabulary.categories) {
    Meaning meaning;
    entity(WordKind::category, category.singular, category.synonyms, meaning);
    meaning.kind = WordKind::category;
    meaning.value = normalize_name(category.singular);
    meaning.plural = true;
    for (const auto& plural : category.plurals) add(normalize_name(plural), meaning, true);
    // Plurals the vocabulary did not list ("foods" for a category named "food").
    add(english_plural(meaning.value), meaning, true);
    for (const auto& synonym : category.synonyms) add(english_plural(normalize_name(synonym)), meaning, true);
  }
  for (const auto& garment : vocabulary.garments) {
    Meaning meaning;
    entity(WordKind::garment, garment.singular, garment.synonyms, meaning);
    meaning.kind = WordKind::garment;
    meaning.value = normalize_name(garment.singular);
    meaning.plural = true;
    for (const auto& plural : garment.plurals) add(normalize_name(plural), meaning, true);
    add(english_plural(meaning.value), meaning, true);
    for (const auto& synonym : garment.synonyms) add(english_plural(normalize_name(synonym)), meaning, true);
  }
  auto attributes = [&](WordKind kind, const std::vector<AttributeEntry>& entries, const char* language_kind) {
    const auto extra = language.attribute_phrases.find(language_kind);
    for (const auto& entry : entries) {
      Meaning meaning;
      meaning.kind = kind;
      meaning.value = entry.id;
      std::vector<std::string> phrases = entry.phrases;
      phrases.push_back(normalize_name(entry.id));
      if (extra != language.attribute_phrases.end()) {
        auto more = extra->second.find(entry.id);
        if (more != extra->second.end()) phrases.insert(phrases.end(), more->second.begin(), more->second.end());
      }
      for (const auto& phrase : phrases)
        for (const auto& variant : possessive_variants(normalize_name(phrase))) add(variant, meaning, true);
    }
  };
  attributes(WordKind::gesture, vocabulary.gestures, "gesture");
  attributes(WordKind::pose, vocabulary.poses, "pose");
  attributes(WordKind::color, vocabulary.colors, "color");
  attributes(WordKind::topic, vocabulary.topics, "topic");

  // Objects last, once colours and garments are known: an object named "<colour> <garment>"
  // ("white shirt") also reads as clothing after "wearing".
  std::unordered_map<std::string, std::string> color_of, garment_of;
  for (const auto& color : vocabulary.colors) {
    color_of[normalize_name(color.id)] = color.id;
    for (const auto& phrase : color.phrases) color_of[normalize_name(phrase)] = color.id;
  }
  for (const auto& garment : vocabulary.garments) {
    garment_of[normalize_name(garment.singular)] = normalize_name(garment.singular);
    for (const auto& synonym : garment.synonyms) garment_of[normalize_name(synonym)] = normalize_name(garment.singular);
  }
  for (const auto& object : vocabulary.objects) {
    Meaning meaning;
    meaning.kind = WordKind::object;
    meaning.category = normalize_name(object.category);
    auto name = normalize_name(object.name);
    auto space = name.find(' ');
    if (space != std::string::npos) {
      auto color = color_of.find(name.substr(0, space));
      auto garment = garment_of.find(name.substr(space + 1));
      if (color != color_of.end() && garment != garment_of.end()) {
        meaning.clothing_color = color->second;
        meaning.clothing_garment = garment->second;
      }
    }
    entity(WordKind::object, object.name, object.synonyms, meaning);
    // "two apples", "both peaches": an object said in the plural, for quantities.
    Meaning plural = meaning;
    plural.value = normalize_name(object.name);
    plural.plural = true;
    if (!name.empty() && name.back() != 's') add(english_plural(name), plural, true);
    for (const auto& synonym : object.synonyms) {
      auto said = normalize_name(synonym);
      if (!said.empty() && said.back() != 's') add(english_plural(said), plural, true);
    }
  }

  auto words = [&](WordKind kind, const std::map<std::string, std::vector<std::string>>& lists, bool correctable) {
    for (const auto& [key, phrases] : lists) {
      Meaning meaning;
      meaning.kind = kind;
      meaning.value = key;
      for (const auto& phrase : phrases) add(phrase, meaning, correctable);
    }
  };
  words(WordKind::verb, language.verbs, true);
  words(WordKind::simple_task, language.simple_tasks, true);
  for (const auto& [task, phrases] : language.place_tasks) {
    Meaning meaning;
    meaning.kind = WordKind::simple_task;
    meaning.value = task;
    meaning.of_place = true;
    for (const auto& phrase : phrases) add(phrase, meaning, true);
  }
  words(WordKind::preposition, language.prepositions, false);
  words(WordKind::pronoun, language.pronouns, false);
  words(WordKind::property, language.properties, true);
  words(WordKind::info, language.info, true);
  words(WordKind::answer_kind, language.answer_kinds, true);
  words(WordKind::quantity, language.quantities, false);
  words(WordKind::number, language.numbers, false);
  words(WordKind::duration, language.durations, false);
  words(WordKind::ask, language.asking, false);
  static const std::vector<std::pair<std::string, WordKind>> roles{
      {"article", WordKind::article},         {"filler", WordKind::filler},       {"connective", WordKind::connective},
      {"person_noun", WordKind::person_noun}, {"object_noun", WordKind::object_noun}, {"wearing", WordKind::wearing},
      {"relative", WordKind::relative},       {"how_many", WordKind::how_many},   {"condition", WordKind::condition},
      {"negation", WordKind::negation},       {"otherwise", WordKind::otherwise}, {"number", WordKind::number},
      {"correction", WordKind::correction},   {"except", WordKind::except},       {"first", WordKind::order},
      {"before", WordKind::order},            {"after", WordKind::order},         {"arrival", WordKind::arrival},
      {"arrival_me", WordKind::arrival}};
  std::unordered_map<std::string, bool> plural_person;
  if (auto plurals = language.words.find("person_plural"); plurals != language.words.end())
    for (const auto& phrase : plurals->second) plural_person[phrase] = true;
  for (const auto& [role, kind] : roles) {
    auto list = language.words.find(role);
    if (list == language.words.end()) continue;
    for (const auto& phrase : list->second) {
      Meaning meaning;
      meaning.kind = kind;
      meaning.value = phrase;
      if (kind == WordKind::order) meaning.value = role;
      if (kind == WordKind::arrival) meaning.value = role == "arrival_me" ? "me" : "";
      meaning.plural = kind == WordKind::person_noun && plural_person.count(phrase) > 0;
      add(phrase, meaning, false);
    }
  }
  // Ordinary words that must never be taken for a misheard name.
  if (auto known = language.words.find("known_words"); known != language.words.end())
    for (const auto& word : known->second) intern(word);
}

int Lexicon::word_id(std::string_view word) const {
  auto it = word_ids_.find(std::string(word));
  return it == word_ids_.end() ? -1 : it->second;
}

LexiconMatch Lexicon::longest_match(const std::vector<int>& words, std::size_t pos) const {
  LexiconMatch best;
  int node = 0;
  for (std::size_t i = pos; i < words.size(); ++i) {
    if (words[i] < 0) break;
    auto key = (static_cast<std::uint64_t>(node) << 32) | static_cast<std::uint32_t>(words[i]);
    auto edge = edges_.find(key);
    if (edge == edges_.end()) break;
    node = edge->second;
    const auto& meanings = nodes_[static_cast<std::size_t>(node)].meanings;
    if (!meanings.empty()) {
      best.length = static_cast<int>(i - pos + 1);
      best.meanings = &meanings;
    }
  }
  return best;
}

std::optional<WordCorrection> Lexicon::correct(std::string_view word) const {
  if (word.size() < 4 || word.size() > 24) return std::nullopt;
  for (char c : word)
    if (std::isalpha(static_cast<unsigned char>(c)) == 0) return std::nullopt;
  const auto key = soundex(word);
  const int limit = word.size() >= 6 ? 2 : 1;
  int best_id = -1;
  double best_score = 0.0;
  for (const auto& candidate : fuzzy_words_) {
    const auto& known = words_[static_cast<std::size_t>(candidate.id)];
    if (known.size() + 2 < word.size() || word.size() + 2 < known.size()) continue;
    bool same_sound = candidate.soundex == key;
    // Only words are compared: a word of more than 64 letters is no name.
    const auto most = static_cast<std::size_t>(same_sound ? 2 : limit);
    if (word.size() > 64 || known.size() > 64) continue;
    const auto distance = edit_distance(std::string_view(word), std::string_view(known), most);
    if (distance > most) continue;
    // A word is rarely misheard in its first sound: differing first letters need the same key.
    if (!same_sound && known[0] != word[0]) continue;
    double score = 1.0 - static_cast<double>(distance) / static_cast<double>(std::max(word.size(), known.size()));
    if (same_sound) score = std::min(1.0, score + 0.1);
    if (score > best_score) {
      best_score = score;
      best_id = candidate.id;
    }
  }
  if (best_id < 0 || best_score < 0.6) return std::nullopt;
  return WordCorrection{words_[static_cast<std::size_t>(best_id)], std::min(0.99, best_score)};
}

std::string Lexicon::question(const std::string& slot, const std::string& thing) const {
  auto it = questions_.find(slot);
  std::string text = it == questions_.end() ? std::string() : it->second;
  if (text.empty()) {
    it = questions_.find("none");
    text = it == questions_.end() ? std::string() : it->second;
  }
  auto at = text.find("{thing}");
  if (at != std::string::npos) text.replace(at, 7, thing.empty() ? std::string("it") : thing);
  return text;
}

}  // namespace errand::language
