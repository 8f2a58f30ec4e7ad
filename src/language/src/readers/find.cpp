// Reading "find the cup in the kitchen", "look for Jane", "meet the person waving", and the
// test of a condition ("if there is a coke on the table", "if Jane is in the kitchen").
#include "reader.hpp"

namespace errand::language::reading {

void readers::look_for(ClauseBuilder& b, PersonRef person) {
  Frame frame;
  frame.task = "find_person";
  frame.person = std::move(person);
  b.emit(std::move(frame));
}

void readers::find_target(ClauseBuilder& b, bool people_only) {
  const Arg* who = b.person();
  const Arg* what = people_only ? nullptr : b.thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) {
    PersonRef target = b.resolve(*who);
    if (target.at.empty()) target.at = b.place({Role::at, Role::on, Role::none, Role::to});
    return look_for(b, target);
  }
  if (what != nullptr) {
    Frame frame;
    frame.task = "find_object";
    if (!b.resolve_thing(*what, frame)) {
      b.missing("find.target", "object");
      return;
    }
    frame.at = b.place({Role::at, Role::on, Role::none, Role::from});
    b.choose(*what, frame);
    b.emit(std::move(frame));
    return;
  }
  b.missing(people_only ? "greet.person" : "find.target", people_only ? "person" : "object or person");
}

// The test of "if there is a coke in the kitchen", "if Jane is in the kitchen": looking for it.
void readers::test(ClauseBuilder& b) {
  const Arg* who = b.person();
  const Arg* what = b.thing();
  if (who != nullptr && (what == nullptr || who->first_item < what->first_item)) return find_target(b, true);
  if (what != nullptr) return find_target(b, false);
  b.missing("find.target", "object or person");
}

Reading find_reading() {
  VerbClass find{"find", [](ClauseBuilder& b) { readers::find_target(b, false); }};
  VerbClass meet{"meet", [](ClauseBuilder& b) { readers::find_target(b, true); }};
  FrameKind find_object{"find_object"};
  find_object.finds = true;
  find_object.chooses = true;
  return {{find, meet}, {FrameKind{"find_person"}, find_object}};
}

}  // namespace errand::language::reading
