#pragma once
// hear: waits for an answer (thesis: "waits until it receives a specific input"). What the
// robot hears comes from the answers the caller scripted (SimulatedRobot::script_answers), then
// the config's speech.hear_script, then what the person in front says (their first answer).
// With `text` set, only an answer that contains it ends the wait; others are ignored. Nothing
// heard within speech.hear_wait seconds: no_answer. Results: heard.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class HearTask : public SimTask {
 public:
  using SimTask::SimTask;

 protected:
  void begin(const tasks::TaskInfo&, double now) override {
    waited_from_ = now;
    asked_person_ = false;
    busy_for(body().config().listen_time, now);
    set_info("listening");
  }

  void step(double now) override {
    set_progress(std::min(0.99, (now - waited_from_) / body().config().hear_wait));
    if (busy(now)) return;
    if (auto heard = next()) {
      if (!info().text.empty() && normalize_name(*heard).find(normalize_name(info().text)) == std::string::npos) {
        add_result("ignored", *heard);
        busy_for(body().config().listen_time, now);  // each answer takes its time to say
        return;
      }
      said_.clear();
      set_result("heard", *heard);
      return succeed("I heard: " + *heard);
    }
    if (now - waited_from_ >= body().config().hear_wait) return fail(tasks::Reason::no_answer, "I heard nothing");
    busy_for(body().config().listen_time, now);
  }

 private:
  std::optional<std::string> next() {
    if (auto scripted = body().next_heard()) {
      said_ = *scripted;
      repeats_ = 0;
      return body().as_heard(*scripted);
    }
    // Not understood: the person says it once or twice more.
    if (!said_.empty() && repeats_ < 2) {
      ++repeats_;
      return body().as_heard(said_);
    }
    if (asked_person_) return std::nullopt;
    asked_person_ = true;
    const world::Person* person = nearest_matching_person(body(), "", {});
    if (person && !person->answers.empty()) return person->answers.begin()->second;
    return std::nullopt;
  }

  double waited_from_ = 0.0;
  bool asked_person_ = false;
  std::string said_;  // the latest scripted answer, which a person repeats when misheard
  int repeats_ = 0;
};

}  // namespace errand::sim
