// Reading "wait for me at the entrance", "wait until Jane comes", "wait here for two minutes",
// and "when Jane arrives, ...": waiting for her first.
#include "reader.hpp"

namespace errand::language::reading {

void readers::wait(ClauseBuilder& b) {
  // Nothing is waited for with a thing: "wait it to me" was heard for "bring it to me", and
  // waiting for "me" would leave the thing unexplained.
  if (b.thing() != nullptr || b.find(ArgKind::it) != nullptr) {
    b.missing("wait.what", "whom or how long to wait for");
    return;
  }
  Frame frame;
  frame.task = "wait";
  frame.seconds = static_cast<int>(b.clause().seconds);
  if (const Arg* who = b.person()) {
    PersonRef target = b.resolve(*who);
    frame.at = target.at;  // "wait for Jane at the entrance": where to wait
    target.at.clear();
    frame.wait_for = target;
  } else if (b.find(ArgKind::me) != nullptr || b.clause().arrival_me) {
    frame.wait_for = operator_ref();
  }
  if (frame.at.empty()) frame.at = b.place({Role::at, Role::on, Role::none, Role::from});
  if (frame.at == "here") frame.at.clear();  // where the robot is
  if (!frame.wait_for && frame.seconds <= 0) {
    b.missing("wait.what", "whom or how long to wait for");
    return;
  }
  b.emit(std::move(frame));
}

Reading wait_reading() {
  VerbClass wait{"wait", readers::wait};
  wait.lasts_until_arrival = true;  // "wait until I come back"
  return {{wait}, {FrameKind{"wait"}}};
}

}  // namespace errand::language::reading
