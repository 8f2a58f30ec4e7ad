// Verifying and completing frames into a plan (thesis 3.2.7, "Verifying the information
// received"), extended with person search, category candidates and the operator's place.

#include <algorithm>
#include <optional>
#include <set>
#include <variant>

#include "errand/common/text.hpp"
#include "errand/planner/plan.hpp"
#include "errand/planner/task_rules.hpp"

namespace errand::planner {

const char* to_string(StepOrigin origin) {
  switch (origin) {
    case StepOrigin::command: return "command";
    case StepOrigin::inserted: return "inserted";
    case StepOrigin::recovery: return "recovery";
    case StepOrigin::alternative: return "alternative";
  }
  return "command";
}

tasks::PersonDescription to_person_description(const language::PersonRef& person) {
  tasks::PersonDescription description;
  description.me = person.me;
  description.name = person.name;
  description.gesture = person.gesture;
  description.pose = person.pose;
  if (person.clothing) {
    description.clothing_color = person.clothing->color;
    description.clothing_garment = person.clothing->garment;
  }
  description.at = person.at;
  return description;
}

language::PersonRef operator_person() {
  language::PersonRef person;
  person.me = true;
  return person;
}

namespace {

using tasks::PersonDescription;
using tasks::TaskInfo;

std::string with_article(const std::string& thing) { return thing.empty() ? std::string("something") : "the " + thing; }

std::string readable(std::string_view text) {
  std::string out(text);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

// Builds the steps of one frame. Keeps the belief of where the robot will be up to date.
class FramePlanner final : public FramePlanning {
 public:
  FramePlanner(std::size_t frame_index, const MapView& map, const PlanContext& context, const PlannerConfig& config,
               PlanningState& state)
      : frame_(frame_index), map_(map), context_(context), config_(config), state_(state), belief_(state.robot),
        person_at_hand_(state.person_at_hand) {}

  // The steps of a report noted while the frame was planned (PlanningState::deferred_reports).
  std::vector<PlanStep> deferred_report(const PlanningState::DeferredReport& report) {
    report_to(report.recipient, report.what, report.info_key);
    return std::move(steps_);
  }

  std::vector<PlanStep> plan(const language::Frame& frame) {
    const auto& task = frame.task;
    if (task == "navigate") plan_navigate(frame);
    else if (task == "find_object") plan_find_object(frame);
    else if (task == "grab") plan_grab(frame);
    else if (task == "place") plan_place(frame);
    else if (task == "deliver") plan_deliver(frame);


    else if (task == "tell_info") plan_tell_info(frame);
    else if (task == "stop" || task == "continue") {
      skip(task, "interruption_in_command",
           "'" + task + "' interrupts a running command; said inside a command it has nothing to interrupt");
    } else if (const auto* rules = rules_for(task); rules != nullptr && rules->plan != nullptr) {
      rules->plan(frame, *this);
    } else {
      // An open set of task types: a type the planner has no rules for is passed on as it is.
      TaskInfo info;
      info.type = task;
      info.object = frame.object;
      info.category = frame.category;
      info.location = frame.at;  // a place task ("place_tasks" in the language file) said where
      if (frame.person) info.person = to_person_description(*frame.person);
      info.text = frame.text;
      push(std::move(info), StepOrigin::command, "");
    }
    return std::move(steps_);
  }

  // What a type's rules (task_rules.hpp) may use.
  [[nodiscard]] const MapView& map() const override { return map_; }
  [[nodiscard]] const PlannerConfig& config() const override { return config_; }
  [[nodiscard]] RobotBelief& belief() override { return belief_; }
  [[nodiscard]] const std::optional<PersonDescription>& person_at_hand() const override { return person_at_hand_; }
  void set_person_at_hand(std::optional<PersonDescription> person) override { person_at_hand_ = std::move(person); }
  PersonDescription meet(const language::PersonRef& ref, const std::string& for_task) { return meet(ref, for_task, ""); }
  PlanStep& add_step(TaskInfo info) override { return push(std::move(info), StepOrigin::command, ""); }
  void refuse(const std::string& type, std::string reason, std::string message) override {
    skip(type, std::move(reason), std::move(message));
  }

 private:
  PlanStep& push(TaskInfo info, StepOrigin origin, std::string note) {
    PlanStep step;
    step.info = std::move(info);
    step.origin = origin;
    step.frame = frame_;
    step.note = std::move(note);
    steps_.push_back(std::move(step));
    return steps_.back();
  }

  void skip(const std::string& type, std::string reason, std::string message) {
    TaskInfo info;
    info.type = type;
    auto& step = push(std::move(info), StepOrigin::command, "");
    step.skip_reason = std::move(reason);
    step.skip_message = std::move(message);
  }

  // Places are passed on by name; "me" stays "me" (the skill side knows where the operator is).
  std::string resolve_place_name(const std::string& name) const { return name; }

  // Drives to `place_name` unless the robot is already there. Returns false (and adds a skipped
  // step) when the map has no such place. "me" is the operator: the skill side knows where they
  // wait, the planner only which room that is.
  bool go_to(const std::string& place_name, const std::string& why, const std::string& frame_task) override {
    if (same_name(place_name, "me")) {
      if (same_name(belief_.location, "me")) return true;
      TaskInfo info;
      info.type = "navigate";
      info.location = "me";
      push(std::move(info), StepOrigin::inserted, why);
      belief_.location = "me";
      if (auto place = map_.place(context_.operator_place)) belief_.room = place->room;
      return true;
    }
    const auto& target = place_name;
    if (target.empty()) return true;  // nowhere said, nowhere known: act where the robot is
    auto place = map_.place(target);
    if (!place) {
      skip(frame_task, "unknown_place", "I do not know where the " + target + " is");
      return false;
    }
    if (!belief_.location.empty() && same_name(belief_.location, place->name)) return true;
    if (place->kind == PlaceKind::room && !belief_.room.empty() && same_name(belief_.room, place->name)) return true;
    TaskInfo info;
    info.type = "navigate";
    info.location = place->name;
    push(std::move(info), StepOrigin::inserted, why);
    arrive(*place);
    return true;
  }

  void arrive(const PlaceInfo& place) override {
    belief_.room = place.room;
    belief_.location = place.kind == PlaceKind::room ? std::string{} : place.name;
  }

  void plan_navigate(const language::Frame& frame) {
    auto target = resolve_place_name(frame.to);
    if (target.empty()) {
      skip("navigate", "no_destination", "I was not told where to go");
      return;
    }
    if (same_name(target, "me")) {
      TaskInfo info;
      info.type = "navigate";
      info.location = "me";
      push(std::move(info), StepOrigin::command, "");
      belief_.location = "me";
      if (auto place = map_.place(context_.operator_place)) belief_.room = place->room;
      return;
    }
    auto place = map_.place(target);
    if (!place) {
      skip("navigate", "unknown_place", "I do not know where the " + target + " is");
      return;
    }
    TaskInfo info;
    info.type = "navigate";
    info.location = place->name;
    push(std::move(info), StepOrigin::command, "");
    arrive(*place);
    state_.moved_by_command = true;
  }

  std::vector<ObjectCandidate> candidates_for(const language::Frame& frame, const std::string& near) const {
    const auto& wanted = frame.object.empty() ? frame.category : frame.object;
    if (wanted.empty()) return {};
    auto candidates = map_.object_candidates(wanted, resolve_place_name(near));
    if (candidates.size() > static_cast<std::size_t>(config_.max_candidates)) {
      candidates.resize(static_cast<std::size_t>(config_.max_candidates));
    }
    return candidates;
  }

  // The surfaces of a room to look at one by one, the likely ones first.
  std::vector<ObjectCandidate> surfaces_to_search(const language::Frame& frame, const std::string& room) const {
    std::vector<ObjectCandidate> surfaces;
    const auto& wanted = frame.object.empty() ? frame.category : frame.object;
    auto usual = wanted.empty() ? std::vector<std::string>{} : map_.usual_places(wanted);
    auto in_room = map_.surfaces_in(room);
    auto likely = [&](const std::string& surface) {
      return std::any_of(usual.begin(), usual.end(), [&](const std::string& place) { return same_name(place, surface); });
    };
    std::stable_partition(in_room.begin(), in_room.end(), likely);
    for (auto& surface : in_room) {
      std::string reason = likely(surface) ? "such things are usually kept there" : "looking over the " + room + " place by place";
      surfaces.push_back({"", std::move(surface), std::move(reason)});
    }
    return surfaces;
  }

  // Looks over a whole room (the robot is there); for a grab, then takes what the search found
  // where it was seen. `candidates` are the places to try when the room holds none.
  void search_room(const language::Frame& frame, const std::string& type, const std::string& room,
                   std::vector<ObjectCandidate> candidates, bool place_said = true) {
    TaskInfo info;
    info.type = "find_object";
    info.object = frame.object;
    info.category = frame.category;
    info.location = room;
    auto& step = push(std::move(info), type == "find_object" ? StepOrigin::command : StepOrigin::inserted,
                      "looking over the whole " + room);
    step.place_said = place_said;  // the room said, or where the command sent the robot
    keep_off_where_it_goes(step, type);
    // A look from the middle of a room does not see every surface: the room's surfaces come next,
    // where such things are usually kept first, then the places outside it.
    step.candidates = surfaces_to_search(frame, room);
    step.candidates.insert(step.candidates.end(), std::make_move_iterator(candidates.begin()),
                           std::make_move_iterator(candidates.end()));
    if (type != "grab") return;
    TaskInfo grab;
    grab.type = "grab";
    grab.object = frame.object;
    grab.category = frame.category;
    auto& taking = push(std::move(grab), StepOrigin::command, "takes what the search found");
    taking.uses_found_object = true;
    keep_off_where_it_goes(taking, type);
  }

  // A grab (and the search for it) leaves alone what already stands where the thing is to go:
  // "put the cup in the dishwasher" means a cup that is not in it, nor the one just put there.
  void keep_off_where_it_goes(PlanStep& step, const std::string& type) const {
    if (type != "grab" || state_.taking_to.empty()) return;
    step.not_from = state_.taking_to;
    tasks::set_parameter(step.info.parameters, "not_at", state_.taking_to);
  }

  // find_object and a grab without a find before it: drive to the best candidate, try there,
  // keep the others for recovery.
  void plan_object_search(const language::Frame& frame, const std::string& type, const std::string& near) {
    TaskInfo info;
    info.type = type;
    info.object = frame.object;
    info.category = frame.category;
    std::string look_at = resolve_place_name(near);
    auto near_place = look_at.empty() ? std::nullopt : map_.place(look_at);
    if (near_place && near_place->kind == PlaceKind::room) {
      // "in the kitchen": look over the whole room; a grab then takes it where it was seen.
      if (!go_to(look_at, "the search covers the " + look_at, type)) return;
      search_room(frame, type, near_place->name, {});
      return;
    }
    auto candidates = candidates_for(frame, near);
    if (type == "grab" && resolve_place_name(near).empty() && !state_.taking_to.empty()) {
      // "Put the cup in the dishwasher": not a cup that is in the dishwasher already.
      std::erase_if(candidates, [&](const ObjectCandidate& c) { return same_name(c.location, state_.taking_to); });
    }
    std::string note;
    if (look_at.empty() && (type == "find_object" || type == "grab") && (!belief_.location.empty() || !belief_.room.empty()) &&
        !same_name(belief_.location, "me") && state_.moved_by_command) {
      // "go to the shelf then find a toy": look where the command took the robot first. A
      // location is a landmark there, not a promise that the toy stands on it ("go to the coat
      // rack then find a toy"), so the search covers the room around it.
      look_at = belief_.location.empty() ? belief_.room : belief_.location;
      note = "looking where I was sent first";
      auto here = map_.place(look_at);
      // A grab takes from the surface it was sent to; a search covers the room around it.
      if (here && here->kind != PlaceKind::room && !here->room.empty() && type == "find_object") {
        look_at = here->room;
        here = map_.place(look_at);
      }
      if (here && here->kind == PlaceKind::room) {
        if (!go_to(look_at, "", type)) return;
        search_room(frame, type, look_at, std::move(candidates));
        return;
      }
    }
    if (!candidates.empty() && note.empty()) {
      const auto& best = candidates.front();
      if (look_at.empty()) look_at = best.location;
      if (!best.object.empty() && frame.object.empty()) note = "most likely: the " + best.object + ", " + best.reason;
      else note = best.reason;
    } else if (look_at.empty() && !belief_.room.empty() && !same_name(belief_.location, "me")) {
      // Nowhere known: look over the room the robot is in, then further (max_search_places).
      search_room(frame, type, belief_.room, {}, false);
      return;
    } else if (look_at.empty()) {
      note = "I know no place for " + with_article(frame.object.empty() ? frame.category : frame.object) +
             "; I look where I am";
    }
    if (!look_at.empty() && !go_to(look_at, "the " + readable(type) + " needs the robot at the " + look_at, type)) return;
    info.location = look_at.empty() ? (belief_.location.empty() ? belief_.room : belief_.location) : look_at;
    auto& step = push(std::move(info), StepOrigin::command, note);
    step.place_said = !resolve_place_name(near).empty();
    if (!step.place_said) keep_off_where_it_goes(step, type);
    for (auto& candidate : candidates) {
      if (same_name(candidate.location, step.info.location) &&
          (candidate.object.empty() || frame.object.empty() || same_name(candidate.object, frame.object))) {
        continue;  // the place this step tries first
      }
      step.candidates.push_back(std::move(candidate));
    }
  }

  void plan_find_object(const language::Frame& frame) {
    if (frame.quantity >= 2 || frame.quantity == language::Frame::all) return plan_find_several(frame);
    plan_object_search(frame, "find_object", frame.at);
    state_.last_searched = frame.object.empty() ? frame.category : frame.object;
    pass_the_choice_on(frame, "find_object");
  }

  // "Find two lemons in the kitchen", "find all the toys in the bedroom": look over the place and
  // count what is there; enough of them (at least one, for all) is the search done. The grabs
  // of them that follow look there.
  void plan_find_several(const language::Frame& frame) {
    const auto what = frame.object.empty() ? frame.category : frame.object;
    if (frame.at.empty()) {
      skip("find_object", "no_place", "I need to know where to look for all the " + what);
      return;
    }
    if (!go_to(frame.at, "the search covers the " + frame.at, "find_object")) return;
    TaskInfo info;
    info.type = "count";
    info.object = frame.object;
    info.category = frame.category;
    info.location = resolve_place_name(frame.at);
    tasks::set_parameter(info.parameters, "what", "objects");
    const bool all = frame.quantity == language::Frame::all;
    auto& step = push(std::move(info), StepOrigin::command,
                      all ? "every one there" : "at least " + std::to_string(frame.quantity) + " of them");
    step.needs_at_least = all ? 1 : frame.quantity;
    state_.counted_what = what;
    state_.counted_at = frame.at;
  }

  // "the heaviest drink", "a drink but not the coke": the skill itself chooses among what it sees.
  void pass_the_choice_on(const language::Frame& frame, const std::string& type) {
    for (auto& step : steps_) {
      if (step.info.type != type || step.frame != frame_) continue;
      if (!frame.pick.empty()) tasks::set_parameter(step.info.parameters, "pick", frame.pick);
      if (!frame.except.empty()) tasks::set_parameter(step.info.parameters, "except", frame.except);
    }
  }

  void plan_grab(const language::Frame& frame) {
    const auto wanted = frame.object.empty() ? frame.category : frame.object;
    if (frame.from.empty() && !state_.counted_at.empty() && same_name(state_.counted_what, wanted)) {
      // "Find two lemons in the kitchen and bring them to Axel": each is taken from where they were counted.
      language::Frame there = frame;
      there.from = state_.counted_at;
      plan_object_search(there, "grab", there.from);
    } else if (found_earlier(frame) && frame.from.empty()) {
      // "find a drink ... grasp it": take what the find found, where it found it.
      TaskInfo info;
      info.type = "grab";
      info.object = frame.object;
      info.category = frame.category;
      info.location = belief_.location;
      auto& step = push(std::move(info), StepOrigin::command, "takes what the search found");
      step.uses_found_object = true;
    } else if (frame.object.empty() && frame.category.empty()) {
      TaskInfo info;
      info.type = "grab";
      info.location = belief_.location;
      push(std::move(info), StepOrigin::command, "no object named: I take the object in front of me");
    } else {
      plan_object_search(frame, "grab", frame.from);
    }
    pass_the_choice_on(frame, "grab");
    belief_.holding = frame.object.empty() ? frame.category : frame.object;
  }

  bool found_earlier(const language::Frame& frame) const {
    auto wanted = frame.object.empty() ? frame.category : frame.object;
    return !wanted.empty() && !state_.last_searched.empty() && same_name(state_.last_searched, wanted);
  }

  void plan_place(const language::Frame& frame) {
    if (frame.on.empty()) {
      skip("place", "no_destination", "I was not told where to put " + with_article(frame.object.empty() ? frame.category : frame.object));
      return;
    }
    take_what_was_found(frame, "place");
    auto on = resolve_place_name(frame.on);
    std::string note;
    if (auto place = map_.place(on); place && place->kind == PlaceKind::room) {
      // "release it in the kitchen": on a surface of that room, where such things are kept if
      // one of them is there.
      auto surface = surface_in_room(place->name, frame.object.empty() ? frame.category : frame.object);
      if (!surface.empty()) {
        note = "in the " + place->name + ": on the " + surface;
        on = surface;
      }
    }
    if (!go_to(on, "the place needs the robot at the " + on, "place")) return;
    TaskInfo info;
    info.type = "place";
    info.object = frame.object;
    info.category = frame.category;
    info.location = on;
    push(std::move(info), StepOrigin::command, note);
    belief_.holding.clear();
  }

  // Drives to where the person should be and looks for them, unless they are the one the robot
  // is with already. Returns the description to address them by.
  PersonDescription meet(const language::PersonRef& ref, const std::string& for_task, const std::string& from) override {
    auto person = to_person_description(ref);
    if (person.me) {
      go_to("me", "the " + readable(for_task) + " is for the operator", for_task);
      return person;
    }
    if (same_name(person.at, "here") && from.empty()) {
      // "the person in front of you": no drive and no search; the robot looks where it stands.
      TaskInfo info;
      info.type = "find_person";
      info.person = person;
      push(std::move(info), for_task == "find_person" ? StepOrigin::command : StepOrigin::inserted,
           "the person in front of me");
      person_at_hand_ = person;
      return person;
    }
    std::string where = !from.empty() ? from : person.at;
    bool with_them = person_at_hand_ && same_person(*person_at_hand_, person) &&
                     (where.empty() || same_name(where, person_at_hand_->at) ||
                      (!belief_.location.empty() && same_name(where, belief_.location)) ||
                      (!belief_.room.empty() && same_name(where, belief_.room)));
    if (with_them) return *person_at_hand_;
    std::string note;
    std::string last_seen;
    if (where.empty() && !person.name.empty()) {
      if (auto seen = map_.person_place(person.name)) last_seen = *seen;
    }
    if (where.empty() && state_.moved_by_command && !same_name(belief_.location, "me") &&
        (!belief_.room.empty() || !belief_.location.empty())) {
      // "go to the living room then meet Paris": the command sent the robot where Paris is
      // expected, which beats where the map last saw them; that place is searched next. A door
      // of the home ("go to the entrance then meet Simone") stands in no room: look around it.
      where = !belief_.room.empty() ? belief_.room : belief_.location;
      note = "looking where I was sent first";
    } else if (!last_seen.empty()) {
      where = last_seen;
      note = person.name + " was last seen at the " + where;
      last_seen.clear();
    }
    if (!where.empty() && !go_to(where, "looking for " + describe_person(person) + " at the " + where, for_task)) {
      return person;
    }
    TaskInfo info;
    info.type = "find_person";
    info.person = person;
    info.person.at = where.empty() ? belief_.location : where;
    info.location = where.empty() ? (belief_.location.empty() ? belief_.room : belief_.location) : where;
    auto& step = push(std::move(info), for_task == "find_person" ? StepOrigin::command : StepOrigin::inserted,
                      note.empty() ? "the " + readable(for_task) + " needs " + describe_person(person) : note);
    auto start_room = belief_.room;
    bool looked_over_start_room = true;
    if (auto place = map_.place(step.info.location)) {
      start_room = place->room;
      // A look at a location ("last seen at the trash bin") does not see the whole room around it.
      looked_over_start_room = place->kind == PlaceKind::room;
    }
    if (!looked_over_start_room && !start_room.empty()) step.search_rooms.push_back(start_room);
    if (auto seen = last_seen.empty() ? std::nullopt : map_.place(last_seen); seen && !seen->room.empty() &&
                                                                            !same_name(seen->room, start_room)) {
      step.search_rooms.push_back(seen->room);
    }
    for (auto& room : map_.rooms_nearest_first(start_room)) {
      if (std::find_if(step.search_rooms.begin(), step.search_rooms.end(),
                       [&](const std::string& known) { return same_name(known, room); }) != step.search_rooms.end()) {
        continue;
      }
      if (same_name(room, start_room) && !start_room.empty()) continue;
      if (step.search_rooms.size() >= static_cast<std::size_t>(config_.max_search_rooms)) break;
      step.search_rooms.push_back(std::move(room));
    }
    person_at_hand_ = step.info.person;
    return step.info.person;
  }

  std::string surface_in_room(const std::string& room, const std::string& thing) const {
    for (const auto& usual : map_.usual_places(thing)) {
      auto place = map_.place(usual);
      if (place && place->kind == PlaceKind::location && same_name(place->room, room)) return place->name;
    }
    auto surfaces = map_.surfaces_in(room);
    return surfaces.empty() ? std::string{} : surfaces.front();
  }

  // "find a cup and put it on the table": what a search just found must be in the hand before it
  // can be put down or handed over, so the grab the command left out is inserted.
  void take_what_was_found(const language::Frame& frame, const std::string& for_task) {
    if (!belief_.holding.empty() || !found_earlier(frame)) return;
    TaskInfo info;
    info.type = "grab";
    info.object = frame.object;
    info.category = frame.category;
    info.location = belief_.location;
    auto& step = push(std::move(info), StepOrigin::inserted,
                      "the " + readable(for_task) + " needs the " + (frame.object.empty() ? frame.category : frame.object) +
                          " in my hand; I take what the search found");
    step.uses_found_object = true;
    belief_.holding = frame.object.empty() ? frame.category : frame.object;
  }

  void plan_deliver(const language::Frame& frame) {
    take_what_was_found(frame, "deliver");
    TaskInfo info;
    info.type = "deliver";
    info.object = frame.object;
    info.category = frame.category;
    if (frame.to_person) {
      info.person = meet(*frame.to_person, "deliver");
    } else if (!frame.to.empty()) {
      if (!go_to(frame.to, "the delivery goes to the " + frame.to, "deliver")) return;
      info.location = resolve_place_name(frame.to);
    } else if (person_at_hand_) {
      info.person = *person_at_hand_;
    } else {
      info.person = meet(operator_person(), "deliver");
    }
    push(std::move(info), StepOrigin::command, "");
    belief_.holding.clear();
  }

  // tell_info: look at the person it is about (the tell_info task finds them and learns the
  // name, pose or gesture), then tell the one it is for.
  void plan_tell_info(const language::Frame& frame) {
    if (frame.info == "location") return plan_location_answer(frame);
    if (frame.info == "presence") return plan_presence_answer(frame);
    if (frame.info == "contents") return plan_contents_answer(frame);
    if (!frame.about || frame.about->empty()) {
      skip("tell_info", "no_person", "I was not told whom to tell about");
      return;
    }
    if (frame.info.empty()) {
      skip("tell_info", "no_info", "I was not told what to tell about " + describe_person(to_person_description(*frame.about)));
      return;
    }
    auto about = to_person_description(*frame.about);
    std::string where = about.at;
    if (where.empty() && !about.name.empty()) where = map_.person_place(about.name).value_or("");
    if (!where.empty() && !go_to(where, "the person to tell about is at the " + where, "tell_info")) return;
    TaskInfo info;
    info.type = "tell_info";
    info.person = about;
    info.person.at = where;
    info.location = where.empty() ? (belief_.location.empty() ? belief_.room : belief_.location) : where;
    tasks::set_parameter(info.parameters, "info", frame.info);
    push(std::move(info), StepOrigin::command, "");
    person_at_hand_.reset();
    auto recipient = frame.to_person ? *frame.to_person : operator_person();
    report_to(recipient, "tell_info", frame.info);
  }

  // "Where is the coke?", "do you know where Jane is?": answered from what the robot knows, and
  // saying how it knows (its map, or where such things are usually kept), to the one who asked.
  void plan_location_answer(const language::Frame& frame) {
    std::string answer;
    if (frame.about_thing && !(frame.about_thing->object.empty() && frame.about_thing->category.empty())) {
      const auto& thing = *frame.about_thing;
      const std::string name = thing.object.empty() ? thing.category : thing.object;
      auto candidates = map_.object_candidates(name, thing.at);
      auto usual = map_.usual_places(name);
      if (!candidates.empty() && candidates.front().reason.find("usually") == std::string::npos) {
        const auto& seen = candidates.front();
        answer = "The " + seen.object + " is on the " + seen.location + ", as far as my map knows.";
      } else if (!usual.empty()) {
        answer = "I have not seen one, but " + name + " is usually kept on the " + usual.front() + ".";
      } else {
        // Neither seen nor usually kept anywhere the robot knows: it goes and looks.
        return search_then_tell_where(frame);
      }
    } else if (frame.about && !frame.about->empty()) {
      // People move: the robot goes and looks (where the map last saw them first), and tells
      // where it found them.
      return look_for_then_tell_where(frame);
    } else {
      skip("tell_info", "no_thing", "I was not told what to find out the place of");
      return;
    }
    TaskInfo info;
    info.type = "talk";
    info.person = meet(frame.to_person ? *frame.to_person : operator_person(), "talk");
    info.text = answer;
    push(std::move(info), StepOrigin::command, "answers where from what I know");
  }

  // "Where is the toy?" when the map has never seen one: look over the rooms, nearest first, then
  // tell where it was found.
  void search_then_tell_where(const language::Frame& frame) {
    language::Frame find;
    find.task = "find_object";
    find.object = frame.about_thing->object;
    find.category = frame.about_thing->category;
    find.at = frame.about_thing->at;
    const std::size_t first_new = steps_.size();
    plan_object_search(find, "find_object", find.at);
    for (std::size_t i = first_new; i < steps_.size(); ++i) {
      if (steps_[i].info.type == "find_object") steps_[i].observed = true;
    }
    report_to(frame.to_person ? *frame.to_person : operator_person(), "find_object", "location");
  }

  // "Where is the person wearing a blue sweater?": search for them (nearest rooms first), see
  // which room they are in, then tell whoever asked.
  void look_for_then_tell_where(const language::Frame& frame) {
    TaskInfo info;
    info.type = "tell_info";
    info.person = meet(*frame.about, "tell_info");
    info.person.at.clear();  // wherever the search found them: the robot stands with them
    tasks::set_parameter(info.parameters, "info", "location");
    push(std::move(info), StepOrigin::command, "I do not know where they are: I go and look");
    person_at_hand_.reset();
    report_to(frame.to_person ? *frame.to_person : operator_person(), "tell_info", "location");
  }

  // "Is there milk in the refrigerator?", "is Jane in the kitchen?": go and count there (a look
  // that finds none is an answer, not a failure), then tell whoever asked yes or no.
  void plan_presence_answer(const language::Frame& frame) {
    TaskInfo info;
    info.type = "count";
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
      skip("tell_info", "no_place", "I was not told where to look");
      return;
    }
    if (!go_to(place, "the question is about the " + place, "tell_info")) return;
    info.location = resolve_place_name(place);
    info.person.at = info.person.empty() ? std::string() : info.location;
    look_twice(std::move(info), "to see whether it is there");
    person_at_hand_.reset();  // the robot left whoever it was with to look
    report_to(frame.to_person ? *frame.to_person : operator_person(), "count", "presence");
  }

  // A count for an answer, and a second one of the same place whose sightings are added: one look
  // overlooks things (a robot's perception misses some in every view).
  void look_twice(TaskInfo info, const std::string& why) {
    TaskInfo again = info;
    push(std::move(info), StepOrigin::command, why);
    auto& second = push(std::move(again), StepOrigin::inserted, "a second look: one look overlooks things");
    second.second_look = true;
  }

  // "What is on the dinner table?": go and look at everything there (a count of all objects,
  // which names them), then tell whoever asked what was seen.
  void plan_contents_answer(const language::Frame& frame) {
    const std::string place = frame.about_thing ? frame.about_thing->at : frame.about ? frame.about->at : "";
    if (place.empty()) {
      skip("tell_info", "no_place", "I was not told where to look");
      return;
    }
    if (!go_to(place, "the question is about the " + place, "tell_info")) return;
    TaskInfo info;
    info.type = "count";
    info.location = resolve_place_name(place);
    tasks::set_parameter(info.parameters, "what", "objects");
    look_twice(std::move(info), "to see what is there");
    person_at_hand_.reset();  // the robot left whoever it was with to look
    report_to(frame.to_person ? *frame.to_person : operator_person(), "count", "contents");
  }

  // "Wait for me at the entrance", "wait here for two minutes": there first, then the wait
  // itself; the person is not searched for, they come.
  void report_to(const language::PersonRef& recipient, const std::string& what, const std::string& info_key) override {
    if (state_.defer_report && recipient.me) {
      // Told when the robot is back with the operator at the end; the belief stays where the
      // observation leaves the robot, so the frames in between are planned from there.
      state_.deferred_reports.push_back({frame_, recipient, what, info_key});
      return;
    }
    TaskInfo info;
    info.type = "talk";
    info.person = meet(recipient, "talk");
    tasks::set_parameter(info.parameters, "report", what);
    if (!info_key.empty()) tasks::set_parameter(info.parameters, "info", info_key);
    auto& step = push(std::move(info), StepOrigin::inserted, "tells what the " + readable(what) + " found");
    step.reports_observation = true;
  }

 private:
  std::size_t frame_;
  const MapView& map_;
  const PlanContext& context_;
  const PlannerConfig& config_;
  PlanningState& state_;
  RobotBelief& belief_;
  std::optional<PersonDescription>& person_at_hand_;
  std::vector<PlanStep> steps_;
};

// What of version 2 of the frames this planner cannot carry out faithfully yet, in words, or
// nothing. Such a command is refused up front (the robot says what it cannot do) rather than
// carried out without the part it would drop: bringing one apple for "two apples" is acting on a
// misunderstanding.
std::optional<std::string> not_carried_out_yet(const language::Frame& frame) {
  const auto what = frame.object.empty() ? frame.category : frame.object;
  if (frame.quantity == language::Frame::all && frame.task != "grab" && frame.task != "deliver" && frame.task != "place" &&
      frame.task != "find_object")
    return "I cannot yet " + readable(frame.task) + " all the " + what + " at once";
  if (!frame.pick.empty() && frame.task != "grab" && frame.task != "find_object")
    return "I cannot yet choose the " + frame.pick + " " + what + " when I " + readable(frame.task);
  if (!frame.except.empty() && frame.task != "grab" && frame.task != "find_object")
    return "I cannot yet leave out the " + frame.except + " when I " + readable(frame.task);
  if (frame.quantity >= 2 && frame.task != "grab" && frame.task != "deliver" && frame.task != "place" &&
      frame.task != "find_object") {
    return "I cannot yet " + readable(frame.task) + " " + std::to_string(frame.quantity) + " things at once";
  }
  return std::nullopt;
}

}  // namespace

// "Bring me two apples": the robot has one hand, so the grab and what puts the thing down (the
// deliver or place carrying the same quantity), with the steps between, are carried out as many
// times as asked. Returns the frames as the planner runs them, or why it cannot.
std::variant<std::vector<language::Frame>, std::string> rounds_for_quantities(const std::vector<language::Frame>& frames) {
  std::vector<language::Frame> out;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& frame = frames[i];
    if (frame.task != "grab" || frame.quantity < 2) {
      if ((frame.task == "deliver" || frame.task == "place") && frame.quantity >= 2) {
        return "I have one hand: tell me where to take each of the " + std::to_string(frame.quantity) + " first";
      }
      out.push_back(frame);
      continue;
    }
    std::size_t end = i + 1;
    while (end < frames.size() && !((frames[end].task == "deliver" || frames[end].task == "place") &&
                                    frames[end].quantity == frame.quantity)) {
      if (frames[end].task == "grab") break;
      ++end;
    }
    if (end == frames.size() || frames[end].task == "grab") {
      return "I have one hand and can carry one " + (frame.object.empty() ? frame.category : frame.object) +
             " at a time: where shall I take each of them?";
    }
    for (int round = 0; round < frame.quantity; ++round) {
      for (std::size_t k = i; k <= end; ++k) {
        auto step = frames[k];
        step.quantity = language::Frame::one;
        out.push_back(std::move(step));
      }
    }
    i = end;
  }
  return out;
}

