#pragma once
// What errand's parser knows of one command while it reads it: the items (phrases with all
// their meanings), the arguments a clause's verb takes, the clause, and the context of the
// steps read so far. Private to the parser and its readers (readers/reader.hpp).

#include <optional>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/language/lexicon.hpp"

namespace errand::language::reading {

enum class Role { none, to, from, on, at, of, with, for_ };

inline Role role_of(const std::string& value) {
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
  bool comma = false;      // "," or ":"
  bool full_stop = false;  // ".", "!", "?", ";"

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
    return has(WordKind::article) || has(WordKind::filler) || has(WordKind::relative) ||
           has(WordKind::number) || has(WordKind::quantity) || has(WordKind::arrival);
  }
};

enum class ArgKind {
  person,
  thing,
  place,
  it,
  me,
  here,
  there,
  self,
  topic,
  info,
  property,
  count,
  answer_kind
};

struct Arg {
  Role role = Role::none;
  ArgKind kind = ArgKind::thing;
  std::size_t first_item = 0;
  PersonRef person;  // person (pronoun "them": filled on resolution)
  bool person_pronoun = false;
  bool plural = false;
  std::string object;    // thing
  std::string category;  // thing
  Place place;           // place
  std::string value;     // topic id, info, property, answer kind
  const Item* item = nullptr;
  int quantity = Frame::one;  // thing: "two apples", "all the drinks"
  bool object_in_plural = false;  // thing: an object or category said in the plural, not of one ("the apples")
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
  bool declined = false;                  // "don't bring me the coke": said not to be done
  std::size_t negation_in_args = 0;       // "bring me the coke not from the kitchen": 1 + where
  std::string order;                      // "first", "before", "after": when this clause happens
  std::string except;                     // "but not the milk": the object not to choose
  std::string ask;                        // "location", "contents", "presence": a question
  std::size_t ask_item = 0;               // where the question word is
  std::string pick;                       // "the heaviest drink": the property to pick by
  long seconds = 0;                       // "wait 30 seconds"
  bool arrival_me = false;                // "until I come back"
  bool arrives = false;                   // "when Jane arrives"
  std::vector<std::string> slot_unknown;  // unknown words where a name had to be
  std::string person_by_person;           // "the person next to Jane": a person placed by another one
};

struct Context {
  std::string object, category;  // latest object step
  bool object_grabbed = false;   // the latest object step holds it (grab), so "bring it" needs no grab
  int quantity = Frame::one;     // of the latest object step: "them" after "two apples" is two
  Place object_from;             // where the latest grab took it from
  std::optional<PersonRef> person;
  Place place;
};

inline PersonRef operator_ref() {
  PersonRef me;
  me.me = true;
  return me;
}

inline PersonRef identity(const PersonRef& person) {
  PersonRef out = person;
  out.at.clear();
  return out;
}

inline bool has_identity(const PersonRef& person) {
  return person.me || !person.name.empty() || !person.gesture.empty() || !person.pose.empty() ||
         person.clothing;
}

// A pronoun the speaker left out ("take cup, give Michael").
inline Arg implicit(ArgKind kind) {
  Arg arg;
  arg.kind = kind;
  arg.person_pronoun = kind == ArgKind::person;
  return arg;
}

}  // namespace errand::language::reading
