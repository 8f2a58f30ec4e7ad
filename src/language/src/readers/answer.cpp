// Reading "answer a question", "answer the quiz of the person raising their hand".
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void answer(ClauseBuilder& b) {
  Frame frame;
  frame.task = "answer";
  const Arg* kind = b.find(ArgKind::answer_kind);
  frame.kind = kind != nullptr ? kind->value : "question";
  if (const Arg* who = b.person()) {
    PersonRef target = b.resolve(*who);
    if (target.at.empty()) target.at = b.place({Role::at});
    frame.person = target;
  } else if (kind == nullptr) {
    b.missing("answer.kind", "question or quiz");
    return;
  }
  b.emit(std::move(frame));
}

}  // namespace

Reading answer_reading() { return {{VerbClass{"answer", answer}}, {FrameKind{"answer"}}}; }

}  // namespace errand::language::reading
