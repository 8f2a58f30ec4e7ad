#pragma once
// The planner's event stream: every decision it takes, with its reason, in the order taken.
// `errand run` prints it live and writes it as JSON lines with --json (docs/planner.md).

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace errand::planner {

enum class EventKind {
  plan,          // the verified and completed plan, one event per step
  step_started,  // a StartTask (or RestartTask) went out
  progress,      // the running step reported progress
  status,        // a TaskStatus that changed the step's outcome
  decision,      // the planner chose something (skip, retry, next candidate, ...): see `reason`
  step_done,
  step_failed,
  interrupt,     // STOP or CONTINUE arrived
  report         // the end: what was done, what failed and why
};

[[nodiscard]] std::string_view to_string(EventKind kind);

struct PlannerEvent {
  double time = 0.0;
  EventKind kind = EventKind::plan;
  int step = -1;             // the plan step it concerns; -1 for none
  std::string task;          // its task type
  std::string message;       // a sentence for a person
  std::string reason;        // machine-readable code of a decision or failure ("already_there", ...)
  double progress = 0.0;
};

// One JSON object on one line: {"time":..,"event":"decision","step":2,"task":"grab",...}.
[[nodiscard]] std::string to_json_line(const PlannerEvent& event);
// "[  12.3 s] step 2 grab: decision: ...": how `errand run` prints events live.
[[nodiscard]] std::string to_text_line(const PlannerEvent& event);

using EventSink = std::function<void(const PlannerEvent&)>;

}  // namespace errand::planner
