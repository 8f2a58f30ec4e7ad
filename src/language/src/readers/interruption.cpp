// Reading "stop" and "continue": the operator interrupts the robot, or lets it go on.
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void interrupt(ClauseBuilder& b, const char* task) {
  Frame frame;
  frame.task = task;
  b.emit(std::move(frame));
}

}  // namespace

// "stop following me", "continue following me": the task said right after the verb is the one
// interrupted or let go on, not a new one. Read as two tasks, "stop following me" followed.
Reading interruption_reading() {
  VerbClass stop{"stop", [](ClauseBuilder& b) { interrupt(b, "stop"); }};
  VerbClass go_on{"continue", [](ClauseBuilder& b) { interrupt(b, "continue"); }};
  stop.names_a_task = go_on.names_a_task = true;
  return {{stop, go_on}, {FrameKind{"stop"}, FrameKind{"continue"}}};
}

}  // namespace errand::language::reading
