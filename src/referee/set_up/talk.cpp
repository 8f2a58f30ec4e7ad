// The referee's set-up for talk: what the robot must say, and to whom.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_talk(const Frame& frame) {
  Someone who = recipient(frame);
  auto& check = add_check(CheckKind::said_to, frame, {});
  check.person = who;
  if (!frame.topic.empty()) {
    auto sim = options_.sim;
    auto topic = frame.topic;
    if (topic_truth(sim, topic, 0.0).empty()) return "the robot knows no topic '" + topic + "'";
    check.phrases_at = [sim, topic](double time) { return topic_truth(sim, topic, time); };
    check.what = "the " + readable(topic) + " to " + describe_someone(who);
  } else {
    check.phrases = {frame.text};
    check.what = "\"" + frame.text + "\" to " + describe_someone(who);
  }
  return {};
}

SetUpRules talk_set_up() {
  return {.type = "talk", .set_up = &ScenarioBuilder::set_up_talk, .undone = Undone::said_to};
}

}  // namespace errand::referee::setup