std::vector<PlanStep> plan_frame(const language::Frame& frame, std::size_t frame_index, const MapView& map,
                                 const PlanContext& context, const PlannerConfig& config, PlanningState& state) {
  FramePlanner planner(frame_index, map, context, config, state);
  auto steps = planner.plan(frame);
  // "grasp it" refers to the latest find; any other step in between ends that reference.
  if (frame.task != "find_object" && frame.task != "grab") state.last_searched.clear();
  return steps;
}

namespace {

// The place the grab of frames[index] puts its thing: the `on` of the place, or the place a
// deliver goes to, before the next grab; empty when it is handed to a person or kept.
std::string destination_of_grab(const std::vector<language::Frame>& frames, std::size_t index) {
  for (std::size_t k = index + 1; k < frames.size(); ++k) {
    if (frames[k].task == "grab") break;
    if (frames[k].task == "place") return frames[k].on;
    if (frames[k].task == "deliver") return frames[k].to_person || same_name(frames[k].to, "me") ? "" : frames[k].to;
  }
  return {};
}

// "Bring me all the drinks from the cabinet": go there and count them (the count names each),
// and plan the round (the grab up to what puts the thing down) once per drink when the count
// has answered. Returns the steps and the index of the round's last frame, or why it cannot.
std::variant<std::pair<std::vector<PlanStep>, std::size_t>, std::string> all_of_a_kind(
    const std::vector<language::Frame>& frames, std::size_t index, const MapView& map, const PlanContext& context,
    const PlannerConfig& config, PlanningState& state) {
  const auto& grab = frames[index];
  const auto what = grab.object.empty() ? grab.category : grab.object;
  std::size_t last = index;
  for (std::size_t k = index + 1; k < frames.size(); ++k) {
    if (frames[k].task == "grab") break;
    if (frames[k].task == "deliver" || frames[k].task == "place") {
      last = k;
      break;
    }
  }
  if (last == index) return "I have one hand: tell me where to take all the " + what + " first";
  if (grab.from.empty()) return "I need to know where the " + what + " are to take all of them";
  language::Frame there;
  there.task = "navigate";
  there.to = grab.from;
  std::vector<PlanStep> steps = plan_frame(there, index, map, context, config, state);
  for (auto& step : steps) step.origin = StepOrigin::inserted;
  PlanStep count;
  count.info.type = "count";
  count.info.object = grab.object;
  count.info.category = grab.category;
  count.info.location = grab.from;
  tasks::set_parameter(count.info.parameters, "what", "objects");
  count.origin = StepOrigin::inserted;
  count.frame = index;
  count.note = "to see how many " + what + " there are";
  for (std::size_t k = index; k <= last; ++k) {
    auto one = frames[k];
    one.quantity = language::Frame::one;
    count.for_each_found.push_back(std::move(one));
    count.for_each_frame.push_back(k);
  }
  count.for_each_except = grab.except;
  steps.push_back(std::move(count));
  return std::make_pair(std::move(steps), last);
}

}  // namespace

