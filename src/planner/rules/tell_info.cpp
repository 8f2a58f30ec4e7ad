// The planner's rules for tell_info: what the robot finds out and tells someone. About a person
// ("tell me the name of the person in the kitchen"): look at them, then tell. "Where is the
// coke?": answered from the map or where such things are kept, else searched for; "where is
// Jane?": looked for. "Is there milk in the fridge?" and "what is on the table?": two looks
// there, then the answer.
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

constexpr const char* type = "tell_info";

language::PersonRef recipient_of(const language::Frame& frame) {
  return frame.to_person ? *frame.to_person : operator_person();
}

// Then reports what the frame's latest step observed (the type of that step).
void report_latest(const language::Frame& frame, FramePlanning& planning, const std::string& info_key) {
  const auto steps = planning.steps();
  if (steps.empty()) return;  // nothing was observed to report
  // A copy: the report adds steps, which moves the ones before it.
  const std::string observed = steps.back().info.type;
  planning.report_to(recipient_of(frame), observed, info_key);
}

// "Where is the toy?" when the map has never seen one: look over the rooms, nearest first, then
// tell where it was found.
void search_then_tell_where(const language::Frame& frame, FramePlanning& planning) {
  language::Frame find;
  find.object = frame.about_thing->object;
  find.category = frame.about_thing->category;
  find.at = frame.about_thing->at;
  const std::size_t first_new = planning.steps().size();
  planning.search_for(find, FramePlanning::Search::to_find, find.at);
  const auto steps = planning.steps();
  if (steps.size() == first_new) return;  // a search adds at least its own step or a refusal
  // The search's own steps (not the drives it inserted) are what the answer reports.
  std::size_t search_step = first_new;
  for (std::size_t i = first_new; i < steps.size(); ++i) {
    if (steps[i].origin == StepOrigin::inserted) continue;
    steps[i].observed = true;
    search_step = i;
  }
  const std::string searched = steps[search_step].info.type;  // a copy: the report moves the steps
  planning.report_to(recipient_of(frame), searched, "location");
}

// "Where is the person wearing a blue sweater?": search for them (nearest rooms first), see
// which room they are in, then tell whoever asked.
void look_for_then_tell_where(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  info.type = type;
  info.person = planning.meet(*frame.about, type);
  info.person.at.clear();  // wherever the search found them: the robot stands with them
  tasks::set_parameter(info.parameters, "info", "location");
  planning.add_step(std::move(info), StepOrigin::command, "I do not know where they are: I go and look");
  planning.set_person_at_hand(std::nullopt);
  planning.report_to(recipient_of(frame), type, "location");
}

// "Where is the coke?", "do you know where Jane is?": answered from what the robot knows, and
// saying how it knows (its map, or where such things are usually kept), to the one who asked.
void plan_location_answer(const language::Frame& frame, FramePlanning& planning) {
  std::string answer;
  if (frame.about_thing && !(frame.about_thing->object.empty() && frame.about_thing->category.empty())) {
    const auto& thing = *frame.about_thing;
    const std::string name = thing.object.empty() ? thing.category : thing.object;
    auto candidates = planning.map().object_candidates(name, thing.at);
    auto usual = planning.map().usual_places(name);
    if (!candidates.empty() && candidates.front().reason.find("usually") == std::string::npos) {
      const auto& seen = candidates.front();
      answer = "The " + seen.object + " is on the " + seen.location + ", as far as my map knows.";
    } else if (!usual.empty()) {
      answer = "I have not seen one, but " + name + " is usually kept on the " + usual.front() + ".";
    } else {
      // Neither seen nor usually kept anywhere the robot knows: it goes and looks.
      return search_then_tell_where(frame, planning);
    }
  } else if (frame.about && !frame.about->empty()) {
    // People move: the robot goes and looks (where the map last saw them first), and tells
    // where it found them.
    return look_for_then_tell_where(frame, planning);
  } else {
    planning.refuse(type, "no_thing", "I was not told what to find out the place of");
    return;
  }
  planning.say_to(recipient_of(frame), answer, "answers where from what I know");
}

// "Is there milk in the refrigerator?", "is Jane in the kitchen?": go and count there (a look
// that finds none is an answer, not a failure), then tell whoever asked yes or no.
void plan_presence_answer(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  std::string place;
  if (frame.about_thing && !(frame.about_thing->object.empty() && frame.about_thing->category.empty())) {
    info.object = frame.about_thing->object;
    info.category = frame.about_thing->category;
    place = frame.about_thing->at;
    tasks::set_parameter(info.parameters, "what", "objects");
  } else if (frame.about && !frame.about->empty()) {
    info.person = to_person_description(*frame.about);
    place = frame.about->at;
    tasks::set_parameter(info.parameters, "what", "persons");
  }
  if (place.empty()) {
    planning.refuse(type, "no_place", "I was not told where to look");
    return;
  }
  if (!planning.go_to(place, "the question is about the " + place, type)) return;
  info.location = place;
  info.person.at = info.person.empty() ? std::string() : info.location;
  planning.count_twice(std::move(info), "to see whether it is there");
  planning.set_person_at_hand(std::nullopt);  // the robot left whoever it was with to look
  report_latest(frame, planning, "presence");
}

