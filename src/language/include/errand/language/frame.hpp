#pragma once
// What parsing one command gives: its task frames (the frames contract, errand/frames/frame.hpp)
// and what the parser was unsure of or did not understand.

#include <string>
#include <vector>

#include "errand/frames/frame.hpp"

namespace errand::language {

// The frame types are the frames contract (errand/frames/frame.hpp); the language module names
// them as its own so that its users need not know where they live.
using frames::Clothing;
using frames::Frame;
using frames::PersonRef;
using frames::Place;
using frames::ThingRef;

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
  std::vector<std::string> unknown_words;  // words the parser does not know, left out of the steps
  // Words the parser does not know, taken for a person's name ("learn Alyssa"): a guess that a
  // listener must not act on when the words were heard, not read.
  std::vector<std::string> unknown_names;
  // Verbs said that head no step ("can you to release where the toothpaste is"): steps that
  // leave out a task asked for are not what was asked, so the parse is not ok and asks back.
  std::vector<std::string> unused_verbs;
  std::vector<Correction> corrections;
  double confidence = 1.0;
};

}  // namespace errand::language