Plan build_plan(const std::vector<language::Frame>& said, const MapView& map, const PlanContext& context,
                const PlannerConfig& config) {
  Plan plan;
  for (const auto& frame : said) {
    if (auto why = not_carried_out_yet(frame)) plan.refusals.push_back(*why);
  }
  auto rounds = rounds_for_quantities(said);
  if (const auto* why = std::get_if<std::string>(&rounds)) plan.refusals.push_back(*why);
  const auto& frames = std::holds_alternative<std::vector<language::Frame>>(rounds)
                           ? std::get<std::vector<language::Frame>>(rounds)
                           : said;
  PlanningState state;
  state.robot = context.robot;
  for (std::size_t index = 0; index < frames.size(); ++index) {
    const auto& frame = frames[index];
    plan.frames.push_back({frame.task, describe_frame(frame), frame.otherwise, frame.condition});
    if (frame.task == "grab" && frame.quantity == language::Frame::all) {
      auto round = all_of_a_kind(frames, index, map, context, config, state);
      if (const auto* why = std::get_if<std::string>(&round)) {
        plan.refusals.push_back(*why);
        continue;
      }
      auto& [steps, last] = std::get<std::pair<std::vector<PlanStep>, std::size_t>>(round);
      for (auto& step : steps) {
        step.id = static_cast<int>(plan.steps.size());
        plan.steps.push_back(std::move(step));
      }
      // The frames of the round are planned when the count has said how many there are.
      for (std::size_t k = index + 1; k <= last; ++k) {
        plan.frames.push_back({frames[k].task, describe_frame(frames[k]), frames[k].otherwise, frames[k].condition});
      }
      index = last;
      continue;
    }
    state.taking_to = frame.task == "grab" && frame.from.empty() ? destination_of_grab(frames, index) : "";
    // The indexes of reports_at_end are the frames as given: not when quantities made rounds.
    state.defer_report = frames.size() == said.size() &&
                         std::find(context.reports_at_end.begin(), context.reports_at_end.end(), index) !=
                             context.reports_at_end.end();
    auto steps = plan_frame(frame, index, map, context, config, state);
    state.taking_to.clear();
    state.defer_report = false;
    for (auto& step : steps) {
      step.id = static_cast<int>(plan.steps.size());
      plan.steps.push_back(std::move(step));
    }
  }
  for (const auto& report : state.deferred_reports) {
    // Each report drives to the operator itself: the one before it is dropped when its frame
    // failed, and the robot must not talk to whoever stands near it instead.
    state.robot.location.clear();
    FramePlanner planner(report.frame, map, context, config, state);
    for (auto& step : planner.deferred_report(report)) {
      step.id = static_cast<int>(plan.steps.size());
      plan.steps.push_back(std::move(step));
    }
  }
  // The planner refuses up front what the skill side cannot do at all (thesis 3.2.8: the set of
  // tasks grows; a robot need not serve them all).
  if (!context.served_types.empty()) {
    std::set<std::string> missing;
    auto check = [&](const std::string& type) {
      if (std::find(context.served_types.begin(), context.served_types.end(), type) == context.served_types.end()) {
        missing.insert(type);
      }
    };
    for (const auto& step : plan.steps) {
      if (step.skip_reason.empty()) check(step.info.type);
    }
    for (const auto& type : missing) {
      plan.refusals.push_back("this robot cannot " + readable(type) + ": no skill serves the task type '" + type + "'");
    }
  }
  return plan;
}

}  // namespace errand::planner
