// Reading "follow Jane from the kitchen to the bedroom", "follow me".
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void follow(ClauseBuilder& b) {
  Frame frame;
  frame.task = "follow";
  const Arg* who = b.person();
  if (who == nullptr && b.find(ArgKind::me)) {
    frame.person = operator_ref();  // "follow me"
    return b.emit(std::move(frame));
  }
  if (who == nullptr) who = b.implicit_person();  // "follow them", said of the latest person
  if (who == nullptr) return b.missing("follow.person", "person");
  PersonRef target = b.resolve(*who);
  frame.from = b.place({Role::from});
  frame.to = b.place({Role::to});
  if (target.at.empty()) target.at = b.place({Role::at});
  frame.person = target;
  b.emit(std::move(frame));
}

}  // namespace

Reading follow_reading() {
  VerbClass follows{"follow", follow};
  follows.place_after_to = PlaceAfterTo::with_a_person;  // "follow Jane to the kitchen"
  return {{follows}, {FrameKind{"follow"}}};
}

}  // namespace errand::language::reading
