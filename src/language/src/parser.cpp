// errand's command parser. A command goes through four stages, each linear in its length:
//  1. words: tokenize, correct misheard words against the lexicon (bounded number of attempts);
//  2. items: longest-match segmentation over the lexicon trie, every phrase with all meanings;
//  3. clauses: split on connectives, sentence punctuation and on a second verb;
//  4. frames: each clause's verb class plus the kinds of its arguments (person, object, place,
//     topic, ...) chooses the task; prepositions choose the slots; pronouns resolve against the
//     steps already built. Conditions ("if you cannot find X, ...") fill Frame::otherwise.
#include "errand/language/parser.hpp"

#include <algorithm>
#include <list>
#include <map>
#include <optional>
#include <set>

#include "errand/common/text.hpp"
#include "errand/language/heard.hpp"
#include "errand/language/json.hpp"
#include "readers/reader.hpp"

namespace errand::language {
namespace reading {

class Run {
 public:
  Run(const Lexicon& lexicon, std::string_view text) : lexicon_(lexicon) { result_.text = std::string(text); }

  ParseResult parse();

 private:
  friend class ClauseBuilder;
  void make_items(const std::vector<std::string>& words);
  [[nodiscard]] bool explained(const std::string& word) const;
  void apply_corrections();
  bool apply_correction(std::size_t marker, std::size_t& resume);
  bool retell_tail(std::size_t marker, std::size_t r0, std::size_t r1, std::size_t& resume);
  bool retell_request(std::size_t marker, std::size_t r0, std::size_t head, std::size_t& resume);
  // After a correction: where the rest of the command goes on. "..., sorry, their right arm, in
  // the living room": the pause before a preposition goes, so the place still belongs to it.
  [[nodiscard]] std::size_t rest_after(std::size_t r1) const {
    bool continues = r1 + 1 < items_.size() && items_[r1].comma && items_[r1 + 1].has(WordKind::preposition) &&
                     !items_[r1 + 1].has(WordKind::verb);
    return continues ? r1 + 1 : r1;
  }
  [[nodiscard]] int slot_kind(std::size_t i) const;
  std::vector<Clause> make_clauses();
  void note_unused_verbs(const std::vector<Clause>& clauses);
  void note_names_unused(const std::vector<Clause>& clauses);
  void note_person_unsaid();
  void note_question_unanswered();
  void note_repeated_grab();
  [[nodiscard]] bool lies_where_it_is(std::size_t i) const;
  [[nodiscard]] bool narrows_place_before(std::size_t i) const;
  [[nodiscard]] bool said_as_one(std::size_t i) const;
  void note_condition_without_consequence();
  void note_time_unused(const Clause& clause, const std::vector<Frame>& steps, std::size_t start);
  void note_negation_unused(const Clause& clause);
  void note_count_unsaid(const Clause& clause, const std::vector<Frame>& steps, std::size_t start);
  void says_no_to_nothing(const Clause& clause);
  [[nodiscard]] std::string said(std::size_t first, std::size_t last) const;
  void refuse(const std::string& error, const std::string& question, const std::string& thing = "");
  bool connective_ends_clause(std::size_t i) const;
  bool says_no_to_what_follows(const Clause& clause, std::size_t i) const;
  // A verb that starts a task where it stands: not a word that also names a person, a thing or a
  // place, which the arguments read instead.
  [[nodiscard]] bool starts_task(std::size_t i) const {
    const auto& item = items_[i];
    return (item.has(WordKind::verb) || item.has(WordKind::simple_task)) && !item.has(WordKind::person_name) &&
           !item.is_thing() && !item.is_place();
  }
  bool continues_person(std::size_t i) const;
  [[nodiscard]] static bool any_meaning_names_a_task(const Item& item) {
    for (const auto& meaning : *item.meanings)
      if (meaning.kind == WordKind::verb && verb_class(meaning.value) != nullptr && verb_class(meaning.value)->names_a_task)
        return true;
    return false;
  }
  // A verb said as a doing ("following"), as in "stop following me".
  [[nodiscard]] bool names_a_doing(std::size_t i) const {
    // "going", "taking", not 'bring': the word before "ing" has a vowel.
    const auto& surface = items_[i].surface;
    if (!starts_task(i) || surface.find(' ') != std::string::npos || !surface.ends_with("ing")) return false;
    return surface.substr(0, surface.size() - 3).find_first_of("aeiouy") != std::string::npos;
  }
  bool ends_condition(const Clause& clause, std::size_t first, std::size_t at) const;
  bool ends_arrival(const Clause& clause, std::size_t first, std::size_t at) const;
  std::size_t parse_args(Clause& clause, std::size_t i, std::size_t end);
  std::size_t parse_person(std::size_t i, std::size_t end, PersonRef& person, bool& plural);
  std::size_t parse_place_after(std::size_t i, std::size_t end, Place& place) const;
  bool looks_like_clothing(std::size_t i, std::size_t end) const;
  std::size_t parse_clothing(std::size_t i, std::size_t end, PersonRef& person) const;
  std::size_t skip_glue(std::size_t i, std::size_t end) const {
    while (i < end && items_[i].is_glue() && !items_[i].is_place() && !items_[i].is_thing() &&
           !items_[i].has(WordKind::person_noun))
      ++i;
    return i;
  }
  void missing(const Clause& clause, const std::string& slot, const std::string& what, const std::string& thing = "");

