// Reading "put the cup on the table", "place it in the sink": a grab first unless the robot
// holds it already, then the put-down.
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void put(ClauseBuilder& b) {
  const Arg* what = b.thing();
  if (what == nullptr &&
      (!b.place({Role::on, Role::at, Role::to, Role::none}).empty() || !b.place_of_them().empty()))
    what = b.implicit_thing();
  if (what == nullptr) {
    b.missing("place.object", "object");
    return;
  }
  Frame frame;
  frame.task = "place";
  if (!b.resolve_thing(*what, frame)) {
    b.missing("place.object", "object");
    return;
  }
  Place on = b.place({Role::on, Role::at, Role::to, Role::none}, false);
  if (on.empty()) on = b.place_of_them();
  if (on.empty()) {
    b.missing("place.on", "place", frame.object.empty() ? "the " + frame.category : "the " + frame.object);
    return;
  }
  // "put the cup on the table": take it first; "find the cup and put it on the table" too.
  if (what->kind == ArgKind::thing || !b.context().object_grabbed) {
    Place from = b.place({Role::from});
    for (const auto& arg : b.clause().args)
      if (arg.kind == ArgKind::place && arg.restricts) from = arg.place;
    if (what->kind != ArgKind::thing && from.empty()) from = b.context().object_from;
    Frame grab = readers::take(frame, from);
    b.choose(*what, grab);
    b.emit(std::move(grab));
  }
  frame.on = on;
  b.emit(std::move(frame));
  for (const Arg* other : b.more_things(*what)) {  // "put the cup and the plate in the sink"
    Frame put_down;
    put_down.task = "place";
    b.resolve_thing(*other, put_down);
    put_down.on = on;
    b.emit(readers::take(put_down, b.place({Role::from})));
    b.emit(std::move(put_down));
  }
}

}  // namespace

Reading place_reading() { return {{VerbClass{"place", put}}, {FrameKind{"place"}}}; }

}  // namespace errand::language::reading
