#pragma once
// Task frames: what a parsed command is, as docs/command-frames.md (a copy of the frames spec) defines
// it. The language module produces them; the planner verifies, completes and runs them. Frames say
// only what the person asked: no inserted navigation, no chosen candidate objects.

#include <optional>
#include <string>
#include <vector>

namespace errand::language {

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

// One step of a command. Which fields a task uses is listed in the spec's task table; unused
// fields stay empty.
struct Frame {
  std::string task;  // "navigate", "grab", "deliver", ..., "stop", "continue"

  std::string object;    // world object name ("hand towel")
  std::string category;  // knowledge-base singular category ("cleaning supply")
  std::optional<PersonRef> person;

  Place at;    // find_object, count, describe
  Place from;  // grab, follow, guide
  Place to;    // navigate, follow, guide, deliver (to a place)
  Place on;    // place
  std::optional<PersonRef> to_person;  // deliver to a person, talk to a person, tell_info to

  std::string topic;     // talk
  std::string text;      // talk ("say ..."), hear (expected answer)
  std::string kind;      // answer: "question" or "quiz"
  std::string what;      // count: "objects" or "persons"
  std::string property;  // describe: "biggest", "heaviest", ...
  std::string info;      // tell_info: "name", "pose", "gesture"
  std::optional<PersonRef> about;  // tell_info

  // A condition or alternative ("if you cannot find the cup, bring a glass"): frames to run
  // instead when this step fails. Empty for plain steps.
  std::vector<Frame> otherwise;

  bool operator==(const Frame&) const = default;
};

// A word the parser took for another one it knows ("spunge" for "sponge").
struct Correction {
  std::string heard;
  std::string taken_for;
  double confidence = 0.0;  // 0..1
  bool operator==(const Correction&) const = default;
};

// The result of parsing one command.
struct ParseResult {
  std::string text;
  bool ok = false;
  std::vector<Frame> steps;          // what was understood, even when ok is false
  std::string error;                 // when !ok: what was not understood, in plain words
  std::string question;              // when a slot is missing: what the robot would ask back
  std::vector<std::string> unknown_words;
  std::vector<Correction> corrections;
  double confidence = 1.0;
};

}  // namespace errand::language
