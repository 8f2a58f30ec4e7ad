#pragma once
// What the planner tells at the end of a command: what was done, what failed and why, in words a
// person understands, and the same as data for programs (docs/planner.md).

#include <cstddef>
#include <string>
#include <vector>

#include "errand/tasks/messages.hpp"

namespace errand::planner {

enum class Outcome {
  not_started,  // never reached (a STOP came first, or the plan was refused)
  done,
  done_otherwise,  // failed, but its alternative was carried out
  ended,           // ended by CONTINUE (following until told)
  skipped,         // not needed or not possible as asked (e.g. nothing to say)
  failed,
  stopped          // a STOP ended it
};

[[nodiscard]] const char* to_string(Outcome outcome);
// Whether a frame with this outcome counts as carried out.
[[nodiscard]] bool counts_as_done(Outcome outcome);

struct FrameReport {
  std::string task;
  std::string said;     // "take a plate from the tv stand"
  Outcome outcome = Outcome::not_started;
  std::string reason;   // machine-readable: "not_found", "hand_full", ...
  std::string message;  // a sentence: "I could not find Robin: I searched the bedroom and the kitchen"
};

struct StepReport {
  int id = -1;
  std::size_t frame = 0;  // the command frame it served
  tasks::TaskInfo info;
  std::string origin;
  Outcome outcome = Outcome::not_started;
  std::string reason;
  std::string message;
  int attempts = 0;
  double started = 0.0;
  double ended = 0.0;
  std::vector<tasks::Parameter> results;
};

struct Report {
  bool carried_out = false;
  bool stopped = false;
  bool refused = false;
  std::vector<std::string> refusals;
  std::vector<FrameReport> frames;
  std::vector<StepReport> steps;
  double started = 0.0;
  double ended = 0.0;

  // "I did everything you asked: ..." / "I could not do all you asked: ..."; several lines.
  [[nodiscard]] std::string to_text() const;
  // One JSON object (docs/planner.md).
  [[nodiscard]] std::string to_json() const;
};

}  // namespace errand::planner
