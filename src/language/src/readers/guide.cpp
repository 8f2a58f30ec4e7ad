// Reading "guide Jane to the kitchen", "take the person waving to the exit", "lead them here".
#include "reader.hpp"

namespace errand::language::reading {

void readers::guide(ClauseBuilder& b) {
  const Arg* who = b.person();
  if (who == nullptr) who = b.implicit_person();
  if (who == nullptr) {
    b.missing("guide.person", "person");
    return;
  }
  Frame frame;
  frame.task = "guide";
  frame.person = b.resolve(*who);
  frame.from = b.place({Role::from});
  frame.to = b.place({Role::to, Role::none});
  if (frame.to.empty() && b.find(ArgKind::me)) frame.to = "me";
  if (frame.to.empty() && frame.person && !frame.person->at.empty() && who->role == Role::none) {
    frame.to = frame.person->at;  // "guide jane kitchen": the only place said is the destination
    frame.person->at.clear();
  }
  if (frame.to.empty()) {
    b.missing("guide.to", "place", "them");
    return;
  }
  b.emit(std::move(frame));
}

Reading guide_reading() {
  VerbClass guide{"guide", readers::guide};
  guide.about = About::person;                         // "take Jane to the kitchen"
  guide.place_after_to = PlaceAfterTo::with_a_person;  // "guide Jane to the kitchen"
  return {{guide}, {FrameKind{"guide"}}};
}

}  // namespace errand::language::reading
