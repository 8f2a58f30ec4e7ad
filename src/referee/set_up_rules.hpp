#pragma once
// The referee's rules of each task type (src/referee/set_up/, one file per type or family of
// types, listed in set_up_rules.cpp): how a
// frame of it is set up and checked, what a false condition before it leaves undone, and what
// a run of it shows the checks. Private to the referee.

#include <string>
#include <string_view>

#include "errand/language/frame.hpp"

namespace errand::referee::setup {

using language::Frame;

// What a false condition before a frame leaves undone ("if you find a coke, bring it to me": no
// coke taken), checked as must-not.
enum class Undone {
  unchecked,        // no check that it was left undone
  thing_handled,    // the thing not taken, or not put where it was to go (grab, deliver, place)
  said_to,          // nothing said to the person (talk, greet, answer, tell_info)
  person_taken_to,  // the person not guided (guide)
  person_followed   // the person not followed (follow)
};

// Where a type puts the thing it handles down, for a false condition's check.
enum class PutsDown {
  no,
  hands_over,  // to the person named (deliver; a deliver to a place is not checked here)
  on_place     // on the place named (place)
};

class ScenarioBuilder;

// What a successful run of a type shows the referee's checks (checks.cpp): the skill records a
// check reads as evidence. Flags, combined with |.
enum Evidence : unsigned {
  no_evidence = 0,
  object_reported = 1U << 0,  // the object it reports, "object_id" (find_object, grab)
  objects_counted = 1U << 1,  // every object it counted, "id" (count)
  object_taken = 1U << 2,     // the object in its hand (grab)
  person_met = 1U << 3,       // the person it found (find_person)
  person_guided = 1U << 4,    // the person it guided (guide)
  person_followed = 1U << 5,  // the person it followed (follow)
  words_heard = 1U << 6,      // what it heard (hear)
  waited_for = 1U << 7,       // how long, where and for whom it waited (wait)
  identity_learned = 1U << 8,     // whom or what it learned (learn)
  identity_recognized = 1U << 9,  // whom or what it recognised (recognize)
  door_opened = 1U << 10,         // the door it opened (open_door)
};

// The referee's set-up of one task type: the checks a frame of it gets, and which of version 2's
// additions they cover.
struct SetUpRules {
  std::string_view type;
  std::string (ScenarioBuilder::*set_up)(const Frame& frame) = nullptr;
  // The set-up of a type in a folder of its own (src/task_types/<type>/set_up.cpp), which uses
  // the builder's public part; used instead of set_up.
  std::string (*set_up_by)(ScenarioBuilder& builder, const Frame& frame) = nullptr;
  bool checks_quantities = false;  // "all the drinks"
  bool checks_choice = false;      // "the heaviest drink", "a drink but not the coke"
  // A condition on a frame of the type is about a thing ("if you find a coke in the kitchen"):
  // where the thing is looked for. Null: a condition on it is about its person, if any.
  std::string (*thing_looked_for_at)(const Frame& frame) = nullptr;
  Undone undone = Undone::unchecked;
  PutsDown puts_down = PutsDown::no;
  bool takes = false;  // the thing ends in the hand (grab): an alternative's taking is ruled out
  unsigned evidence = no_evidence;
  // A run of the type looks: what it reports is what the robot saw (the replay's scene).
  bool looks = false;
  // The type interrupts a running command (stop, continue): a frame of it needs no check.
  bool interrupts = false;
};

// The set-up of a type (set_up_rules.cpp); for a type the referee has no check for, rules with
// none of the properties (no set-up, no evidence, nothing undone).
[[nodiscard]] const SetUpRules& set_up_rules_of(std::string_view type);

// Whether a run of `type` shows any of `evidence`.
inline bool shows(const std::string& type, unsigned evidence) { return (set_up_rules_of(type).evidence & evidence) != 0; }

}  // namespace errand::referee::setup
