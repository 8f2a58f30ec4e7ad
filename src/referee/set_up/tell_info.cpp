// The referee's set-up for tell_info: what the robot must find out about a person and tell, or
// the answer to "where is ...?", "is there ...?" and "what is on ...?" from the truth.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

// "Where is the coke?": said to whoever asked, naming where it truly is (its location, or the
// room it is in). An answer from a stale map is wrong.
std::string ScenarioBuilder::set_up_location_question(const Frame& frame) {
  std::string id, what;
  if (frame.about_thing && !(frame.about_thing->object.empty() && frame.about_thing->category.empty())) {
    const auto& thing = *frame.about_thing;
    id = ensure_object(thing.object, thing.category, thing.at, thing.at.empty());
    what = thing.object.empty() ? thing.category : thing.object;
  } else if (frame.about) {
    id = ensure_person(*frame.about);
    what = describe(*frame.about);
    if (what.rfind("the ", 0) == 0) what = what.substr(4);
  } else {
    return "nothing to tell the place of";
  }
  if (id.empty()) return "the " + what + " could not be put anywhere";
  std::vector<std::string> phrases;
  if (const auto* object = truth().object(id); object != nullptr && !object->placement.location.empty()) {
    phrases.push_back(truth().name_of(object->placement.location));
  }
  if (const auto* person = truth().person(id); person != nullptr && !person->location.empty()) {
    phrases.push_back(truth().name_of(person->location));
  }
  if (const auto* room = truth().room_of(id)) phrases.push_back(room->name.empty() ? room->id : room->name);
  if (phrases.empty()) return "the " + what + " is nowhere to be named";
  Someone who = recipient(frame);
  auto& check = add_check(CheckKind::said_to, frame,
                          "where the " + what + " is (" + phrases.front() + ") to " + describe_someone(who));
  check.phrases = phrases;
  check.person = who;
  return {};
}

// "Is there milk in the refrigerator?", "is Jane in the kitchen?": the referee makes the answer
// yes or no at random, and the robot must say that one to whoever asked.
std::string ScenarioBuilder::set_up_presence_question(const Frame& frame) {
  const bool thing =
      frame.about_thing && !(frame.about_thing->object.empty() && frame.about_thing->category.empty());
  if (!thing && !(frame.about && !frame.about->empty())) return "nothing to ask about";
  const std::string place = thing ? frame.about_thing->at : frame.about->at;
  const auto id = place_id(place);
  if (id.empty()) return "unknown place '" + place + "'";
  const bool present = random_() % 2 == 0;
  if (thing) {
    const auto& about = *frame.about_thing;
    close_place(id);
    if (present && ensure_object(about.object, about.category, place, false).empty()) {
      return "nothing like that can be put on the " + place;
    }
    for (const auto& object : std::vector<Object>(truth().semantic().objects)) {
      if (present || !object_matches(object, about.object, about.category) || !at_place(object, place))
        continue;
      if (!move_object_elsewhere(object.id, id))
        return "the " + object.name + " cannot be taken away from the " + place;
      name_object(object.id);
    }
  } else {
    scenario_.described_places.push_back(id);
    if (present && ensure_person(*frame.about).empty())
      return "nobody like that can be placed at the " + place;
    auto who = *frame.about;
    who.at.clear();
    for (const auto& person : std::vector<Person>(truth().semantic().people)) {
      if (present || !fits(person, who) ||
          !point_at_place(truth(), person.position.position(), id, options_.reach))
        continue;
      if (!move_person_elsewhere(person.id, id))
        return person.name + " cannot be taken away from the " + place;
      name_person(person.id);
    }
  }
  Someone asker = recipient(frame);
  auto& check = add_check(CheckKind::said_to, frame,
                          std::string(present ? "yes" : "no") + ", said to " + describe_someone(asker));
  check.phrases = {present ? "yes" : "no"};
  check.person = asker;
  return {};
}

// "What is on the dinner table?": the robot must name everything that stands there, and
// nothing that stands elsewhere in the home, to whoever asked. Nothing is moved on or off it.
std::string ScenarioBuilder::set_up_contents_question(const Frame& frame) {
  const std::string place = frame.about_thing ? frame.about_thing->at : frame.about ? frame.about->at : "";
  if (place.empty()) return "no place to ask about";
  const auto id = place_id(place);
  if (id.empty()) return "unknown place '" + place + "'";
  close_place(id);
  std::vector<std::string> there, elsewhere;
  for (const auto& object : truth().semantic().objects) {
    if (at_place(object, place)) {
      name_object(object.id);
      there.push_back(object.name);
    }
  }
  for (const auto& object : truth().semantic().objects) {
    if (!at_place(object, place) && std::find(there.begin(), there.end(), object.name) == there.end() &&
        std::find(elsewhere.begin(), elsewhere.end(), object.name) == elsewhere.end()) {
      elsewhere.push_back(object.name);
    }
  }
  Someone asker = recipient(frame);
  auto& check = add_check(CheckKind::said_to, frame,
                          (there.empty() ? std::string("that nothing is") : "what is") + " on the " + place +
                              ", said to " + describe_someone(asker));
  if (there.empty()) check.phrases = {"nothing"};
  check.all_phrases = there;
  check.wrong_phrases = elsewhere;
  check.person = asker;
  return {};
}

std::string ScenarioBuilder::set_up_tell_info(const Frame& frame) {
  if (frame.info == "location") return set_up_location_question(frame);
  if (frame.info == "presence") return set_up_presence_question(frame);
  if (frame.info == "contents") return set_up_contents_question(frame);
  if (!frame.about) return "nobody to tell about";
  auto about = ensure_person(*frame.about);
  auto* person = truth().person(about);
  if (person == nullptr) return "the person to tell about could not be placed";
  if (frame.info == "gesture" && person->gesture.empty()) {
    static const char* gestures[] = {"waving", "raising_left_arm", "pointing_right"};
    Person changed = *person;
    changed.gesture = gestures[random_() % 3];
    world::UpdateRequest update;
    update.put(changed);
    (void)truth().apply(update);
    person = truth().person(about);
  }
  std::string value = frame.info == "name"   ? person->name
                      : frame.info == "pose" ? person->pose
                                             : person->gesture;
  if (value.empty()) return "the person has no " + frame.info + " to tell";
  Someone who = recipient(frame);  // may move people: `person` is not used after this
  auto& check = add_check(CheckKind::said_to, frame,
                          "the " + frame.info + " (" + readable(value) + ") to " + describe_someone(who));
  check.phrases = {readable(value)};
  check.person = who;
  return {};
}

SetUpRules tell_info_set_up() {
  return {.type = "tell_info", .set_up = &ScenarioBuilder::set_up_tell_info, .undone = Undone::said_to};
}

}  // namespace errand::referee::setup
