// Reading "go to the kitchen", "navigate to the bedroom", and "go to Jane" (find her).
#include "reader.hpp"

namespace errand::language::reading {

void readers::go_to(ClauseBuilder& b, const Place& to) {
  Frame frame;
  frame.task = "navigate";
  frame.to = to;
  b.emit(std::move(frame));
}

namespace {

void read_navigate(ClauseBuilder& b) {
  Place to = b.place({});
  if (to.empty() && b.find(ArgKind::me)) to = "me";
  if (!to.empty()) return readers::go_to(b, to);
  if (const auto* who = b.person()) {  // "go to Jane": find her
    readers::look_for(b, b.failed() ? who->person : b.resolve(*who));
    return;
  }
  b.missing("navigate.to", "place");
}

}  // namespace

Reading navigate_reading() {
  VerbClass navigate{"navigate", read_navigate};
  navigate.place_after_to = PlaceAfterTo::always;
  navigate.adds_nothing_alone = true;  // "go and find the cup"
  return {{navigate}, {FrameKind{"navigate"}}};
}

}  // namespace errand::language::reading