// "What is on the dinner table?": go and look at everything there (a count of all objects,
// which names them), then tell whoever asked what was seen.
void plan_contents_answer(const language::Frame& frame, FramePlanning& planning) {
  const std::string place = frame.about_thing ? frame.about_thing->at : frame.about ? frame.about->at : "";
  if (place.empty()) {
    planning.refuse(type, "no_place", "I was not told where to look");
    return;
  }
  if (!planning.go_to(place, "the question is about the " + place, type)) return;
  tasks::TaskInfo info;
  info.location = place;
  tasks::set_parameter(info.parameters, "what", "objects");
  planning.count_twice(std::move(info), "to see what is there");
  planning.set_person_at_hand(std::nullopt);  // the robot left whoever it was with to look
  report_latest(frame, planning, "contents");
}

// About a person: look at them (the tell_info task finds them and learns the name, pose or
// gesture), then tell the one it is for.
void plan(const language::Frame& frame, FramePlanning& planning) {
  if (frame.info == "location") return plan_location_answer(frame, planning);
  if (frame.info == "presence") return plan_presence_answer(frame, planning);
  if (frame.info == "contents") return plan_contents_answer(frame, planning);
  if (!frame.about || frame.about->empty()) {
    planning.refuse(type, "no_person", "I was not told whom to tell about");
    return;
  }
  if (frame.info.empty()) {
    planning.refuse(
        type, "no_info",
        "I was not told what to tell about " + describe_person(to_person_description(*frame.about)));
    return;
  }
  auto about = to_person_description(*frame.about);
  std::string where = about.at;
  if (where.empty() && !about.name.empty()) where = planning.map().person_place(about.name).value_or("");
  if (!where.empty() && !planning.go_to(where, "the person to tell about is at the " + where, type)) return;
  const auto& belief = planning.belief();
  tasks::TaskInfo info;
  info.type = type;
  info.person = about;
  info.person.at = where;
  info.location = where.empty() ? (belief.location.empty() ? belief.room : belief.location) : where;
  tasks::set_parameter(info.parameters, "info", frame.info);
  planning.add_step(std::move(info));
  planning.set_person_at_hand(std::nullopt);
  planning.report_to(recipient_of(frame), type, frame.info);
}

std::string describe_frame(const language::Frame& frame) {
  const auto to = person_in_frame(frame.to_person ? frame.to_person
                                                  : std::optional<language::PersonRef>(operator_person()));
  if (frame.about_thing) {
    const auto& about = *frame.about_thing;
    std::string what = !about.object.empty()     ? "the " + about.object
                       : !about.category.empty() ? "a " + about.category
                                                 : "what is there";
    std::string question = frame.info == "location"
                               ? "where " + what + " is"
                               : "whether " + what + " is" + place_phrase("at", about.at);
    return "tell " + question + " to " + to;
  }
  return "tell the " + frame.info + " of " + person_in_frame(frame.about) + " to " + to;
}

// What the person observed looked like ("The person at the sofa is called Jane"), or where they
// were found.
std::string tell(const Observed& observed) {
  const auto& seen = observed.seen;
  auto key = tasks::parameter_or(observed.report.parameters, "info", tasks::parameter_or(seen.parameters, "info"));
  auto value = first_of(observed.results, {"value", key, "person_" + key});
  auto who = "The person " + place_words(seen.location);
  if (value.empty()) return who + ": I could not tell their " + key;
  if (key == "name") return who + " is called " + value;
  if (key == "pose") return who + " is " + readable(value);
  if (key == "gesture") return who + " is " + readable(value);
  if (key == "location") {
    auto person = seen.person;
    person.at.clear();
    return describe_person(person) + " is in the " + value;
  }
  return who + ": " + key + " " + readable(value);
}

// Every answer ends with telling the one who asked: the operator unless someone else is named.
bool tells_the_operator(const language::Frame& frame) { return !frame.to_person || frame.to_person->me; }

}  // namespace

TaskRules tell_info_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .tells_the_operator = tells_the_operator,
          .observes = true,
          .tell = tell};
}

}  // namespace errand::planner::rules
