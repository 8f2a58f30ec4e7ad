// The referee's set-up for the tasks with a person: find_person, greet, answer, follow, guide,
// learn and recognize. The person is put where the command says (or somewhere to be searched
// for), and the check is what the robot did with them. What they share is placing the person
// (place_person) and "the person in front of you"; each type's own check is its function below.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

// "the person in front of you" is whoever stands there: the operator, unless the command
// took the robot elsewhere first.
bool ScenarioBuilder::means_whoever_is_in_front(const Frame& frame) const {
  return frame.person && same_name(frame.person->at, "here");
}

// The person the frame is about: the one described, placed in the truth; the operator; or the
// person of the frames before. Returns what makes the frame impossible to set up.
std::string ScenarioBuilder::place_person(const Frame& frame, PersonSlot& person) {
  if (frame.person && !frame.person->me && !frame.person->empty()) {
    person.description = *frame.person;
    if (person.description.at.empty() && !frame.from.empty()) person.description.at = frame.from;
    person.id = ensure_person(person.description);
    if (person.id.empty()) return "nobody like " + describe(person.description) + " can be placed";
  } else if (frame.person && frame.person->me) {
    person.id = "operator";
    person.description.me = true;
  } else if (!current_person_.id.empty()) {
    person = current_person_;
  }
  return {};
}

Someone ScenarioBuilder::who_is(const PersonSlot& person) const {
  return person.id.empty() ? Someone{} : someone(person.id, person.description);
}

// The frames after this one mean this person by "them".
std::string ScenarioBuilder::person_done(const PersonSlot& person) {
  if (!person.id.empty() && person.id != "operator") {
    current_person_ = person;
    front_person_ = false;
  }
  return {};
}

// "the person in front of you": whoever stands before the robot when the task runs is the one
// the check accepts.
std::string ScenarioBuilder::whoever_is_in_front(const Frame& frame, std::optional<CheckKind> kind,
                                                 const std::string& what) {
  if (kind) {
    auto& check = add_check(*kind, frame, what);
    check.person.in_front = true;
    if (*kind == CheckKind::said_to) check.phrases = {"hello", "hi", "nice to meet you"};
  } else {
    leave_unchecked(frame, "whoever is in front of the robot");
  }
  current_person_ = {};
  front_person_ = true;
  return {};
}

std::string ScenarioBuilder::set_up_find_person(const Frame& frame) {
  if (means_whoever_is_in_front(frame)) return whoever_is_in_front(frame, std::nullopt, "");
  PersonSlot person;
  if (auto problem = place_person(frame, person); !problem.empty()) return problem;
  if (person.id.empty() || person.id == "operator") {
    leave_unchecked(frame, "whoever is in front of the robot");
    return {};
  }
  add_check(CheckKind::person_met, frame, describe(person.description)).person = who_is(person);
  return person_done(person);
}

std::string ScenarioBuilder::set_up_greet(const Frame& frame) {
  if (means_whoever_is_in_front(frame))
    return whoever_is_in_front(frame, CheckKind::said_to, "a greeting to the person in front of the robot");
  PersonSlot person;
  if (auto problem = place_person(frame, person); !problem.empty()) return problem;
  auto& check = add_check(CheckKind::said_to, frame, "a greeting to " + describe(person.description));
  check.phrases = {"hello", "hi", "nice to meet you", "good morning", "good afternoon", "good evening"};
  check.person = who_is(person);
  return person_done(person);
}

// The operator asks one of the questions the robot knows; the true answer must be said back.
std::string ScenarioBuilder::set_up_answer(const Frame& frame) {
  if (means_whoever_is_in_front(frame)) return whoever_is_in_front(frame, std::nullopt, "");
  PersonSlot person;
  if (auto problem = place_person(frame, person); !problem.empty()) return problem;
  if (options_.sim.answers.empty()) return "the robot knows no questions to be asked";
  auto it = options_.sim.answers.begin();
  std::advance(it, static_cast<long>(random_() % options_.sim.answers.size()));
  scenario_.heard.push_back(it->first);
  auto& check = add_check(CheckKind::said_to, frame,
                          "the answer to \"" + it->first + "\" to " + describe(person.description));
  check.phrases = {it->second};
  const Someone who = who_is(person);
  check.person = who.empty() ? Someone{"operator", std::nullopt, {}, false} : who;
  return person_done(person);
}