  const Lexicon& lexicon_;
  ParseResult result_;
  std::vector<Item> items_;
  std::vector<std::string> words_;
  bool failed_ = false;
  std::string person_by_person_;  // "next to jane": a person said to be where another person is
  // Numbers said in digits; a list, so that items keep pointing at them, and nothing is
  // allocated for the many commands without digits.
  std::list<std::vector<Meaning>> made_meanings_;
  std::map<std::string, WordCorrection> unsure_;    // word -> a name it may be, too unsure to take
  bool declined_ = false;                           // a request said not to be done
};

// A fuzzy correction below this confidence is asked back ("Did you mean ...?"), not taken.
constexpr double sure_correction = 0.75;

// True when an unknown word is an ordinary form of a word errand knows ("greeted", "cups",
// "gone" for "go"): such a word is not a misheard name, so it is never corrected to one.
bool Run::explained(const std::string& word) const {
  auto known = [&](const std::string& stem) { return stem.size() >= 2 && lexicon_.word_id(stem) >= 0; };
  auto ends = [&](const char* suffix) {
    std::string_view tail(suffix);
    return word.size() > tail.size() + 1 && word.compare(word.size() - tail.size(), tail.size(), tail) == 0;
  };
  auto cut = [&](std::size_t n) { return word.substr(0, word.size() - n); };
  if (ends("ing") && (known(cut(3)) || known(cut(3) + "e"))) return true;
  if (ends("ed") && (known(cut(2)) || known(cut(1)))) return true;
  if (ends("es") && known(cut(2))) return true;
  if (ends("s") && known(cut(1))) return true;
  if (ends("ly") && known(cut(2))) return true;
  return false;
}

void Run::make_items(const std::vector<std::string>& words) {
  std::vector<int> ids;
  ids.reserve(words.size());
  words_ = words;
  // A name heard as two words ("bell pepper" for "bellpepper", "dish washer"): join them when
  // the joined word is known and a part is not.
  for (std::size_t i = 0; i + 1 < words_.size(); ++i) {
    if (words_[i] == "," || words_[i] == "." || words_[i + 1] == "," || words_[i + 1] == ".") continue;
    if (lexicon_.word_id(words_[i]) >= 0 && lexicon_.word_id(words_[i + 1]) >= 0) continue;
    auto joined = words_[i] + words_[i + 1];
    if (joined.size() > 40 || lexicon_.word_id(joined) < 0 || !lexicon_.correctable(joined)) continue;
    result_.corrections.push_back({words_[i] + " " + words_[i + 1], joined, 0.9});
    result_.confidence = std::min(result_.confidence, 0.9);
    words_[i] = joined;
    words_.erase(words_.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  }
  int attempts = 0;
  for (auto& word : words_) {
    int id = (word == "," || word == ".") ? -1 : lexicon_.word_id(word);
    bool digits = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (id < 0 && !digits && word.size() > 3 && word.back() == 's') {
      // "charlies question": a name with its possessive "'s" (the apostrophe is dropped).
      auto stem = word.substr(0, word.size() - 1);
      if (lexicon_.correctable(stem)) {
        word = stem;
        id = lexicon_.word_id(word);
      }
    }
    if (id < 0 && !digits && word != "," && word != "." && attempts < 32 && !explained(word)) {
      ++attempts;
      if (auto fix = lexicon_.correct(word)) {
        if (fix->confidence < sure_correction) {
          unsure_[word] = *fix;  // asked back if the word is where a name must be
        } else {
          result_.corrections.push_back({word, fix->word, fix->confidence});
          result_.confidence = std::min(result_.confidence, fix->confidence);
          word = fix->word;
          id = lexicon_.word_id(word);
        }
      }
    }
    ids.push_back(id);
  }
  for (std::size_t pos = 0; pos < words_.size();) {
    Item item;
    item.begin = pos;
    const auto& word = words_[pos];
    bool digits = !word.empty() && word.size() <= 6 && ids[pos] < 0 &&
                  std::all_of(word.begin(), word.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (word == "," || word == ".") {
      item.comma = word == ",";
      item.full_stop = !item.comma;
      item.end = pos + 1;
    } else if (digits) {
      Meaning number;
      number.kind = WordKind::number;
      number.value = std::to_string(std::stol(word));
      made_meanings_.push_back({number});
      item.meanings = &made_meanings_.back();
      item.end = pos + 1;
    } else {
      auto match = lexicon_.longest_match(ids, pos);
      item.end = pos + static_cast<std::size_t>(std::max(match.length, 1));
      item.meanings = match.meanings;
    }
    for (std::size_t i = item.begin; i < item.end; ++i) {
      if (!item.surface.empty()) item.surface += ' ';
      item.surface += words_[i];
    }
    pos = item.end;
    items_.push_back(std::move(item));
  }
  apply_corrections();
}

// What role a word fills, for matching a correction to what it corrects: 1 a thing, 2 a place,
// 3 a person, 4 a topic, 5 a number, 6 a gesture, 7 a pose, 8 clothing, 9 a property; 0 none.
int Run::slot_kind(std::size_t i) const {
  const auto& item = items_[i];
  if (item.is_thing() && !item.has(WordKind::person_name)) return 1;
  if (item.is_place() && !item.has(WordKind::person_name)) return 2;
  if (item.has(WordKind::person_name) || item.has(WordKind::person_noun)) return 3;
  if (item.has(WordKind::topic)) return 4;
  if (item.number() >= 0) return 5;
  if (item.has(WordKind::gesture)) return 6;
  if (item.has(WordKind::pose)) return 7;
  if (item.has(WordKind::color) || item.has(WordKind::garment)) return 8;
  if (item.has(WordKind::property)) return 9;
  return 0;
}

// "bring me the coke, no, the pepsi": the words after a correction marker replace the latest
// words of the same role before it ("from the cabinet. No, from the refrigerator"), so the
// command reads as if said right the first time. Returns false when nothing matches.
bool Run::apply_correction(std::size_t marker, std::size_t& resume) {
  const std::size_t n = items_.size();
  std::size_t r0 = marker;
  while (r0 < n && (items_[r0].has(WordKind::correction) || items_[r0].comma)) ++r0;
  std::size_t r1 = r0;
  while (r1 < n && !items_[r1].boundary() && !items_[r1].has(WordKind::correction) &&
         !(items_[r1].has(WordKind::connective) && !items_[r1].has(WordKind::verb)))
    ++r1;
  // The replacement's head: its first word with a role, after articles, prepositions and "not".
  std::size_t head = r0, preposition = n;
  while (head < r1 && slot_kind(head) == 0) {
    const auto& item = items_[head];
    if (item.has(WordKind::preposition) && preposition == n) preposition = head;
    bool skippable = item.is_glue() || item.has(WordKind::preposition) || item.has(WordKind::negation) ||
                     item.has(WordKind::except) || item.has(WordKind::pronoun);
    if (!skippable) return retell_request(marker, r0, head, resume) || retell_tail(marker, r0, r1, resume);
    ++head;
  }
  if (head >= r1) return retell_tail(marker, r0, r1, resume);
  const std::size_t first_head = head;
  int kind = slot_kind(head);
  auto preposition_before = [&](std::size_t t) -> std::size_t {
    std::size_t k = t;
    while (k > 0 && items_[k - 1].is_glue() && !items_[k - 1].has(WordKind::preposition)) --k;
    return k > 0 && items_[k - 1].has(WordKind::preposition) ? k - 1 : n;
  };
  std::size_t target = n, fallback = n;
  for (std::size_t t = marker; t-- > 0;) {
    if (slot_kind(t) != kind) continue;
    if (fallback == n) fallback = t;
    if (preposition == n) break;
    auto p = preposition_before(t);
    if (p != n && items_[p].value(WordKind::preposition) == items_[preposition].value(WordKind::preposition)) {
      target = t;
      break;
    }
  }
  if (target == n) target = fallback;
  if (target == n && kind == 5) {
    // "bring me a coke. No wait, two cokes": a number that corrects the thing it counts.
    std::size_t counted = head + 1;
    while (counted < r1 && slot_kind(counted) == 0 && items_[counted].is_glue()) ++counted;
    if (counted < r1 && slot_kind(counted) == 1) {
      for (std::size_t t = marker; t-- > 0;)
        if (slot_kind(t) == 1) {
          target = t;
          break;
        }
      head = counted;  // the thing is what the replacement's words after the number match
    }
  }
  if (target == n) return false;
  // The replacement says the whole phrase again ("five minutes, make that two minutes"): the
  // words after the target that match the replacement's words after its head go too.
  std::size_t target_end = target + 1;
  for (std::size_t k = head + 1; k < r1 && target_end < marker; ++k, ++target_end) {
    const auto& said = items_[k];
    const auto& old = items_[target_end];
    bool same = (said.has(WordKind::duration) && old.has(WordKind::duration)) ||
                (slot_kind(k) != 0 && slot_kind(k) == slot_kind(target_end));
    if (!same) break;
  }
  std::size_t target_begin = target, replacement_begin = std::min(head, first_head);
  if (preposition != n) {
    auto p = preposition_before(target);
    if (p != n) target_begin = p;
    replacement_begin = preposition;
  }
  std::size_t kept_end = marker;
  if (kept_end > target_end && items_[kept_end - 1].boundary()) --kept_end;  // the pause before "no"
  std::vector<Item> spliced;
  spliced.reserve(n);
  for (std::size_t i = 0; i < target_begin; ++i) spliced.push_back(items_[i]);
  for (std::size_t i = replacement_begin; i < r1; ++i) spliced.push_back(items_[i]);
  for (std::size_t i = target_end; i < kept_end; ++i) spliced.push_back(items_[i]);
  for (std::size_t i = rest_after(r1); i < n; ++i) spliced.push_back(items_[i]);
  items_ = std::move(spliced);
  resume = std::max<std::size_t>(1, target_begin);
  return true;
}

// "raising their left arm, sorry, their right arm": the correction says the end of an earlier
// phrase again. The earlier phrase with its last words replaced must be a phrase errand knows.
bool Run::retell_tail(std::size_t marker, std::size_t r0, std::size_t r1, std::size_t& resume) {
  std::vector<std::string> said;
  for (std::size_t i = r0; i < r1; ++i)
    for (const auto& word : split_words(items_[i].surface)) said.push_back(word);
  if (said.empty() || said.size() > 6) return false;
  for (std::size_t t = marker; t-- > 0;) {
    if (items_[t].meanings == nullptr || items_[t].boundary()) continue;
    auto words = split_words(items_[t].surface);
    if (words.size() <= said.size() || words.back() != said.back()) continue;
    std::vector<int> ids;
    for (std::size_t k = 0; k < words.size() - said.size(); ++k) ids.push_back(lexicon_.word_id(words[k]));
    for (const auto& word : said) ids.push_back(lexicon_.word_id(word));
    auto match = lexicon_.longest_match(ids, 0);
    if (match.length != static_cast<int>(ids.size()) || match.meanings == nullptr) continue;
    Item retold = items_[t];
    retold.meanings = match.meanings;
    retold.surface.clear();
    for (std::size_t k = 0; k < ids.size(); ++k) retold.surface += (k == 0 ? "" : " ") + lexicon_.word(ids[k]);
    std::vector<Item> spliced;
    for (std::size_t i = 0; i < t; ++i) spliced.push_back(items_[i]);
    spliced.push_back(std::move(retold));
    std::size_t kept_end = marker;
    if (kept_end > t + 1 && items_[kept_end - 1].boundary()) --kept_end;
    for (std::size_t i = t + 1; i < kept_end; ++i) spliced.push_back(items_[i]);
    for (std::size_t i = rest_after(r1); i < items_.size(); ++i) spliced.push_back(items_[i]);
    items_ = std::move(spliced);
    resume = std::max<std::size_t>(1, t);
    return true;
  }
  return false;
}

// "bring me the coke no bring me the pepsi": a correction followed by a verb of the same class
// says the request again, and replaces the one said last (from its verb to the marker). Read as
// two requests, the robot would bring both; "go to the kitchen and bring me the coke, no, bring
// me the pepsi" still goes to the kitchen. Where the request taken back is unclear (a verb of
// what is said, "tell jane to wait, no, ..."; a verb of an order or condition; another task,
// "follow me, sorry, bring me the coke") the command is asked about, never guessed.
bool Run::retell_request(std::size_t marker, std::size_t r0, std::size_t head, std::size_t& resume) {
  if (!starts_task(head)) return false;
  // "go to the kitchen and then, sorry, bring me the coke": said between two requests, the
  // marker takes nothing back.
  std::size_t before = marker;
  while (before > 0 && items_[before - 1].boundary()) --before;
  if (before == 0 || (items_[before - 1].has(WordKind::connective) && !items_[before - 1].has(WordKind::verb))) return false;
  std::size_t t = before;
  // "bring me the coke, wait, no, bring me the pepsi": a verb said alone before the marker
  // hesitates; the request is the one before it.
  if (t > 0 && starts_task(t - 1) && (t - 1 == 0 || items_[t - 2].boundary())) --t;
  while (t > 0 && !starts_task(t - 1)) --t;
  if (t == 0) return false;
  const std::size_t verb = t - 1;
  const auto& taken_back = items_[verb];
  bool same_task = false;
  for (const auto& old_meaning : *taken_back.meanings)
    for (const auto& new_meaning : *items_[head].meanings)
      same_task = same_task || (old_meaning.kind == new_meaning.kind && old_meaning.value == new_meaning.value &&
                                (old_meaning.kind == WordKind::verb || old_meaning.kind == WordKind::simple_task));
  auto introduces_part = [](const Item& item) {  // "to", "after you", "if", "otherwise" before the verb
    return item.value(WordKind::preposition) == "to" || item.has(WordKind::order) || item.has(WordKind::condition) ||
           item.has(WordKind::otherwise);
  };
  bool subordinate = verb > 0 && introduces_part(items_[verb - 1]);
  if (!same_task || subordinate) {
    refuse("a correction takes back a request that is not clear", "none");
    return false;
  }
  items_.erase(items_.begin() + static_cast<std::ptrdiff_t>(verb), items_.begin() + static_cast<std::ptrdiff_t>(r0));
  resume = std::max<std::size_t>(1, verb);
  return true;
}

void Run::apply_corrections() {
  // Each correction removes at least its marker, so this ends after at most one pass per item.
  for (std::size_t m = 1; m < items_.size();) {
    std::size_t resume = m + 1;
    // After a pause, or (speech has no commas) right after a name or number it may correct.
    const auto& before = items_[m - 1];
    bool after_said = slot_kind(m - 1) != 0 || before.has(WordKind::duration);
    if (items_[m].has(WordKind::correction) && !items_[m].has(WordKind::verb) && (before.boundary() || after_said))
      apply_correction(m, resume);
    m = resume;
  }
}

std::size_t Run::parse_place_after(std::size_t i, std::size_t end, Place& place) const {
  i = skip_glue(i, end);
  if (i < end && items_[i].is_place()) {
    const auto* meaning = items_[i].get(WordKind::location);
    if (meaning == nullptr) meaning = items_[i].get(WordKind::room);
    place = meaning->value;
    ++i;
    // "the kitchen shelf": a room naming a location right after it; the location says where.
    if (i < end && meaning->kind == WordKind::room && items_[i].has(WordKind::location) &&
        !items_[i].has(WordKind::person_name)) {
      place = items_[i].get(WordKind::location)->value;
      ++i;
    }
    // "the table in the kitchen": the location says where; its room adds nothing.
    std::size_t j = i;
    if (j < end && items_[j].has(WordKind::preposition) && items_[j].get(WordKind::preposition)->value == "at") {
      j = skip_glue(j + 1, end);
      if (j < end && items_[j].has(WordKind::room) && !items_[j].has(WordKind::person_name)) i = j + 1;
    }
    return i;
  }
  if (i < end && items_[i].has(WordKind::pronoun)) {
    const auto& value = items_[i].get(WordKind::pronoun)->value;
    if (value == "here") {
      place = "here";
      return i + 1;
    }
    if (value == "there") {
      place = "there";
      return i + 1;
    }
  }
  return std::string::npos;
}

bool Run::looks_like_clothing(std::size_t i, std::size_t end) const {
  i = skip_glue(i, end);
  if (i >= end) return false;
  const auto& item = items_[i];
  if (item.has(WordKind::color) || item.has(WordKind::garment)) return true;
  const auto* object = item.get(WordKind::object);
  return object != nullptr && !object->clothing_garment.empty();
}

std::size_t Run::parse_clothing(std::size_t i, std::size_t end, PersonRef& person) const {
  i = skip_glue(i, end);
  Clothing clothing;
  if (i < end) {
    const auto* object = items_[i].get(WordKind::object);
    if (object != nullptr && !object->clothing_garment.empty() && !items_[i].has(WordKind::color)) {
      person.clothing = Clothing{object->clothing_color, object->clothing_garment};
      return i + 1;
    }
  }
  if (i < end && items_[i].has(WordKind::color)) {
    clothing.color = items_[i].get(WordKind::color)->value;
    ++i;
  }
  if (i < end && items_[i].has(WordKind::garment)) {
    clothing.garment = items_[i].get(WordKind::garment)->value;
    ++i;
  }
  if (!clothing.color.empty() || !clothing.garment.empty()) person.clothing = clothing;
  return i;
}

// A person: [pose/gesture adjectives] (name | person noun) [gesture, pose, clothing, place]...
// or a pronoun with the same modifiers. Returns the item after it.
std::size_t Run::parse_person(std::size_t i, std::size_t end, PersonRef& person, bool& plural) {
  bool head = false;
  while (i < end) {
    const auto& item = items_[i];
    if (!head && item.has(WordKind::person_name)) {
      person.name = item.get(WordKind::person_name)->value;
      head = true;
      ++i;
    } else if (!head && item.has(WordKind::person_noun)) {
      plural = item.get(WordKind::person_noun)->plural;
      head = true;
      ++i;
    } else if (item.has(WordKind::gesture) && person.gesture.empty()) {
      person.gesture = item.get(WordKind::gesture)->value;
      ++i;
    } else if (item.has(WordKind::pose) && person.pose.empty()) {
      person.pose = item.get(WordKind::pose)->value;
      ++i;
    } else if (item.has(WordKind::wearing)) {
      i = parse_clothing(i + 1, end, person);
    } else if (item.has(WordKind::preposition)) {
      const auto& role = item.get(WordKind::preposition)->value;
      if ((role == "at" || role == "with") && looks_like_clothing(i + 1, end)) {
        i = parse_clothing(i + 1, end, person);
        continue;
      }
      // "sitting on the sofa", "is on the sofa": where a person is, said with "on".
      bool on_place = role == "on" && i > 0 && (items_[i - 1].has(WordKind::pose) || items_[i - 1].has(WordKind::relative));
      if ((role != "at" && !on_place) || !person.at.empty()) break;
      Place place;
      auto next = parse_place_after(i + 1, end, place);
      if (next == std::string::npos) {
        // "the person next to Jane": errand finds people by name, look or place, not by others.
        auto j = skip_glue(i + 1, end);
        if (role == "at" && j < end && (items_[j].has(WordKind::person_name) || items_[j].has(WordKind::person_noun)) &&
            person_by_person_.empty())
          person_by_person_ = item.surface + " " + items_[j].surface;
        break;
      }
      person.at = place;
      i = next;
    } else if (head && item.is_place() && person.at.empty() && !item.has(WordKind::person_name)) {
      // "give it robin bedroom": a place right after a person, with its preposition dropped.
      Place place;
      i = parse_place_after(i, end, place);
      person.at = place;
    } else if (item.has(WordKind::pronoun) && item.get(WordKind::pronoun)->value == "here" && person.at.empty()) {
      person.at = "here";  // "the person in front of you"
      ++i;
    } else if ((item.comma || item.is_glue()) && !item.is_place() && !item.is_thing() && !item.has(WordKind::topic) &&
               !item.has(WordKind::verb)) {
      // "who is", "the": keep going only if a modifier follows.
      std::size_t j = i + 1;
      while (j < end && (items_[j].is_glue() || items_[j].comma)) ++j;
      if (j >= end) break;
      const auto& next = items_[j];
      const auto& role = next.value(WordKind::preposition);
      bool located = next.has(WordKind::preposition) && (role == "at" || (role == "on" && item.has(WordKind::relative))) &&
                     person.at.empty() && j + 1 < end;
      bool modifier = next.has(WordKind::gesture) || next.has(WordKind::pose) || next.has(WordKind::wearing) || located ||
                      (!head && (next.has(WordKind::person_noun) || next.has(WordKind::person_name)));
      if (!modifier) break;
      i = j;
    } else {
      break;
    }
  }
  return i;
}

// Arguments of one clause, between its verb and its end.
std::size_t Run::parse_args(Clause& clause, std::size_t i, std::size_t end) {
  Role role = Role::none;
  auto push = [&](Arg arg, std::size_t at) {
    arg.role = role;
    arg.first_item = at;
    arg.item = &items_[at];
    clause.args.push_back(std::move(arg));
    role = Role::none;
  };
  bool have_person = false;
  long number = -1;                 // a number said before its noun or unit
  int quantity = Frame::one;        // "both", "all the"
  long last_unit = 0;               // seconds of the latest unit, for "and a half"
  std::size_t half_at = 0;          // 1 + where a "half" waits for its unit ("half a minute")
  bool plus_half = false;           // "two and a half" waits for its unit
  bool excepting = false;           // after "but not": the next thing is not to be chosen
  std::size_t except_at = 0;
  std::size_t excepted_until = 0;   // just after the thing excepted ("except the lemon")
  // Only a connective and articles between [from, to): "the lemon and the apple".
  auto only_joined = [this](std::size_t from, std::size_t to) {
    bool joined = false;
    for (std::size_t k = from; k < to; ++k) {
      if (items_[k].has(WordKind::connective) && !items_[k].has(WordKind::verb)) joined = true;
      else if (!items_[k].has(WordKind::article) || items_[k].is_thing()) return false;
    }
    return joined;
  };
  bool restricting = false;         // after "the apple that is": a place said of that thing
  std::size_t restricted_thing = 0;  // args index of that thing
  std::size_t both_at = 0;          // 1 + where "both" was said ("both the coke and the pepsi")
  auto take_quantity = [&] {
    int taken = quantity != Frame::one ? quantity : (number >= 2 ? static_cast<int>(std::min<long>(number, 1000)) : Frame::one);
    quantity = Frame::one;
    number = -1;
    return taken;
  };
  while (i < end) {
    const auto& item = items_[i];
    if (item.unknown()) {
      clause.unknown.push_back(item.surface);
      // A word errand does not know where a name had to be: right after the verb, an article, a
      // preposition or a number ("bring me the cup from the garden", "a sandwich").
      // Or first in a clause without a verb: where the verb had to be ("charge yourself").
      bool slot = i == clause.first && (clause.verb != nullptr || clause.simple_task.empty());
      if (i > clause.first) {
        const auto& before = items_[i - 1];
        slot = slot || before.has(WordKind::article) || before.has(WordKind::preposition) || before.has(WordKind::quantity) ||
               before.number() >= 0 || before.has(WordKind::color) || before.has(WordKind::except) ||
               (before.has(WordKind::pronoun) && before.value(WordKind::pronoun) == "me") ||
               ((before.is_place() || before.is_thing()) && !before.has(WordKind::object_noun));  // "kitchen table"
      }
      if (slot) clause.slot_unknown.push_back(item.surface);
      ++i;
      continue;
    }
    if (item.has(WordKind::negation)) {
      clause.negated = true;
      if (clause.negation_in_args == 0) clause.negation_in_args = i + 1;
      ++i;
      continue;
    }
    if (item.has(WordKind::except)) {
      excepting = true;
      except_at = i;
      ++i;
      continue;
    }
    if (item.has(WordKind::ask) && clause.ask.empty() && item.surface != "is" && item.surface != "are") {
      clause.ask = item.value(WordKind::ask);
      clause.ask_item = i;
      ++i;
      continue;
    }
    if (item.has(WordKind::arrival) && !item.is_thing() && !item.is_place()) {
      if (item.value(WordKind::arrival) == "me") clause.arrival_me = true;
      clause.arrives = true;
      ++i;
      continue;
    }
    if (item.has(WordKind::duration)) {
      const auto& unit = item.value(WordKind::duration);
      // "and a half", or "and" then "half" ("a minute and half").
      const bool and_a_half = unit == "half" && (item.surface.rfind("and", 0) == 0 ||
                                                 (i > 0 && items_[i - 1].surface == "and" && last_unit > 0));
      if (and_a_half && (number >= 0 || last_unit == 0)) {
        plus_half = true;  // "two and a half minutes", "one and a half": the number waits for its unit
        ++i;
        continue;
      }
      if (and_a_half) {
        clause.seconds += last_unit / 2;  // "a minute and a half"
      } else if (unit == "half") {
        half_at = i + 1;  // "half a minute": half of the unit that follows
      } else {
        last_unit = unit == "hour" ? 3600 : unit == "minute" ? 60 : 1;
        // "a couple of minutes": a quantity before a unit counts it.
        const long count = number >= 0 ? number : (quantity > 1 ? quantity : 1);
        quantity = Frame::one;
        long add = count * last_unit + (plus_half ? last_unit / 2 : 0);
        if (half_at != 0) add /= 2;
        half_at = 0;
        plus_half = false;
        clause.seconds = std::min<long>(clause.seconds + add, 24L * 3600);
      }
      number = -1;
      ++i;
      continue;
    }
    if (item.number() >= 0 && !item.is_thing() && !item.is_place()) {
      long value = item.number();
      // "twenty five": tens then units make one number.
      number = (number >= 20 && number % 10 == 0 && value < 10) ? number + value : value;
      ++i;
      continue;
    }
    if (item.has(WordKind::quantity) && !item.is_thing()) {
      const auto& value = item.value(WordKind::quantity);
      quantity = value == "all" ? Frame::all : std::stoi(value);
      both_at = item.surface.rfind("both", 0) == 0 ? i + 1 : 0;
      ++i;
      continue;
    }
    if (item.has(WordKind::relative) && !clause.args.empty() && clause.args.back().kind == ArgKind::thing &&
        clause.args.back().first_item + 1 == i) {
      restricting = true;  // "the apple that is on the counter"
      restricted_thing = clause.args.size() - 1;
      ++i;
      continue;
    }
    if (restricting && (item.has(WordKind::pose) || item.has(WordKind::gesture)) && !item.has(WordKind::person_name) &&
        !item.has(WordKind::person_noun)) {
      ++i;  // "the shirt that is lying on the bed": how the thing lies, not a person
      continue;
    }
    if (item.has(WordKind::topic) && (item.end - item.begin > 1 || any_class(clause, &VerbClass::says) || !item.is_thing())) {
      Arg arg;
      arg.kind = ArgKind::topic;
      arg.value = item.get(WordKind::topic)->value;
      push(arg, i);
      ++i;
      continue;
    }
    if (item.has(WordKind::how_many)) {
      Arg arg;
      arg.kind = ArgKind::count;
      push(arg, i);
      ++i;
      continue;
    }
    if (item.has(WordKind::property)) {
      Arg arg;
      arg.kind = ArgKind::property;
      arg.value = item.get(WordKind::property)->value;
      push(arg, i);
      ++i;
      continue;
    }
    if (item.has(WordKind::info) && !item.has(WordKind::verb)) {
      Arg arg;
      arg.kind = ArgKind::info;
      arg.value = item.get(WordKind::info)->value;
      push(arg, i);
      ++i;
      continue;
    }
    if (item.has(WordKind::answer_kind)) {
      Arg arg;
      arg.kind = ArgKind::answer_kind;
      arg.value = item.get(WordKind::answer_kind)->value;
      push(arg, i);
      ++i;
      continue;
    }
    // A word that is a name and a place: the preposition and the verb decide.
    bool name_is_place = false;
    if (item.has(WordKind::person_name) && item.is_place()) {
      bool always = any_class(clause, PlaceAfterTo::always);
      name_is_place = role == Role::from || role == Role::on || role == Role::at ||
                      (role == Role::to && (always || (have_person && any_class(clause, PlaceAfterTo::with_a_person)))) ||
                      (role == Role::none && always && clause.verb_classes.size() == 1);
    }
    bool starts_person = (item.has(WordKind::person_name) && !name_is_place) || item.has(WordKind::person_noun) ||
                         ((item.has(WordKind::gesture) || item.has(WordKind::pose)) && !item.is_thing());
    if (starts_person) {
      Arg arg;
      arg.kind = ArgKind::person;
      std::size_t at = i;
      i = parse_person(i, end, arg.person, arg.plural);
      if (i == at) ++i;
      have_person = true;
      push(arg, at);
      continue;
    }
    if (item.is_thing() && excepted_until != 0 && only_joined(excepted_until, i)) {
      // "any fruit except the lemon and the apple": a frame holds one exception; read as one
      // more thing to bring, the robot would bring the apple.
      refuse("more than one exception", "negated_detail", said(except_at, i + 1));
      ++i;
      continue;
    }
    if (item.is_thing() && excepting) {
      excepting = false;
      excepted_until = i + 1;
      const auto* object = item.get(WordKind::object);
      clause.except = object != nullptr ? object->value : item.value(WordKind::category);
      if (clause.except.empty()) clause.slot_unknown.push_back(item.surface);  // "but not anything"
      ++i;
      continue;
    }
    if (item.is_thing() && role == Role::from && !item.is_place()) {
      // "take the cup from the milk" (heard for "from the balcony"): a thing is not where things
      // are taken from; read as one more thing to take, the robot would bring the milk too.
      refuse("'" + item.surface + "' is said where a place should be", "thing_as_place", item.surface);
      role = Role::none;
      ++i;
      continue;
    }
    if (item.is_thing() && role == Role::at && !item.is_place() && !clause.args.empty() &&
        clause.args.back().kind == ArgKind::thing) {
      // "bring me the coke next to the pepsi": no frame finds a thing by the thing beside it;
      // read as one more thing, the robot brought the pepsi too.
      refuse("'" + item.surface + "' is said where a place should be", "task.place");
      role = Role::none;
      ++i;
      continue;
    }
    if (item.is_thing()) {
      Arg arg;
      arg.kind = ArgKind::thing;
      // "both the coke and the pepsi": "both" counts the two things, not the first one twice.
      const auto* named = item.get(WordKind::object);
      const bool and_follows = i + 1 < end && items_[i + 1].has(WordKind::connective) && !items_[i + 1].has(WordKind::verb);
      if (both_at != 0 && quantity == 2 && named != nullptr && !named->plural && and_follows) quantity = Frame::one;
      both_at = 0;
      arg.quantity = take_quantity();
      if (const auto* object = item.get(WordKind::object)) {
        arg.object = object->value;
        arg.category = object->category;
        arg.object_in_plural = object->plural && !said_as_one(i);
      } else if (const auto* category = item.get(WordKind::category)) {
        arg.category = category->value;
        arg.plural = category->plural;
        arg.object_in_plural = category->plural && !said_as_one(i);
      } else {
        arg.plural = item.get(WordKind::object_noun)->value.back() == 's';
      }
      if (!clause.args.empty() && clause.args.back().kind == ArgKind::thing && clause.args.back().object.empty() &&
          clause.args.back().category.empty() && (!arg.category.empty() || !arg.object.empty())) {
        clause.args.back().object = arg.object;  // "something to drink", "a food item"
        clause.args.back().category = arg.object.empty() ? arg.category : "";
        if (arg.quantity != Frame::one) clause.args.back().quantity = arg.quantity;
        role = Role::none;
        ++i;
        continue;
      }
      // "a coke and a pepsi, no, just the coke": the same object twice is no request for two.
      for (const auto& said_before : clause.args)
        if (said_before.kind == ArgKind::thing && !arg.object.empty() && said_before.object == arg.object)
          refuse("'" + item.surface + "' is said twice", "reference", item.surface);
      push(arg, i);
      ++i;
      if (!clause.args.back().object.empty()) clause.args.back().category.clear();
      continue;
    }
    if (item.is_place()) {
      Arg arg;
      arg.kind = ArgKind::place;
      std::size_t at = i;
      i = parse_place_after(i, end, arg.place);
      arg.restricts = restricting && restricted_thing + 1 == clause.args.size();
      restricting = false;
      push(arg, at);
      continue;
    }
    if (item.has(WordKind::pronoun)) {
      const auto& value = item.get(WordKind::pronoun)->value;
      Arg arg;
      std::size_t at = i;
      ++i;
      arg.quantity = take_quantity();  // "both of them"
      if (value == "it") {
        arg.kind = ArgKind::it;
      } else if (value == "person") {
        arg.kind = ArgKind::person;
        arg.person_pronoun = true;
        i = parse_person(i, end, arg.person, arg.plural);
        have_person = true;
      } else if (value == "me") {
        arg.kind = ArgKind::me;
        if (item.surface.rfind("to ", 0) == 0) role = Role::to;
      } else if (value == "here") {
        arg.kind = ArgKind::here;
      } else if (value == "there") {
        arg.kind = ArgKind::there;
      } else {
        arg.kind = ArgKind::self;
      }
      push(arg, at);
      continue;
    }
    if (item.has(WordKind::preposition)) {
      role = role_of(item.get(WordKind::preposition)->value);
      ++i;
      continue;
    }
    if (!item.is_glue()) restricting = false;
    if (item.has(WordKind::color) && !item.has(WordKind::garment) && role != Role::at && role != Role::with &&
        (i + 1 >= end || !items_[i + 1].has(WordKind::garment))) {
      // "bring me an orange": a colour alone is no one's clothes and no thing errand knows.
      clause.slot_unknown.push_back(item.surface);
      ++i;
      continue;
    }
    if (item.has(WordKind::color) || item.has(WordKind::garment)) {
      // "the one in red" without a person word: still a person described by clothes.
      Arg arg;
      arg.kind = ArgKind::person;
      std::size_t at = i;
      i = parse_clothing(i, end, arg.person);
      i = parse_person(i, end, arg.person, arg.plural);
      have_person = true;
      push(arg, at);
      continue;
    }
    ++i;  // glue, connectives inside a clause, verbs past the first
  }
  // "bring me half of the apples": no frame holds a part of the things, and one is not half.
  if (half_at != 0) refuse("'half' is said of no time", "unused_half", said(half_at - 1, end));
  if (plus_half) refuse("'and a half' is said of no time", "unused_half", "and a half");
  // "bring me a coke but not from the kitchen": an exception with no thing after it.
  if (excepting && clause.negation_in_args == 0) clause.negation_in_args = except_at + 1;
  return i;
}

// A name of a person, a thing, a place or of how a person looks: what a condition is about.
static bool names(const Item& item) {
  return item.has(WordKind::person_name) || item.is_thing() || item.is_place() || item.has(WordKind::garment) ||
         item.has(WordKind::pose) || item.has(WordKind::gesture);
}

// "if Jane is in the kitchen (could you) tell her the time": a verb right after the name a
// verbless condition ends on, or after fillers that follow it, starts what to do: speech has no
// comma there. (Parses of texts with their commas are unchanged by this.)
bool Run::ends_condition(const Clause& clause, std::size_t first, std::size_t at) const {
  if (!clause.condition || clause.verb != nullptr) return false;
  std::size_t said = at;
  while (said > first && items_[said - 1].has(WordKind::filler) && !names(items_[said - 1])) --said;
  return said > first && names(items_[said - 1]);
}

// "when jane arrives greet her": a verbless "when" clause ends at the arrival it waits for, as it
// does at a comma. Speech has no commas.
bool Run::ends_arrival(const Clause& clause, std::size_t first, std::size_t at) const {
  return clause.verb == nullptr && at > first && items_[at - 1].has(WordKind::arrival);
}

// After a comma: words that go on describing the person before it ("..., who is sitting").
bool Run::continues_person(std::size_t i) const {
  const auto& item = items_[i];
  if (item.has(WordKind::verb) || item.has(WordKind::simple_task)) return false;
  return item.has(WordKind::relative) || item.has(WordKind::wearing) || item.has(WordKind::gesture) ||
         item.has(WordKind::pose);
}

// "and", "then", "next" join clauses, but "hear next task" is one: a connective ends a clause
// only when what follows it starts one (a verb, a condition, the end of a sentence).
bool Run::connective_ends_clause(std::size_t i) const {
  for (std::size_t j = i + 1; j < items_.size(); ++j) {
    const auto& item = items_[j];
    if (item.boundary()) return true;
    // "... but don't touch the knife", "... and not the milk": what a negation after a connective
    // says no to is a clause of its own, as it is after a comma. Speech has no commas.
    if (item.has(WordKind::negation)) return true;
    if (item.has(WordKind::verb) || item.has(WordKind::simple_task) || item.has(WordKind::condition) ||
        item.has(WordKind::otherwise) || item.has(WordKind::how_many))
      return true;
    if (item.has(WordKind::connective) || item.has(WordKind::filler) ||
        (item.has(WordKind::pronoun) && item.get(WordKind::pronoun)->value == "self") || item.has(WordKind::relative))
      continue;
    // "... and the pose of the person at the counter": a new question after an article.
    std::size_t k = j;
    while (k < items_.size() && items_[k].has(WordKind::article) && !items_[k].is_thing()) ++k;
    if (k < items_.size() && k > j && items_[k].has(WordKind::info) && k + 1 < items_.size() &&
        items_[k + 1].has(WordKind::preposition) && items_[k + 1].value(WordKind::preposition) == "of")
      return true;
    return item.has(WordKind::info) || item.has(WordKind::property);
  }
  return true;
}

// "bring the apple dont follow me", "go dont wait for me": speech has no commas, and a negation
// right before a verb says no to the task that verb starts, not to the one already said. Left in
// the clause before, the negation would say no to nothing and the robot would follow. "no" as
// a correction ("the coke no bring me the pepsi") replaces instead; the correction reader decides.
bool Run::says_no_to_what_follows(const Clause& clause, std::size_t i) const {
  const auto& item = items_[i];
  // "tell robin to please not go to the kitchen": what is said holds its own negation.
  if (clause.verb == nullptr || !item.has(WordKind::negation) || item.has(WordKind::correction) || i + 1 >= items_.size() ||
      any_class(clause, &VerbClass::says))
    return false;
  if (starts_task(i + 1)) return true;
  // "bring me a drink not the milk": a thing said no to after the clause's own thing is the
  // exception of that choice, as after a comma; in the clause it would be one more thing to bring.
  std::size_t k = i + 1;
  while (k < items_.size() && items_[k].has(WordKind::article) && !items_[k].is_thing()) ++k;
  if (k >= items_.size() || !items_[k].is_thing()) return false;
  for (auto m = static_cast<std::size_t>(clause.verb - items_.data()) + 1; m < i; ++m)
    if (items_[m].is_thing()) return true;
  return false;
}

std::vector<Clause> Run::make_clauses() {
  std::vector<Clause> clauses;
  std::size_t i = 0;
  const std::size_t n = items_.size();
  while (i < n) {
    // Skip boundaries and connectives between clauses.
    while (i < n && (items_[i].boundary() || (items_[i].has(WordKind::connective) && !items_[i].has(WordKind::verb)))) ++i;
    if (i >= n) break;
    Clause clause;
    // Clause start: conditions, "otherwise", glue, then the verb.
    std::size_t j = i;
    for (; j < n; ++j) {
      const auto& item = items_[j];
      if (item.boundary()) break;
      if (item.has(WordKind::otherwise)) {
        // "if you cannot find it, ..." is a condition; "..., if you cannot, ..." an alternative.
        bool verb_follows = j + 1 < n && (items_[j + 1].has(WordKind::verb) || items_[j + 1].has(WordKind::simple_task));
        if (verb_follows && item.surface.rfind("if ", 0) == 0) {
          clause.condition = true;
          clause.negated = true;
        } else {
          clause.otherwise = true;
        }
        continue;
      }
      if (item.has(WordKind::condition) && !item.has(WordKind::verb)) { clause.condition = true; continue; }
      if (item.has(WordKind::order) && !item.has(WordKind::verb)) { clause.order = item.value(WordKind::order); continue; }
      if (item.has(WordKind::ask) && clause.ask.empty() && !item.has(WordKind::verb)) {
        clause.ask = item.value(WordKind::ask);  // "where is", "is there", and "is" at a question's start
        clause.ask_item = j;
        continue;
      }
      if (item.has(WordKind::negation)) {
        clause.negated = true;
        if (!clause.condition && !clause.otherwise) clause.declined = true;  // "don't bring me the coke"
        continue;
      }
      if (item.has(WordKind::pronoun) && item.get(WordKind::pronoun)->value == "self" && !item.has(WordKind::verb)) continue;
      if ((item.has(WordKind::filler) || item.has(WordKind::relative)) && !item.has(WordKind::verb) && !item.is_place() &&
          !item.is_thing() && !item.has(WordKind::topic) && !item.has(WordKind::how_many))
        continue;
      break;
    }
    if (j < n && (items_[j].has(WordKind::verb) || items_[j].has(WordKind::simple_task))) {
      clause.verb = &items_[j];
      for (const auto& meaning : *items_[j].meanings) {
        if (meaning.kind == WordKind::verb) clause.verb_classes.push_back(meaning.value);
        if (meaning.kind == WordKind::simple_task) {
          clause.simple_task = meaning.value;
          clause.simple_task_of_place = meaning.of_place;
        }
      }
      ++j;
    }
    // The clause ends at a boundary, a connective, or a second verb (an unmarked new clause).
    std::size_t end = j;
    while (end < n) {
      const auto& item = items_[end];
      if (item.comma && end + 1 < n && continues_person(end + 1)) {
        ++end;  // "give it to Robin, who is in the bedroom"
        continue;
      }
      if (item.boundary()) break;
      if (item.has(WordKind::connective) && !item.has(WordKind::verb) && connective_ends_clause(end)) break;
      if (item.has(WordKind::otherwise) || (item.has(WordKind::condition) && !item.has(WordKind::verb))) break;
      if (item.has(WordKind::order) && !item.has(WordKind::verb) && end > j) break;  // "grab the coke after you ..."
      if (says_no_to_what_follows(clause, end)) break;  // "bring the apple dont follow me"
      if (item.has(WordKind::arrival) && any_class(clause, &VerbClass::lasts_until_arrival)) {
        ++end;  // "wait until I come back": coming is how the wait ends, not a new task
        continue;
      }
      // "tell jane not to follow you", "tell jane dont follow me": a negation in what is said is
      // part of the message, as "to" is.
      bool after_glue = end > j && (items_[end - 1].has(WordKind::article) || items_[end - 1].has(WordKind::preposition) ||
                                    (items_[end - 1].has(WordKind::negation) && any_class(clause, &VerbClass::says)));
      // "go to the bedroom to look for jane": a verb after "to" is what the first task is for, a
      // task of its own. Not after a verb of saying (what to say: "tell jane to follow you"), nor
      // right after the verb ("i would like to get a coke"), nor in what is said no to or tested
      // ("dont go to the kitchen to get the coke", "if you cannot go ... to get ...").
      bool purpose = after_glue && clause.verb != nullptr && items_[end - 1].value(WordKind::preposition) == "to" &&
                     end - 1 > j && !any_class(clause, &VerbClass::says) && !clause.negated && !clause.condition &&
                     !clause.otherwise;
      after_glue = after_glue && !purpose;
      // "stop following me": the task said right after the verb is what it stops ("stop go to the
      // kitchen", heard without a comma, is two requests).
      const bool named_by_verb = end == j && clause.verb != nullptr && any_class(clause, &VerbClass::names_a_task) &&
                                 names_a_doing(end);
      if (starts_task(end) && !after_glue && !named_by_verb &&
          (clause.verb != nullptr || ends_condition(clause, j, end) || ends_arrival(clause, j, end))) {
        break;
      }
      ++end;
    }
    clause.first = j;
    clause.last = end;
    parse_args(clause, j, end);
    clause.ends_sentence = end >= n || items_[end].full_stop;
    if (end < n && items_[end].comma) {
      // A comma ends a sentence's condition part too: "if you cannot find it, bring a cup".
    }
    clauses.push_back(std::move(clause));
    i = end;
  }
  return clauses;
}

void Run::missing(const Clause& clause, const std::string& slot, const std::string& what, const std::string& thing) {
  failed_ = true;
  std::string error;
  if (!clause.unknown.empty()) {
    error = "unknown " + what + " '" + clause.unknown.front() + "'";
  } else {
    auto from = clause.verb != nullptr ? static_cast<std::size_t>(clause.verb - items_.data()) : clause.first;
    error = "missing " + what + " in '" + said(from, clause.last) + "'";
  }
  if (result_.error.empty()) result_.error = error;
  else result_.error += "; " + error;
  if (result_.question.empty()) result_.question = lexicon_.question(slot, thing);
}

bool ClauseBuilder::failed() const { return run_.failed_; }

const Item& ClauseBuilder::item(std::size_t i) const { return run_.items_[i]; }

void ClauseBuilder::take_unknown_words_as_name(const std::string& name) {
  run_.result_.unknown_names.push_back(name);
  run_.result_.confidence = std::min(run_.result_.confidence, 0.5);
}

PersonRef ClauseBuilder::resolve(const Arg& arg) {
  PersonRef person = arg.person;
  if (arg.person_pronoun) {
    if (context_.person) {
      Place at = person.at;
      person = identity(*context_.person);
      if (!at.empty()) person.at = at;
    } else {
      // "follow them in the kitchen" with no one said before: where they are does not say who.
      PersonRef described = person;
      described.at.clear();
      if (described.empty())
        missing("task.person_or_object", "person ('" + (arg.item != nullptr ? arg.item->surface : std::string("them")) +
                                             "' refers to no one)");
    }
  }
  if (person.at == "there" && !context_.place.empty()) person.at = context_.place;
  return person;
}

void ClauseBuilder::emit(Frame frame) {
  if (!frame.object.empty() || !frame.category.empty()) {
    const FrameKind& kind = frame_kind(frame.task);
    context_.object = frame.object;
    context_.category = frame.category;
    context_.object_grabbed = kind.holds;
    context_.quantity = frame.quantity;
    if (kind.holds) context_.object_from = frame.from;
    else if (kind.finds) context_.object_from.clear();
  }
  auto note_person = [&](const std::optional<PersonRef>& person) {
    if (person && !person->me && has_identity(*person)) context_.person = *person;
    else if (person && !person->me && !person->at.empty()) context_.person = *person;
  };
  note_person(frame.person);
  note_person(frame.to_person);
  note_person(frame.about);
  note_person(frame.wait_for);
  for (const Place* place : {&frame.to, &frame.at, &frame.from, &frame.on})
    if (!place->empty() && *place != "me" && *place != "here") context_.place = *place;
  if (frame.person && !frame.person->at.empty()) context_.place = frame.person->at;
  out_.push_back(std::move(frame));
}

void ClauseBuilder::missing(const std::string& slot, const std::string& what, const std::string& thing) {
  run_.missing(clause_, slot, what, thing);
}

std::string ClauseBuilder::said_text(std::size_t first, std::size_t last) const {
  std::string text;
  for (std::size_t i = first; i < last; ++i) {
    if (run_.items_[i].boundary()) continue;
    if (!text.empty()) text += ' ';
    text += run_.items_[i].surface;
  }
  return text;
}

// A task of the language file's simple_tasks or place_tasks: the task and one person, object
// or place, with no reader of its own.
void ClauseBuilder::simple_task() {
  Frame frame;
  frame.task = clause_.simple_task;
  if (clause_.simple_task_of_place) {
    // "open the door to the kitchen": the place it is said of; none is where the robot stands.
    // A person or a thing here is not what the task is about: refused, not dropped.
    if (person() != nullptr || thing() != nullptr) {
      missing("task.place", "place (" + frame.task + " is done at a place, not to a person or a thing)");
      return;
    }
    if (!clause_.unknown.empty()) {  // "open the window": the word is where the place must be
      missing("task.place", "place");
      return;
    }
    frame.at = place({});
    emit(std::move(frame));
    return;
  }
  const Arg* who = person();
  const Arg* what = thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) {
    PersonRef target = resolve(*who);
    if (target.at.empty()) target.at = place({Role::at});
    frame.person = target;
  } else if (what != nullptr) {
    resolve_thing(*what, frame);
  } else if (find(ArgKind::me)) {
    frame.person = operator_ref();
  } else if (!clause_.unknown.empty() && clause_.unknown.size() <= 2) {
    // "learn Alyssa": a person errand does not know yet, named by the words after the verb.
    PersonRef target;
    for (const auto& word : clause_.unknown) target.name += (target.name.empty() ? "" : " ") + word;
    take_unknown_words_as_name(target.name);
    frame.person = target;
    clause_.words_are_text = true;  // the unknown words are the name, not dropped
  } else {
    missing("task.person_or_object", "person or object");
    return;
  }
  emit(std::move(frame));
}

void ClauseBuilder::build() {
  if (!clause_.simple_task.empty() && clause_.verb_classes.empty()) return simple_task();
  bool informs = find(ArgKind::count) || find(ArgKind::property) || find(ArgKind::info);
  // A question is said with no verb or with a verb of saying ("tell me where the coke is").
  const VerbClass* first = clause_.verb_classes.empty() ? nullptr : verb_class(clause_.verb_classes.front());
  bool asks = !clause_.ask.empty() && !informs && (clause_.verb_classes.empty() || (first != nullptr && first->says));
  if (asks && clause_.condition) return readers::test(*this);
  if (asks) return readers::ask(*this);
  if (clause_.verb_classes.empty() && clause_.condition && (person() != nullptr || thing() != nullptr))
    return readers::test(*this);
  if (clause_.verb_classes.empty() && !clause_.order.empty() && clause_.arrives && (person() || clause_.arrival_me))
    return readers::wait(*this);  // "when Jane arrives, greet her": wait for her first
  if (clause_.verb_classes.empty() && !clause_.order.empty() && !place({}).empty() && person() == nullptr &&
      thing() == nullptr)
    return readers::go_to(*this, place({}));  // "once you are in the kitchen, ..."
  if (clause_.verb_classes.empty()) {
    // No verb: a question ("how many drinks are on the shelf?") or the previous verb's arguments.
    if (find(ArgKind::count) || find(ArgKind::property) || find(ArgKind::info) || find(ArgKind::topic))
      return readers::inform(*this);
    if (clause_.args.empty()) {
      if (!clause_.unknown.empty()) missing("none", "task");
      return;
    }
    missing("none", "task");
    return;
  }
  bool has_person = person() != nullptr;
  const Arg* what = thing();
  bool has_thing = what != nullptr && !(what->kind == ArgKind::thing && what->object.empty() && what->category.empty());
  const VerbClass* reading = verb_class(clause_.verb_classes.front());
  if (reading == nullptr) return missing("none", "task");
  // A verb of several classes said of the other kind of argument only ("take Jane to the
  // kitchen": guide, not grab): the verb's class that is about it reads the clause.
  About said_of = About::anything;
  if (reading->about == About::thing && has_person && !has_thing) said_of = About::person;
  if (reading->about == About::person && !has_person && has_thing) said_of = About::thing;
  if (said_of != About::anything) {
    for (const auto& name : clause_.verb_classes) {
      const VerbClass* other = verb_class(name);
      if (other != nullptr && other->about == said_of) {
        reading = other;
        break;
      }
    }
  }
  reading->read(*this);
}

bool same_target(const Frame& a, const Frame& b) {
  if (!a.object.empty() || !a.category.empty()) return a.object == b.object && a.category == b.category;
  if (a.person && b.person) return identity(*a.person) == identity(*b.person);
  return false;
}

ParseResult Run::parse() {
  auto words = tokenize(result_.text);
  std::size_t real_words = 0;
  for (const auto& word : words) real_words += (word != "," && word != ".") ? 1 : 0;
  if (real_words == 0) {
    result_.ok = false;
    result_.error = "empty command";
    result_.question = lexicon_.question("none");
    return std::move(result_);
  }
  if (real_words > Parser::max_words) {
    result_.ok = false;
    result_.error = "command too long: " + std::to_string(real_words) + " words (at most " +
                    std::to_string(Parser::max_words) + ")";
    return std::move(result_);
  }
  make_items(words);
  auto clauses = make_clauses();
  Context context;
  auto only_places_or_people = [](const Clause& clause) {
    if (clause.args.empty() || !clause.unknown.empty()) return false;
    return std::all_of(clause.args.begin(), clause.args.end(),
                       [](const Arg& arg) {
                         return arg.kind == ArgKind::place || arg.kind == ArgKind::here || arg.kind == ArgKind::there;
                       });
  };
  auto repeats_last_step = [this](const Clause& clause, const Context& context, const std::vector<Frame>& steps) {
    if (steps.empty()) return false;
    std::vector<Frame> probe;
    Context copy = context;
    bool was_failed = failed_;
    auto error = result_.error;
    auto question = result_.question;
    ClauseBuilder(*this, clause, copy, probe).build();
    failed_ = was_failed;
    result_.error = error;
    result_.question = question;
    return probe.size() == 1 && probe.front().task == steps.back().task && same_target(probe.front(), steps.back());
  };
  auto says_nothing_more = [](const Clause& clause, const std::vector<Frame>& steps) {
    if (steps.empty() || clause.verb_classes.empty()) return false;
    const VerbClass* verb = verb_class(clause.verb_classes.front());
    if (verb == nullptr || !verb->says) return false;
    const FrameKind& last = frame_kind(steps.back().task);
    bool informed = last.reports || last.says;
    bool only_me = std::all_of(clause.args.begin(), clause.args.end(), [](const Arg& arg) { return arg.kind == ArgKind::me; });
    return informed && only_me && clause.unknown.empty();
  };
  std::vector<Frame>& steps = result_.steps;
  // Word order: where the frames of the sentence's clauses begin, so that "but first X" and
  // "after you X" can move X before the clause said ahead of it, and "before X, Y" X after Y.
  bool sentence_start = true;
  std::size_t previous_start = 0;   // frames of the latest clause built in this sentence
  bool have_previous = false;
  std::optional<std::pair<std::size_t, std::size_t>> later;  // frames to move to the sentence's end
  std::string pending_order;
  auto end_sentence = [&] {
    if (later) std::rotate(steps.begin() + static_cast<std::ptrdiff_t>(later->first),
                           steps.begin() + static_cast<std::ptrdiff_t>(later->second), steps.end());
    later.reset();
    sentence_start = true;
    have_previous = false;
  };
  auto note_unknown = [&](const Clause& clause) {
    if (clause.words_are_text) return;
    for (const auto& word : clause.unknown) result_.unknown_words.push_back(word);
    for (const auto& word : clause.slot_unknown) {
      // A dropped word where a name had to be would make the robot act on a guess: ask instead.
      failed_ = true;
      if (result_.error.find("'" + word + "'") != std::string::npos) continue;  // already said
      auto unsure = unsure_.find(word);
      std::string error = unsure != unsure_.end() ? "unsure of '" + word + "' (perhaps '" + unsure->second.word + "')"
                                                  : "unknown word '" + word + "'";
      result_.error += (result_.error.empty() ? "" : "; ") + error;
      if (result_.question.empty())
        result_.question = unsure != unsure_.end() ? lexicon_.question("did_you_mean", unsure->second.word)
                                                   : lexicon_.question("unknown_word", word);
    }
  };
  for (std::size_t c = 0; c < clauses.size(); ++c) {
    Clause& clause = clauses[c];
    if (!clause.ends_sentence && c + 1 == clauses.size()) clause.ends_sentence = true;
    struct SentenceEnd {
      const Clause& clause;
      decltype(end_sentence)& done;
      ~SentenceEnd() {
        if (clause.ends_sentence) done();
      }
    } sentence_end{clause, end_sentence};
    if (clause.order.empty() && !pending_order.empty()) clause.order = pending_order;
    pending_order.clear();
    // "but before that, tell me the time": the order word said alone is for the next clause.
    if (clause.verb == nullptr && clause.simple_task.empty() && clause.args.empty() && clause.unknown.empty() &&
        !clause.order.empty() && !clause.ends_sentence) {
      pending_order = clause.order;
      continue;
    }
    // A bare "go" before another clause ("go and find the cup") adds nothing.
    if (clause.verb != nullptr && clause.args.empty() && clause.verb_classes.size() == 1 &&
        any_class(clause, &VerbClass::adds_nothing_alone) && c + 1 < clauses.size() && clause.unknown.empty())
      continue;
    bool alternative = clause.otherwise || (clause.condition && clause.negated);
    bool verbless = clause.verb == nullptr && clause.simple_task.empty();
    // "..., but not the seaweed", "Not the milk, though.": what the latest choice must not be.
    bool only_one_thing = clause.args.size() == 1 && clause.args.front().kind == ArgKind::thing;
    if (verbless && !alternative && (!clause.except.empty() || (clause.negated && only_one_thing)) &&
        clause.ask.empty() && clause.unknown.empty()) {
      std::string except = !clause.except.empty() ? clause.except : clause.args.front().object;
      auto chooser = std::find_if(steps.rbegin(), steps.rend(),
                                  [](const Frame& f) { return frame_kind(f.task).chooses; });
      if (chooser != steps.rend() && !except.empty() && (clause.except.empty() || clause.args.empty())) {
        // "any fruit but not the lemon and not the apple": a frame holds one exception.
        if (!chooser->except.empty() && chooser->except != except) refuse("more than one exception", "negated_detail", said(clause.first, clause.last));
        chooser->except = except;
        note_unknown(clause);
        continue;
      }
    }
    if (clause.declined && !alternative) {
      // "don't bring me the coke": no step, but what it named can still be "it" later.
      std::vector<Frame> not_done;
      bool was_failed = failed_;
      auto error = result_.error;
      auto question = result_.question;
      ClauseBuilder(*this, clause, context, not_done).build();  // what it would not do need not be clear
      failed_ = was_failed;
      result_.error = error;
      result_.question = question;
      context.object_grabbed = false;
      declined_ = true;
      // "follow jane but dont": no verb, and no word of a task errand lacks ("don't touch the
      // knife"). "dont talk" names its task, done or not.
      // "but dont and then to me tomorrows date" (heard for "tell me the time and then tell me
      // tomorrow's date"): a "don't" before words with no verb says no to nothing it names either.
      bool names_nothing = clause.verb == nullptr && clause.simple_task.empty();
      if (clause.unknown.empty() && names_nothing) says_no_to_nothing(clause);
      // "... dont put a minute" (heard for "just not the knife"): a time no task it declines takes.
      bool takes_time = std::any_of(not_done.begin(), not_done.end(), [](const Frame& f) { return f.seconds > 0; });
      if (clause.seconds > 0 && !takes_time) refuse("a time is said for a task that takes none", "unused_time");
      continue;
    }
    if (verbless && !alternative && c + 1 < clauses.size() && clause.order.empty() && clause.ask.empty() &&
        !clause.condition && only_places_or_people(clause)) {
      // "From the tv stand, follow Morgan to the kitchen": these arguments belong to the next clause.
      auto& next = clauses[c + 1];
      next.args.insert(next.args.begin(), clause.args.begin(), clause.args.end());
      continue;
    }
    if (verbless && !alternative && c + 1 < clauses.size() && clause.unknown.empty() && clause.order.empty() &&
        clause.ask.empty() && !clause.condition && !clause.args.empty() && clause.args.front().kind == ArgKind::thing) {
      // "The milk that is in the refrigerator, could you bring it to me?": the thing is "it".
      auto& next = clauses[c + 1];
      auto it = std::find_if(next.args.begin(), next.args.end(), [](const Arg& arg) { return arg.kind == ArgKind::it; });
      if (it != next.args.end()) {
        auto at = next.args.erase(it);
        next.args.insert(at, clause.args.begin(), clause.args.end());
        continue;
      }
    }
    bool prerequisite = clause.condition || clause.order == "after";
    if (!alternative && prerequisite && repeats_last_step(clause, context, steps)) continue;  // "once you find it"
    if (!alternative && says_nothing_more(clause, steps)) continue;  // "what is the pose of ...? tell me"
    if (!alternative) {
      std::size_t start = steps.size();
      ClauseBuilder(*this, clause, context, steps).build();
      note_unknown(clause);
      note_time_unused(clause, steps, start);
      note_count_unsaid(clause, steps, start);
      note_negation_unused(clause);
      if (clause.condition && steps.size() > start) steps[start].condition = true;  // the step that tests
      bool moves_ahead = clause.order == "after" || clause.order == "first";
      if (moves_ahead && have_previous && steps.size() > start) {
        // "grab the coke after you go to the kitchen", "..., but first take the coke".
        std::rotate(steps.begin() + static_cast<std::ptrdiff_t>(previous_start),
                    steps.begin() + static_cast<std::ptrdiff_t>(start), steps.end());
        if (later && later->first >= previous_start) later.reset();
        start = previous_start;
      } else if (clause.order == "before" && sentence_start && !clause.ends_sentence && steps.size() > start) {
        later = std::make_pair(start, steps.size());  // "before you go to the bedroom, grab the towel"
      }
      if (steps.size() > start || !have_previous) {
        previous_start = start;
        have_previous = steps.size() > start;
      }
      sentence_start = false;
      continue;
    }
    // A condition or alternative: "if you cannot find the cup, bring a glass", "..., otherwise ...".
    Frame* anchor = nullptr;
    std::size_t next = c;
    if (clause.condition && clause.negated && (clause.verb != nullptr || !clause.args.empty())) {
      std::vector<Frame> tried;
      Context probe = context;
      ClauseBuilder(*this, clause, probe, tried).build();
      for (auto& step : steps)
        if (!tried.empty() && same_target(tried.back(), step)) {
          anchor = &step;
          break;
        }
      if (anchor == nullptr && !tried.empty()) {
        for (auto& frame : tried) steps.push_back(std::move(frame));
        context = probe;
        anchor = &steps.back();
      }
      if (anchor != nullptr) anchor->condition = true;  // the step that tests; otherwise when it fails
      ++next;
    } else if (!steps.empty()) {
      // "If X, Y; otherwise Z": Z is what to do when the test of X fails.
      auto test = std::find_if(steps.rbegin(), steps.rend(), [](const Frame& f) { return f.condition; });
      anchor = test != steps.rend() ? &*test : &steps.back();
      if (clause.verb == nullptr && clause.args.empty()) ++next;  // "otherwise," on its own
    }
    std::vector<Frame> otherwise;
    Context branch = context;
    branch.object_grabbed = false;  // the alternative runs instead: nothing after the test was taken
    bool stop = clause.ends_sentence && next > c;
    for (; next < clauses.size() && !stop; ++next) {
      Clause alt = clauses[next];
      if (next == c && alt.otherwise) alt.otherwise = false;
      alt.condition = false;
      ClauseBuilder(*this, alt, branch, otherwise).build();
      note_unknown(alt);
      clauses[next].words_are_text = clauses[next].words_are_text || alt.words_are_text;
      stop = alt.ends_sentence;
    }
    if (anchor != nullptr) {
      for (auto& frame : otherwise) anchor->otherwise.push_back(std::move(frame));
    } else {
      for (auto& frame : otherwise) steps.push_back(std::move(frame));
    }
    if (next > c + 1 && clauses[next - 1].ends_sentence && !clause.ends_sentence) end_sentence();
    c = next - 1;
  }
  if (!person_by_person_.empty()) {
    failed_ = true;
    result_.error += std::string(result_.error.empty() ? "" : "; ") + "cannot tell who is '" + person_by_person_ +
                     "': people are found by name, look or place";
    if (result_.question.empty()) result_.question = lexicon_.question("person_by_person", "that person");
  }
  if (steps.empty() && !failed_ && declined_) {
    // "don't go to the kitchen": nothing to do, and that is what was asked.
    result_.ok = true;
    return std::move(result_);
  }
  if (steps.empty() && !failed_) {
    failed_ = true;
    if (!result_.unknown_words.empty()) {
      result_.error = "did not understand";
      for (std::size_t i = 0; i < result_.unknown_words.size() && i < 8; ++i)
        result_.error += (i == 0 ? " '" : ", '") + result_.unknown_words[i] + "'";
    } else {
      result_.error = "no task in the command";
    }
    result_.question = lexicon_.question("none");
  }
  note_unused_verbs(clauses);
  note_names_unused(clauses);
  note_person_unsaid();
  note_question_unanswered();
  note_repeated_grab();
  note_condition_without_consequence();
  result_.ok = !failed_;
  if (!result_.unknown_words.empty()) result_.confidence = std::min(result_.confidence, 0.8);
  return std::move(result_);
}

// A "don't" that names no task ("follow jane but dont", "... but dont it is"): what it takes
// back is not clear, so nothing said around it can be acted on.
void Run::says_no_to_nothing(const Clause& clause) {
  const auto words = said(clause.first, clause.last);
  refuse("says not to do a task it does not name" + (words.empty() ? std::string() : " ('" + words + "')"),
         "declined.what");
}

// The words of items [first, last) as they were said.
std::string Run::said(std::size_t first, std::size_t last) const {
  std::string words;
  for (std::size_t i = first; i < last; ++i) words += (words.empty() ? "" : " ") + items_[i].surface;
  return words;
}

// "pass me a dish from the dinner table just off one minute": a time said in a clause whose
// steps take no time is a word of something misheard, not a detail to drop.
void Run::note_time_unused(const Clause& clause, const std::vector<Frame>& steps, std::size_t start) {
  if (clause.seconds <= 0 || steps.size() <= start) return;
  for (std::size_t s = start; s < steps.size(); ++s)
    if (steps[s].seconds > 0) return;
  refuse("a time is said for a task that takes none", "unused_time");
}

// "bring me the coke not from the kitchen", "find someone who is not sitting": a negation inside
// a request says no to a detail no frame holds (a place or a look to avoid). Dropped, it would
// turn the request into its opposite: the robot would take the coke from the kitchen.
void Run::note_negation_unused(const Clause& clause) {
  if (clause.negation_in_args == 0 || clause.declined || clause.condition || clause.otherwise || !clause.ask.empty() ||
      any_class(clause, &VerbClass::says))
    return;
  refuse("a negation is said of a detail", "negated_detail", said(clause.negation_in_args - 1, clause.last));
}

// "the shelf in the kitchen": a place after a preposition right after another place.
bool Run::narrows_place_before(std::size_t i) const {
  std::size_t k = i;
  while (k > 0 && items_[k - 1].has(WordKind::article)) --k;
  if (k == 0 || !items_[k - 1].has(WordKind::preposition)) return false;
  --k;
  while (k > 0 && items_[k - 1].has(WordKind::preposition)) --k;  // "next to"
  return k > 0 && items_[k - 1].is_place();
}

// "the blue shirt that's lying on the bed": a pose said of a thing says only where it is.
bool Run::lies_where_it_is(std::size_t i) const {
  if (!items_[i].has(WordKind::pose) || items_[i].is_thing() || items_[i].is_place()) return false;
  std::size_t before = i;
  while (before > 0 && items_[before - 1].has(WordKind::relative)) --before;
  return before > 0 && items_[before - 1].is_thing();
}

// "take jane to the kitchen and the coke to the bedroom", "go to the kitchen and the bedroom":
// a name that no step holds was dropped, and the steps rest on the other words alone (the robot
// took the coke to Jane). A name is held as a frame's value, by its category, by a colour worn,
// or inside words a step says. Names of what is said no to are held by nothing, rightly; names
// a correction took back are gone from the items.
void Run::note_names_unused(const std::vector<Clause>& clauses) {
  if (failed_ || result_.steps.empty()) return;
  std::vector<bool> skip(items_.size(), false);
  const auto is_it = [](const auto& item) { return item.has(WordKind::pronoun) && item.value(WordKind::pronoun) == "it"; };
  for (const auto& clause : clauses) {
    if (clause.verb != nullptr) skip[static_cast<std::size_t>(clause.verb - items_.data())] = true;
    // "stop bringing me the coke": what the interruption is about is no task to hold names
    // ("continue to the kitchen" is no doing: its place must be held).
    const bool about_a_doing = clause.verb != nullptr && any_class(clause, &VerbClass::names_a_task) &&
                               clause.first < items_.size() && names_a_doing(clause.first);
    if (clause.declined || clause.words_are_text || about_a_doing)
      for (std::size_t i = clause.first; i < clause.last && i < items_.size(); ++i) skip[i] = true;
    // "stop it", "go on with it": what is stopped or let go on is the task under way.
    if (clause.verb != nullptr && any_class(clause, &VerbClass::names_a_task))
      for (std::size_t i = clause.first; i < clause.last && i < items_.size(); ++i)
        if (is_it(items_[i])) skip[i] = true;
  }
  std::set<std::string> values;
  std::vector<std::string> texts;
  for (const auto& step : result_.steps) detail::collect_strings(to_json(step), values, texts);
  // Whether a step is about a thing at all, so that an object noun ("item", "things") has
  // something to stand for.
  const bool holds_a_thing = std::any_of(result_.steps.begin(), result_.steps.end(), [](const Frame& step) {
    auto about_a_thing = [](const Frame& frame) {
      return !frame.object.empty() || !frame.category.empty() || frame.what == "objects" || frame.about_thing ||
             !frame.property.empty() || !frame.topic.empty() || !frame.text.empty() || !frame.info.empty();
    };
    return about_a_thing(step) || std::any_of(step.otherwise.begin(), step.otherwise.end(), about_a_thing);
  });
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const auto& item = items_[i];
    if (skip[i] || item.meanings == nullptr || lies_where_it_is(i)) continue;
    // "the kitchen shelf": the room names the location after it.
    if (item.has(WordKind::room) && i + 1 < items_.size() && items_[i + 1].has(WordKind::location)) continue;
    // "the shelf in the kitchen", "the coke from the shelf next to the sink": a place said of the
    // place before it narrows that place.
    if (item.is_place() && narrows_place_before(i)) continue;
    bool name = false, held = false;
    // "go meet name of the person at the entrance" (heard for "tell me the name of ..."): what is
    // asked about (a name, a pose, the biggest) is held as the step's info or property.
    for (const auto kind : {WordKind::info, WordKind::property}) {
      if (!item.has(kind) || item.has(WordKind::verb)) continue;
      name = true;
      held = held || values.contains(item.value(kind));
    }
    // "how many people item living room" (heard for "... are lying in the living room"): an
    // object noun said where no step is about a thing stands for words that were lost.
    // So does "it" ("tail the waving person in the laundry whats on it is").
    if ((item.has(WordKind::object_noun) || is_it(item)) && !item.has(WordKind::verb)) {
      name = true;
      held = held || holds_a_thing;
    }
    // "bring a drink to jane and a drink to me": the operator is a name too.
    if (item.has(WordKind::pronoun) && item.value(WordKind::pronoun) == "me" && !item.is_thing() && !item.is_place()) {
      name = true;
      // "tell me how many ...": a count or a description is told to the operator.
      held = values.contains("me") || std::any_of(result_.steps.begin(), result_.steps.end(), [](const Frame& step) {
               return frame_kind(step.task).reports && !step.to_person;
             });
    }
    for (const auto& meaning : *item.meanings) {
      if (!is_world_name(meaning.kind)) continue;
      name = true;
      held = held || values.contains(meaning.value) || (!meaning.category.empty() && values.contains(meaning.category)) ||
             (!meaning.clothing_color.empty() && values.contains(meaning.clothing_color));
    }
    held = held || std::any_of(texts.begin(), texts.end(), [&](const std::string& text) {
             return text.find(" " + item.surface + " ") != std::string::npos;
           });
    if (name && !held) {
      refuse("'" + item.surface + "' is said but no step holds it", "unused_name", item.surface);
      return;
    }
  }
}

// "a linens" (the generator's words), "one of the fabrics", "any of the apples": a name in the
// plural said of one.
bool Run::said_as_one(std::size_t i) const {
  std::size_t k = i;
  while (k > 0 && (items_[k - 1].surface == "the" || items_[k - 1].surface == "of")) --k;
  if (k == 0) return false;
  const auto& before = items_[k - 1].surface;
  const bool of = k < i && items_[k].surface == "of";
  return before == "a" || before == "an" || before == "one" || (of && before == "any");
}

// "put the apples in the dishwasher", "bring me some apples": an object said in the plural with
// no number is more than one, but how many is not said; taking one would do a part of it.
void Run::note_count_unsaid(const Clause& clause, const std::vector<Frame>& steps, std::size_t start) {
  for (const auto& arg : clause.args) {
    if (arg.kind != ArgKind::thing || !arg.object_in_plural || arg.quantity != Frame::one) continue;
    for (std::size_t s = start; s < steps.size(); ++s) {
      const auto& step = steps[s];
      const bool same = arg.object.empty() ? step.object.empty() && step.category == arg.category : step.object == arg.object;
      if (same && step.quantity == Frame::one && frame_kind(step.task).holds) {
        refuse("how many '" + items_[arg.first_item].surface + "' is not said", "how_many_things", items_[arg.first_item].surface);
        return;
      }
    }
  }
}

// "meet man that find robin" (heard for "greet the man beside Robin"): a person with no name, no
// look and no place is anyone anywhere; no request the robot can serve means that. After a trip
// ("go to the kitchen and find a person") it is anyone there.
void Run::note_person_unsaid() {
  if (failed_) return;
  for (const auto& step : result_.steps) {
    // "find the person in the kitchen and follow them": "them" is the person found.
    if ((step.person && !step.person->empty()) || (step.to_person && !step.to_person->empty())) return;
    const bool anyone = (step.person && step.person->empty()) || (step.to_person && step.to_person->empty()) ||
                        (step.about && step.about->empty());
    if (anyone) {
      refuse("a person is said with nothing that tells who", "task.person_or_object");
      return;
    }
    if (!step.to.empty()) return;  // the robot went somewhere: anyone there
  }
}

// "what is move over the person at the sink" (heard for "what is the pose of the person at the
// sink"): a command said as a question is answered, or it was not understood. So is a command
// that starts with a doing ("following the person ...", heard for "how many persons ..."):
// people ask a robot in the imperative.
void Run::note_question_unanswered() {
  if (failed_ || items_.empty()) return;
  const auto& first = items_[0];
  static const std::set<std::string> question_words{"what", "what is", "whats", "which", "which is", "who", "who is"};
  const bool question = question_words.contains(first.surface) || first.has(WordKind::how_many);
  const bool answers = std::any_of(result_.steps.begin(), result_.steps.end(), [](const Frame& step) {
    return frame_kind(step.task).reports || frame_kind(step.task).says;
  });
  if (question && !answers) {
    refuse("a question with no answer", "none");
    return;
  }
  if (names_a_doing(0) && !any_meaning_names_a_task(first)) refuse("a command that starts with a doing", "none");
}

// "give a grey shirt on the washing machine and give it to me": the same object taken twice is
// one request heard twice, or two taken for one; a category ("a drink, then a drink for Jane") may be.
void Run::note_repeated_grab() {
  if (failed_) return;
  const auto& steps = result_.steps;
  for (std::size_t a = 0; a < steps.size(); ++a) {
    if (!frame_kind(steps[a].task).holds || steps[a].object.empty()) continue;
    // Taken again to go elsewhere ("take the coke to the kitchen and then bring it back to me",
    // "bring me a coke and bring jane a coke") is no repeat: only the same pair of steps is.
    const auto same_pair = [&steps](std::size_t a, std::size_t b) {
      const bool a_last = a + 1 == steps.size(), b_last = b + 1 == steps.size();
      return steps[a] == steps[b] && a_last == b_last && (a_last || steps[a + 1] == steps[b + 1]);
    };
    for (std::size_t b = a + 1; b < steps.size(); ++b)
      if (same_pair(a, b)) {
        refuse("'" + steps[a].object + "' is taken twice", "reference", steps[a].object);
        return;
      }
  }
}

// The parse is refused: one more error, and the first question asked back.
void Run::refuse(const std::string& error, const std::string& question, const std::string& thing) {
  failed_ = true;
  result_.error += (result_.error.empty() ? "" : "; ") + error;
  if (result_.question.empty()) result_.question = lexicon_.question(question, thing);
}

// "if the milk is in the refrigerator", and nothing after it: a test with nothing to do when it
// holds (and no alternative) is half a command, which the robot asks the rest of.
void Run::note_condition_without_consequence() {
  const auto& steps = result_.steps;
  if (failed_ || steps.empty() || !steps.back().condition || !steps.back().otherwise.empty()) return;
  refuse("nothing to do when the condition holds", "condition.then");
}

// Verbs said that head no clause: "can you to release where the toothpaste is" is a question
// about the toothpaste only if "release" is dropped, "how many people in guiding living room" a
// count only if "guiding" is. Steps that leave out a task asked for are not what was asked:
// the robot asks instead. The corpora's texts have none, with or without punctuation; heard
// words have them where the recogniser swapped a word for a verb.
void Run::note_unused_verbs(const std::vector<Clause>& clauses) {
  std::vector<bool> explained(items_.size(), false);
  for (const auto& clause : clauses) {
    if (clause.verb != nullptr) explained[static_cast<std::size_t>(clause.verb - items_.data())] = true;
    if (clause.words_are_text)
      for (std::size_t i = clause.first; i < clause.last && i < items_.size(); ++i) explained[i] = true;
  }
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const auto& item = items_[i];
    if (explained[i] || !(item.has(WordKind::verb) || item.has(WordKind::simple_task))) continue;
    if (item.has(WordKind::arrival)) continue;  // "wait for jane to come": how the wait ends
    // "stop following me": the task stopped.
    if (i >= 1 && explained[i - 1] && names_a_doing(i) && any_meaning_names_a_task(items_[i - 1])) continue;
    // "i would like to get a coke": the verb right after "verb to" is what the first verb wants.
    if (i >= 2 && explained[i - 2] && items_[i - 2].has(WordKind::verb) &&
        items_[i - 1].value(WordKind::preposition) == "to" && items_[i - 1].surface == "to")
      continue;
    bool names = std::any_of(item.meanings->begin(), item.meanings->end(),
                             [](const Meaning& meaning) { return is_world_name(meaning.kind); });
    if (!names && !item.is_thing()) result_.unused_verbs.push_back(item.surface);
  }
  if (result_.unused_verbs.empty() || result_.steps.empty()) return;
  const auto& verb = result_.unused_verbs.front();
  refuse("no task for the verb '" + verb + "'", "unused_verb", verb);
}

}  // namespace reading

using reading::Run;

Parser::Parser(const Vocabulary& vocabulary, const LanguageFile& language)
    : lexicon_(std::make_shared<Lexicon>(vocabulary, language)) {}

Parser::Parser(std::shared_ptr<const Lexicon> lexicon) : lexicon_(std::move(lexicon)) {}

ParseResult Parser::parse(std::string_view text) const { return Run(*lexicon_, text).parse(); }

}  // namespace errand::language
