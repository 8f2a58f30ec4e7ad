#pragma once
// How a clause becomes task frames. Each verb class of the language file (navigate, find,
// bring, ...) has a reader in its own file of this folder; the reader takes the clause's
// arguments and emits frames. What a later clause may read of a frame ("bring it" after a
// grab) is declared with the frame's type (FrameKind), in the file of the reader that makes it.
// The registration list is readers.cpp. The parser's shared code (parser.cpp) names no verb
// class and no task type: it asks these declarations.

#include <algorithm>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "clause.hpp"

namespace errand::language::reading {

class Run;  // the parse of one command (parser.cpp)

// One clause being read, with the steps read before it. Readers use its public part.
class ClauseBuilder {
 public:
  ClauseBuilder(Run& run, const Clause& clause, Context& context, std::vector<Frame>& out)
      : run_(run), clause_(clause), context_(context), out_(out) {}

  // Reads the clause: chooses the reader by the clause's verb classes and arguments.
  void build();

  [[nodiscard]] const Clause& clause() const { return clause_; }
  Context& context() { return context_; }
  std::vector<Frame>& steps() { return out_; }  // the steps read so far, this clause's last
  [[nodiscard]] bool failed() const;            // an earlier clause could not be read
  [[nodiscard]] const Item& item(std::size_t i) const;
  // Words the lexicon does not know, taken for a person's name ("learn Alyssa"): said in the
  // result (unknown_names), and the parse is less sure.
  void take_unknown_words_as_name(const std::string& name);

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
  // A person argument as a person: "them" is the latest person named.
  PersonRef resolve(const Arg& arg);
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

  // Adds a frame to the steps, and notes what a later "it", "them" or "there" refers to.
  void emit(Frame frame);
  // The clause lacks what `slot` asks for: the command fails with `what`, and asks back.
  void missing(const std::string& slot, const std::string& what, const std::string& thing = "");
  // The words of the clause between two items, as said ("tell me hello": "hello").
  [[nodiscard]] std::string said_text(std::size_t first, std::size_t last) const;

 private:
  void simple_task();

  Run& run_;
  const Clause& clause_;
  Context& context_;
  std::vector<Frame>& out_;
  mutable Arg implicit_it_ = implicit(ArgKind::it);
  Arg implicit_them_ = implicit(ArgKind::person);
};

using Reader = void (*)(ClauseBuilder&);

// What the arguments of a verb of this class are about, when one verb has several classes
// ("take" the cup: grab; "take" Jane to the kitchen: guide): a clause that names only the other
// kind is read by the verb's class that is about it.
enum class About { anything, thing, person };

// Whether a name that is also a place ("Jane's room" named "jane") is the place after "to".
enum class PlaceAfterTo { never, always, with_a_person };

// A verb class of the language file's `verbs:` section, and how its clauses are read.
struct VerbClass {
  std::string name;  // the key in the language file
  Reader read = nullptr;
  About about = About::anything;
  PlaceAfterTo place_after_to = PlaceAfterTo::never;
  bool says = false;                 // its words may be what to say ("say hello"); it asks questions
  bool lasts_until_arrival = false;  // "wait until I come back": the coming ends it, it is no new task
  bool adds_nothing_alone = false;   // said alone before another clause ("go and find the cup")
  bool names_a_task = false;         // a verb right after it is what it is about ("stop following me")
};

// What a later clause may read of a step of this task type. Types without a declaration
// (the language file's simple tasks) have none of these.
struct FrameKind {
  std::string type;
  bool holds = false;    // the robot holds the object after it: "bring it" needs no grab
  bool finds = false;    // it finds the object without taking it: where it was taken from is unknown
  bool chooses = false;  // it chooses one object: "..., but not the milk" is said of it
  bool reports = false;  // it finds out something to tell: "tell it to Jane" says whom to
  bool says = false;     // it says something: a "tell me" after it says nothing more
};

// What one file of this folder reads: its verb classes and the frames it makes.
struct Reading {
  std::vector<VerbClass> verbs;
  std::vector<FrameKind> frames;
};

// The registration list (readers.cpp).
const std::vector<Reading>& readings();
// The verb class of that name, or null when no reader is registered for it.
const VerbClass* verb_class(std::string_view name);
// The declaration of a task type; an empty one for a type without it.
const FrameKind& frame_kind(std::string_view type);
// True when one of the clause's verb classes declares `property`.
bool any_class(const Clause& clause, bool VerbClass::*property);
bool any_class(const Clause& clause, PlaceAfterTo place_after_to);

// What one reader does for another, defined in the file of the frames it makes.
namespace readers {
void go_to(ClauseBuilder& b, const Place& to);               // navigate.cpp
void look_for(ClauseBuilder& b, PersonRef person);           // find.cpp
void find_target(ClauseBuilder& b, bool people_only);        // find.cpp
void test(ClauseBuilder& b);                                 // find.cpp: "if there is a coke ..."
Frame take(const Frame& thing, const Place& from);           // fetch.cpp: a grab of that thing
void guide(ClauseBuilder& b);                                // guide.cpp
void inform(ClauseBuilder& b);                               // talk.cpp
void say_topic(ClauseBuilder& b, const std::string& topic);  // talk.cpp
void count(ClauseBuilder& b);                                // observation.cpp
void describe(ClauseBuilder& b);                             // observation.cpp
void tell_info(ClauseBuilder& b);                            // tell_info.cpp
void ask(ClauseBuilder& b);                                  // tell_info.cpp: "where is ...?"
void wait(ClauseBuilder& b);                                 // wait.cpp
}  // namespace readers

}  // namespace errand::language::reading
