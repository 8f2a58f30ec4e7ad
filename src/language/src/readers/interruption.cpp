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

Reading interruption_reading() {
  return {{VerbClass{"stop", [](ClauseBuilder& b) { interrupt(b, "stop"); }},
           VerbClass{"continue", [](ClauseBuilder& b) { interrupt(b, "continue"); }}},
          {FrameKind{"stop"}, FrameKind{"continue"}}};
}

}  // namespace errand::language::reading
