// Reading "hear the next task", "listen to what Jane says": the words after the verb are what
// to listen for.
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void hear(ClauseBuilder& b) {
  Frame frame;
  frame.task = "hear";
  frame.text = b.said_text(b.clause().first, b.clause().last);
  b.clause().words_are_text = true;
  b.emit(std::move(frame));
}

}  // namespace

Reading hear_reading() { return {{VerbClass{"hear", hear}}, {FrameKind{"hear"}}}; }

}  // namespace errand::language::reading
