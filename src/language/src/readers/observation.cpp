// Reading "count the drinks on the shelf", "how many people are waving in the kitchen" (count)
// and "what is the heaviest object on the table" (describe).
#include "reader.hpp"

namespace errand::language::reading {

void readers::count(ClauseBuilder& b) {
  Frame frame;
  frame.task = "count";
  const Arg* who = b.person();
  const Arg* what = b.thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) {
    frame.what = "persons";
    PersonRef filter = b.resolve(*who);
    frame.at = filter.at;
    filter.at.clear();
    if (!filter.empty()) frame.person = filter;
  } else if (what != nullptr) {
    frame.what = "objects";
    b.resolve_thing(*what, frame);
  } else {
    b.missing("count.what", "what to count");
    return;
  }
  if (frame.at.empty()) frame.at = b.place({Role::at, Role::on, Role::none});
  if (frame.at.empty()) {
    b.missing("count.at", "place", frame.what == "persons" ? "the people" : "them");
    return;
  }
  b.emit(std::move(frame));
}

void readers::describe(ClauseBuilder& b) {
  Frame frame;
  frame.task = "describe";
  frame.property = b.find(ArgKind::property)->value;
  if (const Arg* what = b.thing(); what != nullptr && what->kind == ArgKind::thing) {
    frame.category = what->category;
    if (frame.category.empty()) frame.object = what->object;
  }
  frame.at = b.place({Role::at, Role::on, Role::none, Role::from});
  // "how many dishes are on the table and what the biggest one is": the same things, same place.
  const auto& steps = b.steps();
  bool follows_count = !steps.empty() && (steps.back().task == "count" || steps.back().task == "describe");
  if (frame.at.empty() && follows_count) {
    frame.at = steps.back().at;
    if (frame.category.empty() && frame.object.empty()) frame.category = steps.back().category;
  }
  if (frame.at.empty()) {
    b.missing("describe.at", "place");
    return;
  }
  b.emit(std::move(frame));
}

Reading observation_reading() {
  FrameKind count{"count"};
  count.reports = true;  // "count the drinks and tell it to Jane"
  FrameKind describe{"describe"};
  describe.reports = true;
  return {{VerbClass{"count", readers::count}}, {count, describe}};
}

}  // namespace errand::language::reading
