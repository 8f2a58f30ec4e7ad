// Reading "tell me the name of the person at the door" (a person's information) and the
// questions "where is the coke?", "what is on the counter?", "is Jane in the kitchen?".
#include "reader.hpp"

namespace errand::language::reading {

void readers::tell_info(ClauseBuilder& b) {
  Frame frame;
  frame.task = "tell_info";
  const Arg* info = b.find(ArgKind::info);
  frame.info = info->value;
  const Arg* about = nullptr;
  const Arg* to = nullptr;
  for (const auto& arg : b.clause().args) {
    if (arg.kind != ArgKind::person) continue;
    bool after_info = arg.first_item > info->first_item;
    if (arg.role == Role::to || arg.role == Role::for_)
      to = to != nullptr ? to : &arg;
    else if (about == nullptr && (arg.role == Role::of || after_info))
      about = &arg;
    else if (to == nullptr && !after_info)
      to = &arg;  // "tell Jane the name of ..."
    else if (about == nullptr)
      about = &arg;
  }
  if (about == nullptr) {
    b.missing("tell_info.about", "person");
    return;
  }
  frame.about = b.resolve(*about);
  if (to != nullptr)
    frame.to_person = b.resolve(*to);
  else
    frame.to_person = operator_ref();
  b.emit(std::move(frame));
}

// A question the robot answers: where a thing or person is, what is on a place, whether a
// thing or person is somewhere. Told to the person named before the question, else the operator.
void readers::ask(ClauseBuilder& b) {
  Frame frame;
  frame.task = "tell_info";
  frame.info = b.clause().ask;
  const Arg* to = nullptr;
  const Arg* about_person = nullptr;
  const Arg* about_thing = nullptr;
  for (const auto& arg : b.clause().args) {
    bool before = arg.first_item < b.clause().ask_item;
    if (arg.kind == ArgKind::person) {
      if (before) {
        if (to == nullptr) to = &arg;  // "tell Jane where the cornflakes are"
      } else if (about_person == nullptr && arg.role != Role::for_) {
        about_person = &arg;
      } else if (to == nullptr) {
        to = &arg;
      }
    } else if ((arg.kind == ArgKind::thing || arg.kind == ArgKind::it) && about_thing == nullptr && !before) {
      about_thing = &arg;
    }
  }
  Place at = b.place({Role::at, Role::on, Role::none, Role::from, Role::to});
  if (at == "here") at.clear();
  // "is there anything on the counter?": a question about what is there.
  bool anything = about_thing != nullptr && about_thing->kind == ArgKind::thing &&
                  about_thing->object.empty() && about_thing->category.empty();
  if (anything && about_person == nullptr && !at.empty()) frame.info = "contents";
  if (frame.info == "contents") {
    if (at.empty()) {
      b.missing("ask.about", "place");
      return;
    }
    frame.about_thing = ThingRef{"", "", at};
  } else if (about_person != nullptr &&
             (about_thing == nullptr || about_person->first_item < about_thing->first_item)) {
    PersonRef target = b.resolve(*about_person);
    if (target.at.empty()) target.at = at;
    frame.about = target;
  } else if (about_thing != nullptr) {
    Frame thing;
    if (!b.resolve_thing(*about_thing, thing)) {
      b.missing("ask.about", "object ('" + about_thing->item->surface + "' refers to nothing)");
      return;
    }
    frame.about_thing = ThingRef{thing.object, thing.object.empty() ? thing.category : "", at};
  } else {
    b.missing("ask.about", "what the question is about");
    return;
  }
  frame.to_person = to != nullptr ? b.resolve(*to) : operator_ref();
  std::string object = frame.about_thing ? frame.about_thing->object : "";
  std::string category = frame.about_thing ? frame.about_thing->category : "";
  b.emit(std::move(frame));
  if (!object.empty() || !category.empty()) {  // "where is the coke? bring it to me"
    b.context().object = object;
    b.context().category = category;
    b.context().object_grabbed = false;
    b.context().quantity = Frame::one;
    b.context().object_from.clear();
  }
}

Reading tell_info_reading() {
  FrameKind tell_info{"tell_info"};
  tell_info.reports = true;  // "find out her name and tell it to Jane"
  return {{}, {tell_info}};
}

}  // namespace errand::language::reading
