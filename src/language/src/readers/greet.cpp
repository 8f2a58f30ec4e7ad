// Reading "greet the person waving in the kitchen", "say hello to Jane". "introduce yourself",
// said to no one, is a talk about the robot itself (the verb's topic).
#include "reader.hpp"

namespace errand::language::reading {
namespace {

void greet(ClauseBuilder& b) {
  const Arg* who = b.person();
  const Item* verb = b.clause().verb;
  if (who == nullptr && verb != nullptr && verb->has(WordKind::topic))
    return readers::say_topic(b, verb->get(WordKind::topic)->value);  // "introduce yourself"
  if (who == nullptr) who = b.implicit_person();  // "greet them", said of the latest person
  if (who == nullptr) return b.missing("greet.person", "person");
  Frame frame;
  frame.task = "greet";
  PersonRef target = b.resolve(*who);
  if (target.at.empty()) target.at = b.place({Role::at, Role::none});
  frame.person = target;
  b.emit(std::move(frame));
}

}  // namespace

Reading greet_reading() { return {{VerbClass{"greet", greet}}, {FrameKind{"greet"}}}; }

}  // namespace errand::language::reading