// follow and guide: the person ends at the destination said (for a guide there must be one)
// with the robot beside them.
std::string ScenarioBuilder::set_up_person_moved(const Frame& frame, CheckKind kind, bool needs_destination) {
  PersonSlot person;
  if (auto problem = place_person(frame, person); !problem.empty()) return problem;
  if (person.id.empty() || person.id == "operator") {
    leave_unchecked(frame, "nobody said to " + frame.task);
    return {};
  }
  std::string destination = same_name(frame.to, "me") ? std::string() : frame.to;
  if (needs_destination && destination.empty()) return "a guide needs a destination";
  auto& check = add_check(
      kind, frame,
      describe(person.description) + (destination.empty() ? std::string() : " to the " + destination));
  check.person = who_is(person);
  check.place_id = place_id(destination);
  if (!destination.empty() && check.place_id.empty()) return "unknown place '" + destination + "'";
  if (!destination.empty()) current_place_ = destination;
  return person_done(person);
}

std::string ScenarioBuilder::set_up_follow(const Frame& frame) {
  if (means_whoever_is_in_front(frame))
    return whoever_is_in_front(frame, CheckKind::person_followed, "the person in front of the robot");
  return set_up_person_moved(frame, CheckKind::person_followed, false);
}

std::string ScenarioBuilder::set_up_guide(const Frame& frame) {
  if (means_whoever_is_in_front(frame)) return whoever_is_in_front(frame, std::nullopt, "");
  return set_up_person_moved(frame, CheckKind::person_taken_to, true);
}

// learn and recognize: the robot learned or recognised the right person, or the right object.
std::string ScenarioBuilder::set_up_identity(const Frame& frame, CheckKind kind) {
  PersonSlot person;
  if (auto problem = place_person(frame, person); !problem.empty()) return problem;
  if (!frame.object.empty() || !frame.category.empty()) {
    auto object = ensure_object(frame.object, frame.category, current_place_, false);
    if (object.empty()) return "no object '" + wanted(frame) + "' can be put there";
    auto& check = add_check(kind, frame, wanted(frame));
    set_object(check, frame);
    check.object_id = object;
  } else if (!person.id.empty()) {
    add_check(kind, frame, describe(person.description)).person = who_is(person);
  } else {
    leave_unchecked(frame, "whoever is in front of the robot");
  }
  return person_done(person);
}

std::string ScenarioBuilder::set_up_learn(const Frame& frame) {
  // "learn Susi": the robot gives the person before it that name (the thesis's learn).
  const bool names_whoever_is_there =
      frame.person && !frame.person->me && !frame.person->name.empty() && frame.person->at.empty();
  if (means_whoever_is_in_front(frame) || names_whoever_is_there)
    return whoever_is_in_front(frame, CheckKind::learned, "the person in front of the robot");
  return set_up_identity(frame, CheckKind::learned);
}

std::string ScenarioBuilder::set_up_recognize(const Frame& frame) {
  if (means_whoever_is_in_front(frame))
    return whoever_is_in_front(frame, CheckKind::recognized, "the person in front of the robot");
  return set_up_identity(frame, CheckKind::recognized);
}

SetUpRules find_person_set_up() {
  return {.type = "find_person",
          .set_up = &ScenarioBuilder::set_up_find_person,
          .evidence = person_met,
          .looks = true};
}
SetUpRules greet_set_up() {
  return {.type = "greet", .set_up = &ScenarioBuilder::set_up_greet, .undone = Undone::said_to};
}
SetUpRules answer_set_up() {
  return {.type = "answer", .set_up = &ScenarioBuilder::set_up_answer, .undone = Undone::said_to};
}
SetUpRules follow_set_up() {
  return {.type = "follow",
          .set_up = &ScenarioBuilder::set_up_follow,
          .undone = Undone::person_followed,
          .evidence = person_followed};
}
SetUpRules guide_set_up() {
  return {.type = "guide",
          .set_up = &ScenarioBuilder::set_up_guide,
          .undone = Undone::person_taken_to,
          .evidence = person_guided};
}
SetUpRules learn_set_up() {
  return {.type = "learn", .set_up = &ScenarioBuilder::set_up_learn, .evidence = identity_learned};
}
SetUpRules recognize_set_up() {
  return {.type = "recognize", .set_up = &ScenarioBuilder::set_up_recognize, .evidence = identity_recognized};
}

}  // namespace errand::referee::setup
