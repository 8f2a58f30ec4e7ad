#pragma once
// answer: listens to a question or quiz (parameter "kind") of the person described (or whoever
// is in front of the robot), then answers it from the answer set of the sim config. The
// question is the next scripted answer when the caller set one (see hear), else one of the
// person's own questions, else one of the answer set (seeded). Fails with not_found (nobody to
// ask) and no_answer (a question the robot does not know). Results: question, answer.

#include "errand/sim/sim_task.hpp"
#include "tasks/common.hpp"
#include "tasks/find_person_task.hpp"

namespace errand::sim {

class AnswerTask : public SimTask {
 public:
  using SimTask::SimTask;
  static tasks::ParameterList provided_parameters() {
    return {{"kind", tasks::ParameterType::text, "question", "what is answered: question or quiz"}};
  }

 protected:
  void begin(const tasks::TaskInfo& info, double now) override {
    answered_ = false;
    question_.clear();
    const world::Person* person = nearest_matching_person(body(), "", info.person);
    if (!info.person.empty() && !person) return fail(tasks::Reason::not_found, "I do not see the person to answer");
    auto scripted = body().next_heard();
    // Asked again after a failed answer, the person repeats the question they asked.
    if (!scripted && !asked_.empty()) scripted = asked_;
    if (scripted) {
      asked_ = *scripted;
      question_ = body().as_heard(*scripted);
    } else if (person && !person->answers.empty()) {
      auto it = person->answers.begin();
      std::advance(it, static_cast<long>(body().pick(person->answers.size())));
      question_ = it->first;
    } else if (!body().config().answers.empty()) {
      auto it = body().config().answers.begin();
      std::advance(it, static_cast<long>(body().pick(body().config().answers.size())));
      question_ = it->first;
    } else {
      return fail(tasks::Reason::no_answer, "nobody asked me anything");
    }
    set_result("question", question_);
    busy_for(body().config().listen_time, now);
    set_info("listening to the " + parameter("kind"));
  }

  void step(double now) override {
    set_progress(answered_ ? 0.5 + 0.5 * action_progress(now) : 0.5 * action_progress(now));
    if (busy(now)) return;
    if (answered_) return succeed("I answered");
    auto known = body().config().answers.find(normalize_question(question_));
    if (known == body().config().answers.end()) {
      body().say("Sorry, I do not know the answer to that.");
      return fail(tasks::Reason::no_answer, "I do not know the answer to '" + question_ + "'");
    }
    asked_.clear();
    body().turn_to_listener(info().person);  // the answer goes to whoever asked
    body().say(known->second);
    set_result("answer", known->second);
    answered_ = true;
    busy_for(body().speech_duration(known->second), now);
  }

 private:
  std::string question_;
  std::string asked_;  // the question as the person said it, until it is answered
  bool answered_ = false;
};

}  // namespace errand::sim
