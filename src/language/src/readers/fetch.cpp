// Reading "take the cup from the table", "bring me a drink", "I want an apple": a grab, and a
// delivery when someone or somewhere is to receive it. "take Jane to the kitchen" is guiding
// (guide.cpp), "get to the kitchen" going there (navigate.cpp).
#include <optional>

#include "reader.hpp"

namespace errand::language::reading {

Frame readers::take(const Frame& thing, const Place& from) {
  Frame grab;
  grab.task = "grab";
  grab.object = thing.object;
  grab.category = thing.category;
  grab.quantity = thing.quantity;
  grab.from = from;
  return grab;
}

namespace {

// Grab of a newly named object (or of "it" when it was only found), then deliver to a recipient.
void grab_then(ClauseBuilder& b, const Arg& thing_arg, const Place& from, bool deliver,
               const std::optional<PersonRef>& to_person, const Place& to_place) {
  Frame grab;
  grab.task = "grab";
  if (!b.resolve_thing(thing_arg, grab)) {
    b.missing(deliver ? "bring.object" : "grab.object", "object");
    return;
  }
  bool already_held = thing_arg.kind == ArgKind::it && b.context().object_grabbed;
  std::string object = grab.object, category = grab.category;
  int quantity = grab.quantity;
  b.choose(thing_arg, grab);
  if (!already_held || !deliver) {
    grab.from = from.empty() && thing_arg.kind == ArgKind::it ? b.context().object_from : from;
    b.emit(grab);
  }
  if (!deliver) return;
  Frame frame;
  frame.task = "deliver";
  frame.object = object;
  frame.category = category;
  frame.quantity = quantity;
  if (to_person)
    frame.to_person = to_person;
  else
    frame.to = to_place;
  b.emit(std::move(frame));
}

void fetch(ClauseBuilder& b, bool delivers) {
  const Arg* what = b.thing();
  const Arg* who = b.person();
  const Arg* me = b.find(ArgKind::me);
  bool generic =
      what != nullptr && what->kind == ArgKind::thing && what->object.empty() && what->category.empty();
  if (what == nullptr && !generic && delivers && (who != nullptr || me != nullptr) &&
      b.place({Role::to}).empty()) {
    what = b.implicit_thing();  // "take cup, give Michael": give it
  }
  if (what == nullptr || generic) {
    // "bring them to the exit": a person to deliver is one to guide. (A grab verb said of a
    // person alone, "take Jane to the kitchen", was read as guiding already: VerbClass::about.)
    if (who != nullptr && delivers) return readers::guide(b);
    Place to = b.place({Role::to});
    // "get to the kitchen": a grab verb said of a place is going there. A verb of handing over
    // said of none ("hand me to the cabinet") names nothing to hand: asked, not driven.
    if (!to.empty() && !generic && !delivers) return readers::go_to(b, to);
    b.missing(delivers ? "bring.object" : "grab.object", "object");
    return;
  }
  Place from = b.place({Role::from, Role::at, Role::on});
  for (const auto& arg : b.clause().args)
    if (arg.kind == ArgKind::place && arg.restricts) from = arg.place;  // "the apple that is on the counter"
  // "take plate tv stand": a place said right after the object, its preposition dropped.
  if (from.empty() && !delivers) {
    for (const auto& arg : b.clause().args)
      if (arg.role == Role::none && arg.kind == ArgKind::place && arg.first_item > what->first_item) {
        from = arg.place;
        break;
      }
  }
  std::optional<PersonRef> to_person;
  Place to_place;
  if (who != nullptr && who->role != Role::of)
    to_person = b.resolve(*who);
  else if (me != nullptr)
    to_person = operator_ref();
  Place destination = b.place({Role::to});
  if (!to_person && !destination.empty()) to_place = destination;
  bool deliver = delivers || to_person.has_value() || !to_place.empty();
  if (deliver && !to_person && to_place.empty()) to_person = operator_ref();  // "bring the cup"
  grab_then(b, *what, from, deliver, to_person, to_place);
  // "bring me the apple and the peach": each thing named, in turn, never only the first.
  for (const Arg* other : b.more_things(*what)) grab_then(b, *other, from, deliver, to_person, to_place);
}

}  // namespace

Reading fetch_reading() {
  VerbClass grab{"grab", [](ClauseBuilder& b) { fetch(b, false); }};
  grab.about = About::thing;
  VerbClass bring{"bring", [](ClauseBuilder& b) { fetch(b, true); }};
  VerbClass want{"want", [](ClauseBuilder& b) { fetch(b, true); }};
  FrameKind grabbed{"grab"};
  grabbed.holds = true;
  grabbed.chooses = true;
  return {{grab, bring, want}, {grabbed, FrameKind{"deliver"}}};
}

}  // namespace errand::language::reading
