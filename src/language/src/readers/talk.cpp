// Reading "say hello to Jane", "tell me a joke", "tell me how many drinks are on the shelf"
// (a count), "tell me the name of the person at the door" (a person's information), and
// "tell it to Jane" after something found out.
#include "reader.hpp"

namespace errand::language::reading {

void readers::say_topic(ClauseBuilder& b, const std::string& topic) {
  Frame frame;
  frame.task = "talk";
  frame.topic = topic;
  b.emit(std::move(frame));
}

namespace {

// Words that only name or point at something ("the kitchen", "in the kitchen", "at them"): no
// message to say.
bool only_names(const ClauseBuilder& b, std::size_t first, std::size_t end) {
  bool named = false;
  for (std::size_t i = first; i < end; ++i) {
    const Item& item = b.item(i);
    if (item.meanings == nullptr) return false;
    bool name = item.is_place() || item.is_thing() || item.has(WordKind::person_name) || item.has(WordKind::pronoun);
    // A one-word preposition only: "to go to" holds a verb ("tell jane to go to the kitchen").
    bool preposition = item.has(WordKind::preposition) && item.surface.find(' ') == std::string::npos;
    if (!name && !item.has(WordKind::article) && !preposition) return false;
    named = named || name;
  }
  return named;
}

}  // namespace

// say / tell / no verb: talking, or telling a count, a property or a person's information.
void readers::inform(ClauseBuilder& b) {
  if (b.find(ArgKind::count) != nullptr) return count(b);
  if (b.find(ArgKind::property) != nullptr) return describe(b);
  if (const Arg* info = b.find(ArgKind::info); info != nullptr) {
    for (const auto& arg : b.clause().args)
      if (arg.kind == ArgKind::person && (arg.role == Role::of || arg.first_item > info->first_item))
        return tell_info(b);
  }
  if (b.find(ArgKind::it) != nullptr && b.find(ArgKind::topic) == nullptr && !b.steps().empty()) {
    // "find out the name of the person at the shelf and tell it to the person at the sink"
    Frame& told = b.steps().back();
    bool informed = frame_kind(told.task).reports;
    const Arg* to = b.person({Role::to, Role::none});
    if (informed && to != nullptr) {
      told.to_person = b.resolve(*to);
      return;
    }
    if (informed && b.find(ArgKind::me) != nullptr) return;
  }
  Frame frame;
  frame.task = "talk";
  std::size_t text_end = b.clause().last;
  if (const Arg* topic = b.find(ArgKind::topic)) {
    frame.topic = topic->value;
  }
  const Arg* to = nullptr;
  for (const auto& arg : b.clause().args)
    if (arg.kind == ArgKind::person && (arg.role == Role::to || arg.role == Role::none)) {
      to = &arg;
      break;
    }
  if (to != nullptr && to->role == Role::none && b.clause().verb == nullptr) {
    // "someone is sitting on the sofa, what day is tomorrow": no verb says the robot is to tell
    // them. Often an "if" or a "tell" went unheard, so it asks rather than guessing either.
    b.missing("none", "task");
    return;
  }
  if (to != nullptr) {
    frame.to_person = b.resolve(*to);
    if (to->role == Role::to && to->first_item > b.clause().first)
      text_end = std::min(text_end, to->first_item - 1);
  } else if (const Arg* me = b.find(ArgKind::me);
             me != nullptr && (frame.topic.empty() || me->role != Role::none || true)) {
    frame.to_person = operator_ref();
    if (me->role == Role::to) text_end = std::min(text_end, me->first_item);
  }
  if (frame.topic.empty()) {
    if (b.clause().verb == nullptr) {
      b.missing("none", "task");
      return;
    }
    std::size_t first = b.clause().first;
    if (frame.to_person && frame.to_person->me && first < b.clause().last &&
        b.item(first).has(WordKind::pronoun) && b.item(first).get(WordKind::pronoun)->value == "me")
      ++first;  // "tell me hello": the text starts after "me"
    frame.text = b.said_text(first, text_end);
    b.clause().words_are_text = true;
    if (frame.text.empty() || only_names(b, first, text_end)) {  // "tell me the kitchen" says nothing
      b.missing("talk.content", "what to say");
      return;
    }
  }
  b.emit(std::move(frame));
}

Reading talk_reading() {
  VerbClass talk{"talk", readers::inform};
  talk.says = true;
  FrameKind said{"talk"};
  said.says = true;
  return {{talk}, {said}};
}

}  // namespace errand::language::reading
