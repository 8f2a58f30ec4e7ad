// The referee's set-up for the tasks with a person: find_person, greet, answer, follow, guide,
// learn and recognize. The person is put where the command says (or somewhere to be searched
// for), and the check is what the robot did with them.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_person_task(const Frame& frame) {
  const auto& task = frame.task;
  // "the person in front of you" is whoever stands there: the operator, unless the command
  // took the robot elsewhere first.
  bool in_front = frame.person && same_name(frame.person->at, "here");
  // "learn Susi": the robot gives the person before it that name (the thesis's learn).
  if (task == "learn" && frame.person && !frame.person->me && !frame.person->name.empty() &&
      frame.person->at.empty()) {
    in_front = true;
  }
  if (in_front) return set_up_person_in_front(frame);
  std::string id;
  PersonRef description;
  if (frame.person && !frame.person->me && !frame.person->empty()) {
    description = *frame.person;
    if (description.at.empty() && !frame.from.empty()) description.at = frame.from;
    id = ensure_person(description);
    if (id.empty()) return "nobody like " + describe(description) + " can be placed";
  } else if (frame.person && frame.person->me) {
    id = "operator";
    description.me = true;
  } else if (!current_person_.id.empty()) {
    id = current_person_.id;
    description = current_person_.description;
  }
  Someone who = id.empty() ? Someone{} : someone(id, description);
  if (task == "find_person") {
    if (id.empty() || id == "operator") {
      scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) +
                                    " (find_person): whoever is in front of the robot");
      return {};
    }
    add_check(CheckKind::person_met, frame, describe(description)).person = who;
  } else if (task == "greet") {
    auto& check = add_check(CheckKind::said_to, frame, "a greeting to " + describe(description));
    check.phrases = {"hello", "hi", "nice to meet you", "good morning", "good afternoon", "good evening"};
    check.person = who;
  } else if (task == "answer") {
    if (options_.sim.answers.empty()) return "the robot knows no questions to be asked";
    auto it = options_.sim.answers.begin();
    std::advance(it, static_cast<long>(random_() % options_.sim.answers.size()));
    scenario_.heard.push_back(it->first);
    auto& check = add_check(CheckKind::said_to, frame,
                            "the answer to \"" + it->first + "\" to " + describe(description));
    check.phrases = {it->second};
    check.person = who.empty() ? Someone{"operator", std::nullopt, {}, false} : who;
  } else if (task == "follow" || task == "guide") {
    if (id.empty() || id == "operator") {
      scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) + " (" + task +
                                    "): nobody said to " + task);
      return {};
    }
    std::string destination = same_name(frame.to, "me") ? std::string() : frame.to;
    if (task == "guide" && destination.empty()) return "a guide needs a destination";
    auto& check =
        add_check(task == "guide" ? CheckKind::person_taken_to : CheckKind::person_followed, frame,
                  describe(description) + (destination.empty() ? std::string() : " to the " + destination));
    check.person = who;
    check.place_id = place_id(destination);
    if (!destination.empty() && check.place_id.empty()) return "unknown place '" + destination + "'";
    if (!destination.empty()) current_place_ = destination;
  } else if (task == "learn" || task == "recognize") {
    auto kind = task == "learn" ? CheckKind::learned : CheckKind::recognized;
    if (!frame.object.empty() || !frame.category.empty()) {
      auto object = ensure_object(frame.object, frame.category, current_place_, false);
      if (object.empty()) return "no object '" + wanted(frame) + "' can be put there";
      auto& check = add_check(kind, frame, wanted(frame));
      set_object(check, frame);
      check.object_id = object;
    } else if (!id.empty()) {
      add_check(kind, frame, describe(description)).person = who;
    } else {
      scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) + " (" + task +
                                    "): whoever is in front of the robot");
    }
  }
  if (!id.empty() && id != "operator") {
    current_person_ = {description, id};
    front_person_ = false;
  }
  return {};
}

// "the person in front of you": whoever stands before the robot when the task runs.
std::string ScenarioBuilder::set_up_person_in_front(const Frame& frame) {
  const auto& task = frame.task;
  Someone who;
  who.in_front = true;
  if (task == "greet") {
    auto& check = add_check(CheckKind::said_to, frame, "a greeting to the person in front of the robot");
    check.phrases = {"hello", "hi", "nice to meet you"};
    check.person = who;
  } else if (task == "learn" || task == "recognize" || task == "follow") {
    auto kind = task == "learn"       ? CheckKind::learned
                : task == "recognize" ? CheckKind::recognized
                                      : CheckKind::person_followed;
    add_check(kind, frame, "the person in front of the robot").person = who;
  } else {
    scenario_.unchecked.push_back("frame " + std::to_string(frame_ + 1) + " (" + task +
                                  "): whoever is in front of the robot");
  }
  current_person_ = {};
  front_person_ = true;
  return {};
}

SetUpRules find_person_set_up() {
  return {.type = "find_person",
          .set_up = &ScenarioBuilder::set_up_person_task,
          .evidence = person_met,
          .looks = true};
}
SetUpRules greet_set_up() {
  return {.type = "greet", .set_up = &ScenarioBuilder::set_up_person_task, .undone = Undone::said_to};
}
SetUpRules answer_set_up() {
  return {.type = "answer", .set_up = &ScenarioBuilder::set_up_person_task, .undone = Undone::said_to};
}
SetUpRules follow_set_up() {
  return {.type = "follow",
          .set_up = &ScenarioBuilder::set_up_person_task,
          .undone = Undone::person_followed,
          .evidence = person_followed};
}
SetUpRules guide_set_up() {
  return {.type = "guide",
          .set_up = &ScenarioBuilder::set_up_person_task,
          .undone = Undone::person_taken_to,
          .evidence = person_guided};
}
SetUpRules learn_set_up() {
  return {.type = "learn", .set_up = &ScenarioBuilder::set_up_person_task, .evidence = identity_learned};
}
SetUpRules recognize_set_up() {
  return {
      .type = "recognize", .set_up = &ScenarioBuilder::set_up_person_task, .evidence = identity_recognized};
}

}  // namespace errand::referee::setup
