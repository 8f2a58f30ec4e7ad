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

#include "errand/common/text.hpp"

namespace errand::language {
namespace {

enum class Role { none, to, from, on, at, of, with, for_ };

Role role_of(const std::string& value) {
  if (value == "to") return Role::to;
  if (value == "from") return Role::from;
  if (value == "on") return Role::on;
  if (value == "at") return Role::at;
  if (value == "of") return Role::of;
  if (value == "with") return Role::with;
  if (value == "for") return Role::for_;
  return Role::none;
}

struct Item {
  std::size_t begin = 0, end = 0;  // word span
  const std::vector<Meaning>* meanings = nullptr;
  std::string surface;
  bool comma = false;     // "," or ":"
  bool full_stop = false; // ".", "!", "?", ";"

  [[nodiscard]] const Meaning* get(WordKind kind) const {
    if (meanings == nullptr) return nullptr;
    for (const auto& meaning : *meanings)
      if (meaning.kind == kind) return &meaning;
    return nullptr;
  }
  [[nodiscard]] bool has(WordKind kind) const { return get(kind) != nullptr; }
  [[nodiscard]] const std::string& value(WordKind kind) const {
    static const std::string none;
    const auto* meaning = get(kind);
    return meaning == nullptr ? none : meaning->value;
  }
  // A number said in words or digits ("thirty", "30"); -1 when the item is none.
  [[nodiscard]] long number() const {
    const auto* meaning = get(WordKind::number);
    if (meaning == nullptr || meaning->value.empty() || meaning->value.size() > 6) return -1;
    return std::stol(meaning->value);
  }
  [[nodiscard]] bool unknown() const { return meanings == nullptr && !comma && !full_stop; }
  [[nodiscard]] bool boundary() const { return comma || full_stop; }
  [[nodiscard]] bool is_place() const { return has(WordKind::room) || has(WordKind::location); }
  [[nodiscard]] bool is_thing() const {
    return has(WordKind::object) || has(WordKind::category) || has(WordKind::object_noun);
  }
  // Words that only hold a sentence together: skipped wherever they stand.
  [[nodiscard]] bool is_glue() const {
    return has(WordKind::article) || has(WordKind::filler) || has(WordKind::relative) || has(WordKind::number) ||
           has(WordKind::quantity) || has(WordKind::arrival);
  }
};

enum class ArgKind { person, thing, place, it, me, here, there, self, topic, info, property, count, answer_kind };

struct Arg {
  Role role = Role::none;
  ArgKind kind = ArgKind::thing;
  std::size_t first_item = 0;
  PersonRef person;        // person (pronoun "them": filled on resolution)
  bool person_pronoun = false;
  bool plural = false;
  std::string object;      // thing
  std::string category;    // thing
  Place place;             // place
  std::string value;       // topic id, info, property, answer kind
  const Item* item = nullptr;
  int quantity = Frame::one;  // thing: "two apples", "all the drinks"
  bool restricts = false;     // place: said of the thing before it ("the apple that is on the counter")
};

struct Clause {
  const Item* verb = nullptr;
  std::vector<std::string> verb_classes;  // from the verb's meanings, in lexicon order
  std::string simple_task;
  bool simple_task_of_place = false;  // the simple task takes a place, or none (place_tasks)
  std::vector<Arg> args;
  std::vector<std::string> unknown;
  std::size_t first = 0, last = 0;  // items after the verb: [first, last)
  bool condition = false;
  bool negated = false;
  bool otherwise = false;
  bool ends_sentence = false;
  mutable bool words_are_text = false;  // set when the clause's words are what to say or hear
  // Version 2.
  bool declined = false;         // "don't bring me the coke": said not to be done
  std::string order;             // "first", "before", "after": when this clause happens
  std::string except;            // "but not the milk": the object not to choose
  std::string ask;               // "location", "contents", "presence": a question
  std::size_t ask_item = 0;      // where the question word is
  std::string pick;              // "the heaviest drink": the property to pick by
  long seconds = 0;              // "wait 30 seconds"
  bool arrival_me = false;       // "until I come back"
  bool arrives = false;          // "when Jane arrives"
  std::vector<std::string> slot_unknown;  // unknown words where a name had to be
  std::string person_by_person;  // "the person next to Jane": a person placed by another one
};

struct Context {
  std::string object, category;   // latest object step
  bool object_grabbed = false;    // the latest object step holds it (grab), so "bring it" needs no grab
  int quantity = Frame::one;      // of the latest object step: "them" after "two apples" is two
  Place object_from;              // where the latest grab took it from
  std::optional<PersonRef> person;
  Place place;
};

PersonRef operator_ref() {
  PersonRef me;
  me.me = true;
  return me;
}

PersonRef identity(const PersonRef& person) {
  PersonRef out = person;
  out.at.clear();
  return out;
}

bool has_identity(const PersonRef& person) {
  return person.me || !person.name.empty() || !person.gesture.empty() || !person.pose.empty() || person.clothing;
}

class ClauseBuilder;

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
  // After a correction: where the rest of the command goes on. "..., sorry, their right arm, in
  // the living room": the pause before a preposition goes, so the place still belongs to it.
  [[nodiscard]] std::size_t rest_after(std::size_t r1) const {
    bool continues = r1 + 1 < items_.size() && items_[r1].comma && items_[r1 + 1].has(WordKind::preposition) &&
                     !items_[r1 + 1].has(WordKind::verb);
    return continues ? r1 + 1 : r1;
  }
  [[nodiscard]] int slot_kind(std::size_t i) const;
  std::vector<Clause> make_clauses();
  bool connective_ends_clause(std::size_t i) const;
  bool continues_person(std::size_t i) const;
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
    if (!skippable) return retell_tail(marker, r0, r1, resume);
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
  auto verb_is = [&](const char* name) {
    return std::find(clause.verb_classes.begin(), clause.verb_classes.end(), name) != clause.verb_classes.end();
  };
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
  bool excepting = false;           // after "but not": the next thing is not to be chosen
  bool restricting = false;         // after "the apple that is": a place said of that thing
  std::size_t restricted_thing = 0;  // args index of that thing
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
      ++i;
      continue;
    }
    if (item.has(WordKind::except)) {
      excepting = true;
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
      if (unit == "half") {
        clause.seconds += last_unit / 2;
      } else {
        last_unit = unit == "hour" ? 3600 : unit == "minute" ? 60 : 1;
        clause.seconds = std::min<long>(clause.seconds + (number >= 0 ? number : 1) * last_unit, 24L * 3600);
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
    if (item.has(WordKind::topic) && (item.end - item.begin > 1 || verb_is("talk") || !item.is_thing())) {
      Arg arg;
      arg.kind = ArgKind::topic;
      arg.value = item.get(WordKind::topic)->value;
      push(arg, i);
      ++i;
      continue;
    }
    if (item.has(WordKind::count)) {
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
      name_is_place = role == Role::from || role == Role::on || role == Role::at ||
                      (role == Role::to && (verb_is("navigate") || (have_person && (verb_is("guide") || verb_is("follow"))))) ||
                      (role == Role::none && verb_is("navigate") && clause.verb_classes.size() == 1);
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
    if (item.is_thing() && excepting) {
      excepting = false;
      const auto* object = item.get(WordKind::object);
      clause.except = object != nullptr ? object->value : item.value(WordKind::category);
      if (clause.except.empty()) clause.slot_unknown.push_back(item.surface);  // "but not anything"
      ++i;
      continue;
    }
    if (item.is_thing()) {
      Arg arg;
      arg.kind = ArgKind::thing;
      arg.quantity = take_quantity();
      if (const auto* object = item.get(WordKind::object)) {
        arg.object = object->value;
        arg.category = object->category;
      } else if (const auto* category = item.get(WordKind::category)) {
        arg.category = category->value;
        arg.plural = category->plural;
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
  return i;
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
    if (item.has(WordKind::verb) || item.has(WordKind::simple_task) || item.has(WordKind::condition) ||
        item.has(WordKind::otherwise) || item.has(WordKind::count))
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
          !item.is_thing() && !item.has(WordKind::topic) && !item.has(WordKind::count))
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
      bool waits = std::find(clause.verb_classes.begin(), clause.verb_classes.end(), "wait") != clause.verb_classes.end();
      if (waits && item.has(WordKind::arrival)) {
        ++end;  // "wait until I come back": coming is how the wait ends, not a new task
        continue;
      }
      bool after_glue = end > j && (items_[end - 1].has(WordKind::article) || items_[end - 1].has(WordKind::preposition));
      if ((item.has(WordKind::verb) || item.has(WordKind::simple_task)) && !after_glue &&
          !item.has(WordKind::person_name) && !item.is_thing() && !item.is_place() && clause.verb != nullptr) {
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
    std::string said;
    for (std::size_t i = clause.verb != nullptr ? static_cast<std::size_t>(clause.verb - items_.data()) : clause.first;
         i < clause.last; ++i) {
      if (!said.empty()) said += ' ';
      said += items_[i].surface;
    }
    error = "missing " + what + " in '" + said + "'";
  }
  if (result_.error.empty()) result_.error = error;
  else result_.error += "; " + error;
  if (result_.question.empty()) result_.question = lexicon_.question(slot, thing);
}

// A pronoun the speaker left out ("take cup, give Michael").
Arg implicit(ArgKind kind) {
  Arg arg;
  arg.kind = kind;
  arg.person_pronoun = kind == ArgKind::person;
  return arg;
}

// Builds the frames of one clause.
class ClauseBuilder {
 public:
  ClauseBuilder(Run& run, const Clause& clause, Context& context, std::vector<Frame>& out)
      : run_(run), clause_(clause), context_(context), out_(out) {}

  void build();

 private:
  [[nodiscard]] bool verb_is(const char* name) const {
    return std::find(clause_.verb_classes.begin(), clause_.verb_classes.end(), name) != clause_.verb_classes.end();
  }
  const Arg* find(ArgKind kind, std::initializer_list<Role> roles = {}) const {
    for (const auto& arg : clause_.args) {
      if (arg.kind != kind) continue;
      if (roles.size() == 0 || std::find(roles.begin(), roles.end(), arg.role) != roles.end()) return &arg;
    }
    return nullptr;
  }
  const Arg* thing() const {
    for (const auto& arg : clause_.args)
      if (arg.kind == ArgKind::thing || arg.kind == ArgKind::it) return &arg;
    // "grab the drinks and bring them to me": "them" is the object when no person was named.
    if (!context_.person && (!context_.object.empty() || !context_.category.empty()))
      for (const auto& arg : clause_.args)
        if (arg.kind == ArgKind::person && arg.person_pronoun) {
          implicit_it_.quantity = arg.quantity;  // "both of them"
          return &implicit_it_;
        }
    return nullptr;
  }
  // Things named after the first one in the same clause ("the cup and the plate").
  std::vector<const Arg*> more_things(const Arg& first) const {
    std::vector<const Arg*> more;
    if (first.kind != ArgKind::thing) return more;
    for (const auto& arg : clause_.args)
      if (&arg != &first && arg.kind == ArgKind::thing && arg.first_item > first.first_item &&
          (!arg.object.empty() || !arg.category.empty()))
        more.push_back(&arg);
    return more;
  }
  // The latest object, for a verb said without its object ("take cup, give Michael").
  const Arg* implicit_thing() const {
    if (context_.object.empty() && context_.category.empty()) return nullptr;
    return &implicit_it_;
  }
  // The person a clause is about (not "me"); a person verb said without one means the latest.
  const Arg* person(std::initializer_list<Role> roles = {}) const {
    bool them_is_thing = !context_.person && thing() == &implicit_it_;
    for (const auto& arg : clause_.args) {
      if (arg.kind != ArgKind::person) continue;
      if (roles.size() != 0 && std::find(roles.begin(), roles.end(), arg.role) == roles.end()) continue;
      if (arg.person_pronoun && them_is_thing) continue;  // "bring them to Axel": them are the things
      return &arg;
    }
    return nullptr;
  }
  // "put them in the dishwasher": "them" read as a person took the place as where they are.
  Place place_of_them() const {
    if (thing() != &implicit_it_) return {};
    for (const auto& arg : clause_.args)
      if (arg.kind == ArgKind::person && arg.person_pronoun && !arg.person.at.empty()) return arg.person.at;
    return {};
  }
  const Arg* implicit_person() const {
    if (!context_.person) return nullptr;
    return &implicit_them_;
  }
  // The first place said in one of roles; restricted says whether a place said of a thing
  // ("the cup that is on the table") may be it.
  Place place(std::initializer_list<Role> roles, bool restricted = true) const {
    for (const auto& arg : clause_.args) {
      if (roles.size() != 0 && std::find(roles.begin(), roles.end(), arg.role) == roles.end()) continue;
      if (arg.restricts && !restricted) continue;
      if (arg.kind == ArgKind::place) return arg.place;
      if (arg.kind == ArgKind::here) return "here";
      if (arg.kind == ArgKind::there) return context_.place.empty() ? "there" : context_.place;
    }
    return {};
  }
  PersonRef resolve(const Arg& arg) {
    PersonRef person = arg.person;
    if (arg.person_pronoun) {
      if (context_.person) {
        Place at = person.at;
        person = identity(*context_.person);
        if (!at.empty()) person.at = at;
      } else if (person.empty()) {
        missing("task.person_or_object", "person ('" + (arg.item != nullptr ? arg.item->surface : std::string("them")) +
                                             "' refers to no one)");
      }
    }
    if (person.at == "there" && !context_.place.empty()) person.at = context_.place;
    return person;
  }
  // The object or category a thing argument names; "it" is the latest object step's.
  bool resolve_thing(const Arg& arg, Frame& frame) {
    if (arg.kind == ArgKind::it) {
      if (context_.object.empty() && context_.category.empty()) return false;
      frame.object = context_.object;
      frame.category = context_.category;
      frame.quantity = arg.quantity != Frame::one ? arg.quantity : context_.quantity;
      return true;
    }
    frame.object = arg.object;
    frame.category = arg.category;
    frame.quantity = arg.quantity;
    return !frame.object.empty() || !frame.category.empty();
  }
  // What to pick by and what not to choose, said with the thing ("the heaviest drink, but not
  // the milk"); only for a thing newly named in this clause.
  void choose(const Arg& arg, Frame& frame) const {
    if (arg.kind != ArgKind::thing) return;
    if (const Arg* property = find(ArgKind::property)) frame.pick = property->value;
    frame.except = clause_.except;
  }
  void emit(Frame frame) {
    if (!frame.object.empty() || !frame.category.empty()) {
      context_.object = frame.object;
      context_.category = frame.category;
      context_.object_grabbed = frame.task == "grab";
      context_.quantity = frame.quantity;
      if (frame.task == "grab") context_.object_from = frame.from;
      else if (frame.task == "find_object") context_.object_from.clear();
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
  void missing(const std::string& slot, const std::string& what, const std::string& thing = "") {
    run_.missing(clause_, slot, what, thing);
  }

  void navigate();
  void find_target(bool people_only);
  void fetch(bool delivers);
  void put();
  void person_task(const char* task);
  void guide();
  void inform();
  void answer();
  void count();
  void describe();
  void tell_info();
  void simple_task();
  void hear();
  void wait();
  void ask();
  void test();
  // Grab of a newly named object (or of "it" when it was only found), then deliver to a recipient.
  void grab_then(const Arg& thing_arg, const Place& from, bool deliver, std::optional<PersonRef> to_person, Place to_place);
  std::string said_text(std::size_t first, std::size_t last) const;

  Run& run_;
  const Clause& clause_;
  Context& context_;
  std::vector<Frame>& out_;
  mutable Arg implicit_it_ = implicit(ArgKind::it);
  Arg implicit_them_ = implicit(ArgKind::person);
};

std::string ClauseBuilder::said_text(std::size_t first, std::size_t last) const {
  std::string text;
  for (std::size_t i = first; i < last; ++i) {
    if (run_.items_[i].boundary()) continue;
    if (!text.empty()) text += ' ';
    text += run_.items_[i].surface;
  }
  return text;
}

void ClauseBuilder::navigate() {
  Place to = place({});
  if (to.empty() && find(ArgKind::me)) to = "me";
  if (!to.empty()) {
    Frame frame;
    frame.task = "navigate";
    frame.to = to;
    emit(std::move(frame));
    return;
  }
  if (const auto* who = person()) {  // "go to Jane": find her
    Frame frame;
    frame.task = "find_person";
    frame.person = run_.failed_ ? who->person : resolve(*who);
    emit(std::move(frame));
    return;
  }
  missing("navigate.to", "place");
}

void ClauseBuilder::find_target(bool people_only) {
  const Arg* who = person();
  const Arg* what = people_only ? nullptr : thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) {
    Frame frame;
    frame.task = "find_person";
    PersonRef target = resolve(*who);
    if (target.at.empty()) target.at = place({Role::at, Role::on, Role::none, Role::to});
    frame.person = target;
    emit(std::move(frame));
    return;
  }
  if (what != nullptr) {
    Frame frame;
    frame.task = "find_object";
    if (!resolve_thing(*what, frame)) {
      missing("find.target", "object");
      return;
    }
    frame.at = place({Role::at, Role::on, Role::none, Role::from});
    choose(*what, frame);
    emit(std::move(frame));
    return;
  }
  missing(people_only ? "greet.person" : "find.target", people_only ? "person" : "object or person");
}

void ClauseBuilder::grab_then(const Arg& thing_arg, const Place& from, bool deliver, std::optional<PersonRef> to_person,
                              Place to_place) {
  Frame grab;
  grab.task = "grab";
  if (!resolve_thing(thing_arg, grab)) {
    missing(deliver ? "bring.object" : "grab.object", "object");
    return;
  }
  bool already_held = thing_arg.kind == ArgKind::it && context_.object_grabbed;
  std::string object = grab.object, category = grab.category;
  int quantity = grab.quantity;
  choose(thing_arg, grab);
  if (!already_held || !deliver) {
    grab.from = from.empty() && thing_arg.kind == ArgKind::it ? context_.object_from : from;
    emit(grab);
  }
  if (!deliver) return;
  Frame frame;
  frame.task = "deliver";
  frame.object = object;
  frame.category = category;
  frame.quantity = quantity;
  if (to_person) frame.to_person = to_person;
  else frame.to = to_place;
  emit(std::move(frame));
}

void ClauseBuilder::fetch(bool delivers) {
  const Arg* what = thing();
  const Arg* who = person();
  const Arg* me = find(ArgKind::me);
  bool generic = what != nullptr && what->kind == ArgKind::thing && what->object.empty() && what->category.empty();
  if (what == nullptr && !generic && delivers && (who != nullptr || me != nullptr) && place({Role::to}).empty()) {
    what = implicit_thing();  // "take cup, give Michael": give it
  }
  if (what == nullptr || generic) {
    // "take Jane to the kitchen", "bring them to the exit": a person argument makes it guiding.
    if (who != nullptr && (verb_is("guide") || delivers)) {
      guide();
      return;
    }
    Place to = place({Role::to});
    if (!to.empty() && !generic) {  // "get to the kitchen"
      Frame frame;
      frame.task = "navigate";
      frame.to = to;
      emit(std::move(frame));
      return;
    }
    missing(delivers ? "bring.object" : "grab.object", "object");
    return;
  }
  Place from = place({Role::from, Role::at, Role::on});
  for (const auto& arg : clause_.args)
    if (arg.kind == ArgKind::place && arg.restricts) from = arg.place;  // "the apple that is on the counter"
  // "take plate tv stand": a place said right after the object, its preposition dropped.
  if (from.empty() && !delivers) {
    for (const auto& arg : clause_.args)
      if (arg.role == Role::none && arg.kind == ArgKind::place && arg.first_item > what->first_item) {
        from = arg.place;
        break;
      }
  }
  std::optional<PersonRef> to_person;
  Place to_place;
  if (who != nullptr && who->role != Role::of) to_person = resolve(*who);
  else if (me != nullptr) to_person = operator_ref();
  Place destination = place({Role::to});
  if (!to_person && !destination.empty()) to_place = destination;
  bool deliver = delivers || to_person.has_value() || !to_place.empty();
  if (deliver && !to_person && to_place.empty()) to_person = operator_ref();  // "bring the cup"
  grab_then(*what, from, deliver, to_person, to_place);
  // "bring me the apple and the peach": each thing named, in turn, never only the first.
  for (const Arg* other : more_things(*what)) grab_then(*other, from, deliver, to_person, to_place);
}

void ClauseBuilder::put() {
  const Arg* what = thing();
  if (what == nullptr && (!place({Role::on, Role::at, Role::to, Role::none}).empty() || !place_of_them().empty()))
    what = implicit_thing();
  if (what == nullptr) {
    missing("place.object", "object");
    return;
  }
  Frame frame;
  frame.task = "place";
  if (!resolve_thing(*what, frame)) {
    missing("place.object", "object");
    return;
  }
  Place on = place({Role::on, Role::at, Role::to, Role::none}, false);
  if (on.empty()) on = place_of_them();
  if (on.empty()) {
    missing("place.on", "place", frame.object.empty() ? "the " + frame.category : "the " + frame.object);
    return;
  }
  // "put the cup on the table": take it first; "find the cup and put it on the table" too.
  if (what->kind == ArgKind::thing || !context_.object_grabbed) {
    Frame grab;
    grab.task = "grab";
    grab.object = frame.object;
    grab.category = frame.category;
    grab.quantity = frame.quantity;
    grab.from = place({Role::from});
    for (const auto& arg : clause_.args)
      if (arg.kind == ArgKind::place && arg.restricts) grab.from = arg.place;
    if (what->kind != ArgKind::thing && grab.from.empty()) grab.from = context_.object_from;
    choose(*what, grab);
    emit(std::move(grab));
  }
  frame.on = on;
  emit(std::move(frame));
  for (const Arg* other : more_things(*what)) {  // "put the cup and the plate in the sink"
    Frame grab;
    grab.task = "grab";
    resolve_thing(*other, grab);
    grab.from = place({Role::from});
    Frame put_down;
    put_down.task = "place";
    resolve_thing(*other, put_down);
    put_down.on = on;
    emit(std::move(grab));
    emit(std::move(put_down));
  }
}

void ClauseBuilder::person_task(const char* task) {
  const Arg* who = person();
  if (who == nullptr) {
    if (std::string(task) == "greet" && clause_.verb != nullptr && clause_.verb->has(WordKind::topic)) {
      Frame frame;  // "introduce yourself"
      frame.task = "talk";
      frame.topic = clause_.verb->get(WordKind::topic)->value;
      emit(std::move(frame));
      return;
    }
    if (std::string(task) == "follow" && find(ArgKind::me)) {
      Frame frame;
      frame.task = task;
      frame.person = operator_ref();
      emit(std::move(frame));
      return;
    }
    who = implicit_person();
    if (who == nullptr) {
      missing(std::string(task) + ".person", "person");
      return;
    }
  }
  Frame frame;
  frame.task = task;
  PersonRef target = resolve(*who);
  if (std::string(task) == "follow") {
    frame.from = place({Role::from});
    frame.to = place({Role::to});
    if (target.at.empty()) target.at = place({Role::at});
  } else if (target.at.empty()) {
    target.at = place({Role::at, Role::none});
  }
  frame.person = target;
  emit(std::move(frame));
}

void ClauseBuilder::guide() {
  const Arg* who = person();
  if (who == nullptr) who = implicit_person();
  if (who == nullptr) {
    missing("guide.person", "person");
    return;
  }
  Frame frame;
  frame.task = "guide";
  frame.person = resolve(*who);
  frame.from = place({Role::from});
  frame.to = place({Role::to, Role::none});
  if (frame.to.empty() && find(ArgKind::me)) frame.to = "me";
  if (frame.to.empty() && frame.person && !frame.person->at.empty() && who->role == Role::none) {
    frame.to = frame.person->at;  // "guide jane kitchen": the only place said is the destination
    frame.person->at.clear();
  }
  if (frame.to.empty()) {
    missing("guide.to", "place", "them");
    return;
  }
  emit(std::move(frame));
}

void ClauseBuilder::count() {
  Frame frame;
  frame.task = "count";
  const Arg* who = person();
  const Arg* what = thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) {
    frame.what = "persons";
    PersonRef filter = resolve(*who);
    frame.at = filter.at;
    filter.at.clear();
    if (!filter.empty()) frame.person = filter;
  } else if (what != nullptr) {
    frame.what = "objects";
    resolve_thing(*what, frame);
  } else {
    missing("count.what", "what to count");
    return;
  }
  if (frame.at.empty()) frame.at = place({Role::at, Role::on, Role::none});
  if (frame.at.empty()) {
    missing("count.at", "place", frame.what == "persons" ? "the people" : "them");
    return;
  }
  emit(std::move(frame));
}


void ClauseBuilder::describe() {
  Frame frame;
  frame.task = "describe";
  frame.property = find(ArgKind::property)->value;
  if (const Arg* what = thing(); what != nullptr && what->kind == ArgKind::thing) {
    frame.category = what->category;
    if (frame.category.empty()) frame.object = what->object;
  }
  frame.at = place({Role::at, Role::on, Role::none, Role::from});
  // "how many dishes are on the table and what the biggest one is": the same things, same place.
  bool follows_count = !out_.empty() && (out_.back().task == "count" || out_.back().task == "describe");
  if (frame.at.empty() && follows_count) {
    frame.at = out_.back().at;
    if (frame.category.empty() && frame.object.empty()) frame.category = out_.back().category;
  }
  if (frame.at.empty()) {
    missing("describe.at", "place");
    return;
  }
  emit(std::move(frame));
}

void ClauseBuilder::tell_info() {
  Frame frame;
  frame.task = "tell_info";
  const Arg* info = find(ArgKind::info);
  frame.info = info->value;
  const Arg* about = nullptr;
  const Arg* to = nullptr;
  for (const auto& arg : clause_.args) {
    if (arg.kind != ArgKind::person) continue;
    bool after_info = arg.first_item > info->first_item;
    if (arg.role == Role::to || arg.role == Role::for_) to = to != nullptr ? to : &arg;
    else if (about == nullptr && (arg.role == Role::of || after_info)) about = &arg;
    else if (to == nullptr && !after_info) to = &arg;  // "tell Jane the name of ..."
    else if (about == nullptr) about = &arg;
  }
  if (about == nullptr) {
    missing("tell_info.about", "person");
    return;
  }
  frame.about = resolve(*about);
  if (to != nullptr) frame.to_person = resolve(*to);
  else frame.to_person = operator_ref();
  emit(std::move(frame));
}

void ClauseBuilder::answer() {
  Frame frame;
  frame.task = "answer";
  const Arg* kind = find(ArgKind::answer_kind);
  frame.kind = kind != nullptr ? kind->value : "question";
  if (const Arg* who = person()) {
    PersonRef target = resolve(*who);
    if (target.at.empty()) target.at = place({Role::at});
    frame.person = target;
  } else if (kind == nullptr) {
    missing("answer.kind", "question or quiz");
    return;
  }
  emit(std::move(frame));
}

// say / tell / no verb: talking, or telling a count, a property or a person's information.
void ClauseBuilder::inform() {
  if (find(ArgKind::count) != nullptr) return count();
  if (find(ArgKind::property) != nullptr) return describe();
  if (const Arg* info = find(ArgKind::info); info != nullptr) {
    for (const auto& arg : clause_.args)
      if (arg.kind == ArgKind::person && (arg.role == Role::of || arg.first_item > info->first_item)) return tell_info();
  }
  if (find(ArgKind::it) != nullptr && find(ArgKind::topic) == nullptr && !out_.empty()) {
    // "find out the name of the person at the shelf and tell it to the person at the sink"
    Frame& told = out_.back();
    bool informed = told.task == "tell_info" || told.task == "count" || told.task == "describe";
    const Arg* to = person({Role::to, Role::none});
    if (informed && to != nullptr) {
      told.to_person = resolve(*to);
      return;
    }
    if (informed && find(ArgKind::me) != nullptr) return;
  }
  Frame frame;
  frame.task = "talk";
  std::size_t text_end = clause_.last;
  if (const Arg* topic = find(ArgKind::topic)) {
    frame.topic = topic->value;
  }
  const Arg* to = nullptr;
  for (const auto& arg : clause_.args)
    if (arg.kind == ArgKind::person && (arg.role == Role::to || arg.role == Role::none)) {
      to = &arg;
      break;
    }
  if (to != nullptr) {
    frame.to_person = resolve(*to);
    if (to->role == Role::to && to->first_item > clause_.first) text_end = std::min(text_end, to->first_item - 1);
  } else if (const Arg* me = find(ArgKind::me); me != nullptr && (frame.topic.empty() || me->role != Role::none || true)) {
    frame.to_person = operator_ref();
    if (me->role == Role::to) text_end = std::min(text_end, me->first_item);
  }
  if (frame.topic.empty()) {
    if (clause_.verb == nullptr) {
      missing("none", "task");
      return;
    }
    std::size_t first = clause_.first;
    if (frame.to_person && frame.to_person->me && first < clause_.last && run_.items_[first].has(WordKind::pronoun) &&
        run_.items_[first].get(WordKind::pronoun)->value == "me")
      ++first;  // "tell me hello": the text starts after "me"
    frame.text = said_text(first, text_end);
    clause_.words_are_text = true;
    if (frame.text.empty()) {
      missing("talk.content", "what to say");
      return;
    }
  }
  emit(std::move(frame));
}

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
    frame.person = target;
    clause_.words_are_text = true;  // the unknown words are the name, not dropped
    run_.result_.confidence = std::min(run_.result_.confidence, 0.5);
  } else {
    missing("task.person_or_object", "person or object");
    return;
  }
  emit(std::move(frame));
}

void ClauseBuilder::hear() {
  Frame frame;
  frame.task = "hear";
  frame.text = said_text(clause_.first, clause_.last);
  clause_.words_are_text = true;
  emit(std::move(frame));
}

// "wait for me at the entrance", "wait until Jane comes", "wait here for two minutes".
void ClauseBuilder::wait() {
  Frame frame;
  frame.task = "wait";
  frame.seconds = static_cast<int>(clause_.seconds);
  if (const Arg* who = person()) {
    PersonRef target = resolve(*who);
    frame.at = target.at;  // "wait for Jane at the entrance": where to wait
    target.at.clear();
    frame.wait_for = target;
  } else if (find(ArgKind::me) != nullptr || clause_.arrival_me) {
    frame.wait_for = operator_ref();
  }
  if (frame.at.empty()) frame.at = place({Role::at, Role::on, Role::none, Role::from});
  if (frame.at == "here") frame.at.clear();  // where the robot is
  if (!frame.wait_for && frame.seconds <= 0) {
    missing("wait.what", "whom or how long to wait for");
    return;
  }
  emit(std::move(frame));
}

// A question the robot answers: where a thing or person is, what is on a place, whether a
// thing or person is somewhere. Told to the person named before the question, else the operator.
void ClauseBuilder::ask() {
  Frame frame;
  frame.task = "tell_info";
  frame.info = clause_.ask;
  const Arg* to = nullptr;
  const Arg* about_person = nullptr;
  const Arg* about_thing = nullptr;
  for (const auto& arg : clause_.args) {
    bool before = arg.first_item < clause_.ask_item;
    if (arg.kind == ArgKind::person) {
      if (before) {
        if (to == nullptr) to = &arg;  // "tell Jane where the cornflakes are"
      } else if (about_person == nullptr && arg.role != Role::for_) {
        about_person = &arg;
      } else if (to == nullptr) {
        to = &arg;
      }
    } else if ((arg.kind == ArgKind::thing || arg.kind == ArgKind::it) && about_thing == nullptr && !before) {
      about_thing = &arg;
    }
  }
  Place at = place({Role::at, Role::on, Role::none, Role::from, Role::to});
  if (at == "here") at.clear();
  // "is there anything on the counter?": a question about what is there.
  bool anything = about_thing != nullptr && about_thing->kind == ArgKind::thing && about_thing->object.empty() &&
                  about_thing->category.empty();
  if (anything && about_person == nullptr && !at.empty()) frame.info = "contents";
  if (frame.info == "contents") {
    if (at.empty()) {
      missing("ask.about", "place");
      return;
    }
    frame.about_thing = ThingRef{"", "", at};
  } else if (about_person != nullptr && (about_thing == nullptr || about_person->first_item < about_thing->first_item)) {
    PersonRef target = resolve(*about_person);
    if (target.at.empty()) target.at = at;
    frame.about = target;
  } else if (about_thing != nullptr) {
    Frame thing;
    if (!resolve_thing(*about_thing, thing)) {
      missing("ask.about", "object ('" + about_thing->item->surface + "' refers to nothing)");
      return;
    }
    frame.about_thing = ThingRef{thing.object, thing.object.empty() ? thing.category : "", at};
  } else {
    missing("ask.about", "what the question is about");
    return;
  }
  frame.to_person = to != nullptr ? resolve(*to) : operator_ref();
  std::string object = frame.about_thing ? frame.about_thing->object : "";
  std::string category = frame.about_thing ? frame.about_thing->category : "";
  emit(std::move(frame));
  if (!object.empty() || !category.empty()) {  // "where is the coke? bring it to me"
    context_.object = object;
    context_.category = category;
    context_.object_grabbed = false;
    context_.quantity = Frame::one;
    context_.object_from.clear();
  }
}

// The test of "if there is a coke in the kitchen", "if Jane is in the kitchen": looking for it.
void ClauseBuilder::test() {
  const Arg* who = person();
  const Arg* what = thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) return find_target(true);
  if (what != nullptr) return find_target(false);
  missing("find.target", "object or person");
}

void ClauseBuilder::build() {
  if (!clause_.simple_task.empty() && clause_.verb_classes.empty()) return simple_task();
  bool informs = find(ArgKind::count) || find(ArgKind::property) || find(ArgKind::info);
  bool asks = !clause_.ask.empty() && !informs &&
              (clause_.verb_classes.empty() || clause_.verb_classes.front() == "talk");
  if (asks && clause_.condition) return test();
  if (asks) return ask();
  if (clause_.verb_classes.empty() && clause_.condition && (person() != nullptr || thing() != nullptr)) return test();
  if (clause_.verb_classes.empty() && !clause_.order.empty() && clause_.arrives && (person() || clause_.arrival_me))
    return wait();  // "when Jane arrives, greet her": wait for her first
  if (clause_.verb_classes.empty() && !clause_.order.empty() && !place({}).empty() && person() == nullptr &&
      thing() == nullptr)
    return navigate();  // "once you are in the kitchen, ..."
  if (clause_.verb_classes.empty()) {
    // No verb: a question ("how many drinks are on the shelf?") or the previous verb's arguments.
    if (find(ArgKind::count) || find(ArgKind::property) || find(ArgKind::info) || find(ArgKind::topic)) return inform();
    if (clause_.args.empty()) {
      if (!clause_.unknown.empty()) missing("none", "task");
      return;
    }
    missing("none", "task");
    return;
  }
  const std::string& first = clause_.verb_classes.front();
  bool has_person = person() != nullptr;
  const Arg* what = thing();
  bool has_thing = what != nullptr && !(what->kind == ArgKind::thing && what->object.empty() && what->category.empty() &&
                                        !verb_is("count"));
  if (first == "navigate") return navigate();
  if (first == "find") return find_target(false);
  if (first == "meet") return find_target(true);
  if (first == "grab") {
    if (has_person && !has_thing && verb_is("guide")) return guide();
    return fetch(false);
  }
  if (first == "bring" || first == "want") return fetch(true);
  if (first == "place") return put();
  if (first == "greet") return person_task("greet");
  if (first == "follow") return person_task("follow");
  if (first == "guide") {
    if (!has_person && has_thing && verb_is("grab")) return fetch(false);
    return guide();
  }
  if (first == "talk") return inform();
  if (first == "answer") return answer();
  if (first == "count") return count();
  if (first == "hear") return hear();
  if (first == "wait") return wait();
  if (first == "stop" || first == "continue") {
    Frame frame;
    frame.task = first;
    emit(std::move(frame));
    return;
  }
  missing("none", "task");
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
    if (steps.empty() || clause.verb_classes.empty() || clause.verb_classes.front() != "talk") return false;
    const auto& last = steps.back().task;
    bool informed = last == "tell_info" || last == "count" || last == "describe" || last == "talk";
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
        clause.verb_classes.front() == "navigate" && c + 1 < clauses.size() && clause.unknown.empty())
      continue;
    bool alternative = clause.otherwise || (clause.condition && clause.negated);
    bool verbless = clause.verb == nullptr && clause.simple_task.empty();
    // "..., but not the seaweed", "Not the milk, though.": what the latest choice must not be.
    bool only_one_thing = clause.args.size() == 1 && clause.args.front().kind == ArgKind::thing;
    if (verbless && !alternative && (!clause.except.empty() || (clause.negated && only_one_thing)) &&
        clause.ask.empty() && clause.unknown.empty()) {
      std::string except = !clause.except.empty() ? clause.except : clause.args.front().object;
      auto chooser = std::find_if(steps.rbegin(), steps.rend(),
                                  [](const Frame& f) { return f.task == "grab" || f.task == "find_object"; });
      if (chooser != steps.rend() && !except.empty() && (clause.except.empty() || clause.args.empty())) {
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
  result_.ok = !failed_;
  if (!result_.unknown_words.empty()) result_.confidence = std::min(result_.confidence, 0.8);
  return std::move(result_);
}

}  // namespace

Parser::Parser(const Vocabulary& vocabulary, const LanguageFile& language)
    : lexicon_(std::make_shared<Lexicon>(vocabulary, language)) {}

Parser::Parser(std::shared_ptr<const Lexicon> lexicon) : lexicon_(std::move(lexicon)) {}

ParseResult Parser::parse(std::string_view text) const { return Run(*lexicon_, text).parse(); }

}  // namespace errand::language
