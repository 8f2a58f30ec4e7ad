#pragma once
// Task frames: what a parsed command is, as docs/command-frames.md (a copy of the frames spec)
// defines it. The language module produces them; the planner verifies, completes and runs them.
// Frames say only what the person asked: no inserted navigation, no chosen candidate objects.

#include <optional>
#include <string>
#include <vector>

namespace errand::frames {

// The version of the frames schema these types and their JSON follow (docs/command-frames.md):
// 1 is the GPSR frames, 2 adds quantity, pick, except, condition, wait and the questions.
inline constexpr int schema_version = 2;

// A room or location by its world name ("living room", "bedside table"), or "me" for the
// operator's own position. Empty when not said.
using Place = std::string;

struct Clothing {
  std::string color;    // "white"
  std::string garment;  // singular knowledge-base name: "t shirt", "coat"
  bool operator==(const Clothing&) const = default;
};

// A person by any of name, gesture, pose, clothing, and where to look for them; or the operator
// ("me"). Fields not said are empty.
struct PersonRef {
  bool me = false;
  std::string name;
  std::string gesture;  // "waving", "raising_left_arm", ...
  std::string pose;     // "sitting", "standing", "lying"
  std::optional<Clothing> clothing;
  Place at;

  [[nodiscard]] bool empty() const {
    return !me && name.empty() && gesture.empty() && pose.empty() && !clothing && at.empty();
  }
  bool operator==(const PersonRef&) const = default;
};

// A thing a question is about: an object or a category, and where ("where is the coke?", "is
// there milk in the refrigerator?"), or only a place ("what is on the dinner table?").
struct ThingRef {
  std::string object;
  std::string category;
  Place at;
  bool operator==(const ThingRef&) const = default;
};

// One step of a command. Which fields a task uses is listed in the spec's task table; unused
// fields stay empty.
struct Frame {
  // quantity: how many things a grab, deliver, place or find_object handles.
  static constexpr int one = 0;   // not said: one thing
  static constexpr int all = -1;  // "all the drinks", "every dish"

  std::string task;  // "navigate", "grab", "deliver", ..., "wait", "stop", "continue"

  std::string object;    // world object name ("hand towel")
  std::string category;  // knowledge-base singular category ("cleaning supply")
  std::optional<PersonRef> person;

  Place at;                            // find_object, count, describe, wait
  Place from;                          // grab, follow, guide
  Place to;                            // navigate, follow, guide, deliver (to a place)
  Place on;                            // place
  std::optional<PersonRef> to_person;  // deliver to a person, talk to a person, tell_info to

  std::string topic;               // talk
  std::string text;                // talk ("say ..."), hear (expected answer)
  std::string kind;                // answer: "question" or "quiz"
  std::string what;                // count: "objects" or "persons"
  std::string property;            // describe: "biggest", "heaviest", ...
  std::string info;                // tell_info: "name", "pose", "gesture", "location", "contents", "presence"
  std::optional<PersonRef> about;  // tell_info about a person
  std::optional<ThingRef> about_thing;  // tell_info about a thing or a place (JSON "about" too)

  int quantity = one;                 // one, all, or a whole number >= 2
  std::string pick;                   // grab, find_object: a property superlative ("heaviest")
  std::string except;                 // grab, find_object: an object that must not be chosen
  std::optional<PersonRef> wait_for;  // wait: until this person comes (JSON "for")
  int seconds = 0;                    // wait: for this long; 0 when not said

  // This step tests something ("if you find ...", "if Jane is in the kitchen"): when it fails,
  // the rest of the command is not run, and otherwise (if any) is run instead.
  bool condition = false;
  // Frames to run instead of the rest of the command when this step fails. Empty for plain steps.
  std::vector<Frame> otherwise;

  bool operator==(const Frame&) const = default;
};

}  // namespace errand::frames
