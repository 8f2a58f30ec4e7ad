// The planner's rules for find_object, and the object search it shares with grab: where to look
// for a thing (a room said: all of it, its likely surfaces first; a place said; else where such
// things were seen or are usually kept), the drive there, and the candidates kept for recovery.
// "Find two lemons in the kitchen" counts them there; "the heaviest drink" is chosen by the skill.
#include <algorithm>
#include <iterator>

#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {

constexpr const char* find_type = "find_object";
constexpr const char* take_type = "grab";


std::vector<ObjectCandidate> candidates_for(const FramePlanning& planning, const language::Frame& frame,
                                            const std::string& near) {
  const auto& wanted = named_thing(frame);
  if (wanted.empty()) return {};
  auto candidates = planning.map().object_candidates(wanted, near);
  if (candidates.size() > static_cast<std::size_t>(planning.config().max_candidates)) {
    candidates.resize(static_cast<std::size_t>(planning.config().max_candidates));
  }
  return candidates;
}

// The surfaces of a room to look at one by one, the likely ones first.
std::vector<ObjectCandidate> surfaces_to_search(const MapView& map, const language::Frame& frame,
                                                const std::string& room) {
  std::vector<ObjectCandidate> surfaces;
  const auto& wanted = named_thing(frame);
  auto usual = wanted.empty() ? std::vector<std::string>{} : map.usual_places(wanted);
  auto in_room = map.surfaces_in(room);
  auto likely = [&](const std::string& surface) {
    return std::any_of(usual.begin(), usual.end(),
                       [&](const std::string& place) { return same_name(place, surface); });
  };
  std::stable_partition(in_room.begin(), in_room.end(), likely);
  for (auto& surface : in_room) {
    std::string reason = likely(surface) ? "such things are usually kept there"
                                         : "looking over the " + room + " place by place";
    surfaces.push_back({"", std::move(surface), std::move(reason)});
  }
  return surfaces;
}

// A grab (and the search for it) leaves alone what already stands where the thing is to go:
// "put the cup in the dishwasher" means a cup that is not in it, nor the one just put there.
void keep_off_where_it_goes(PlanStep& step, FramePlanning::Search search, const PlanningState& state) {
  if (search != FramePlanning::Search::to_take || state.taking_to.empty()) return;
  step.not_from = state.taking_to;
  tasks::set_parameter(step.info.parameters, "not_at", state.taking_to);
}

// Looks over a whole room (the robot is there); to take, then takes what the search found where
// it was seen. `candidates` are the places to try when the room holds none.
bool search_room(FramePlanning& planning, const language::Frame& frame, FramePlanning::Search search,
                      const std::string& room, std::vector<ObjectCandidate> candidates,
                      bool place_said = true) {
  const bool to_take = search == FramePlanning::Search::to_take;
  tasks::TaskInfo info;
  info.type = find_type;
  info.object = frame.object;
  info.category = frame.category;
  info.location = room;
  auto& step = planning.add_step(std::move(info), to_take ? StepOrigin::inserted : StepOrigin::command,
                                 "looking over the whole " + room);
  step.place_said = place_said;  // the room said, or where the command sent the robot
  keep_off_where_it_goes(step, search, planning.state());
  // A look from the middle of a room does not see every surface: the room's surfaces come next,
  // where such things are usually kept first, then the places outside it.
  step.candidates = surfaces_to_search(planning.map(), frame, room);
  step.candidates.insert(step.candidates.end(), std::make_move_iterator(candidates.begin()),
                         std::make_move_iterator(candidates.end()));
  if (!to_take) return true;
  tasks::TaskInfo grab;
  grab.type = take_type;
  grab.object = frame.object;
  grab.category = frame.category;
  auto& taking = planning.add_step(std::move(grab), StepOrigin::command, "takes what the search found");
  taking.uses_found_object = true;
  keep_off_where_it_goes(taking, search, planning.state());
  return true;
}

}  // namespace

bool FramePlanning::search_for(const language::Frame& frame, Search search, const std::string& near) {
  const bool to_take = search == Search::to_take;
  const std::string type = to_take ? take_type : find_type;
  auto& robot = belief();
  tasks::TaskInfo info;
  info.type = type;
  info.object = frame.object;
  info.category = frame.category;
  std::string look_at = near;
  auto near_place = look_at.empty() ? std::nullopt : map().place(look_at);
  if (near_place && near_place->kind == PlaceKind::room) {
    // "in the kitchen": look over the whole room; a grab then takes it where it was seen.
    if (!go_to(look_at, "the search covers the " + look_at, type)) return false;
    return search_room(*this, frame, search, near_place->name, {});
  }
  auto candidates = candidates_for(*this, frame, near);
  if (to_take && near.empty() && !state().taking_to.empty()) {
    // "Put the cup in the dishwasher": not a cup that is in the dishwasher already.
    std::erase_if(candidates,
                  [&](const ObjectCandidate& c) { return same_name(c.location, state().taking_to); });
  }
  std::string note;
  if (look_at.empty() && (!robot.location.empty() || !robot.room.empty()) &&
      !same_name(robot.location, "me") && state().moved_by_command) {
    // "go to the shelf then find a toy": look where the command took the robot first. A
    // location is a landmark there, not a promise that the toy stands on it ("go to the coat
    // rack then find a toy"), so the search covers the room around it.
    look_at = robot.location.empty() ? robot.room : robot.location;
    note = "looking where I was sent first";
    auto here = map().place(look_at);
    // A grab takes from the surface it was sent to; a search covers the room around it.
    if (here && here->kind != PlaceKind::room && !here->room.empty() && !to_take) {
      look_at = here->room;
      here = map().place(look_at);
    }
    if (here && here->kind == PlaceKind::room) {
      if (!go_to(look_at, "", type)) return false;
      return search_room(*this, frame, search, look_at, std::move(candidates));
    }
  }
  if (!candidates.empty() && note.empty()) {
    const auto& best = candidates.front();
    if (look_at.empty()) look_at = best.location;
    if (!best.object.empty() && frame.object.empty())
      note = "most likely: the " + best.object + ", " + best.reason;
    else
      note = best.reason;
  } else if (look_at.empty() && !robot.room.empty() && !same_name(robot.location, "me")) {
    // Nowhere known: look over the room the robot is in, then further (max_search_places).
    return search_room(*this, frame, search, robot.room, {}, false);
  } else if (look_at.empty()) {
    note = "I know no place for " + with_article(named_thing(frame)) + "; I look where I am";
  }
  if (!look_at.empty() &&
      !go_to(look_at, "the " + readable(type) + " needs the robot at the " + look_at, type))
    return false;
  info.location = look_at.empty() ? (robot.location.empty() ? robot.room : robot.location) : look_at;
  auto& step = add_step(std::move(info), StepOrigin::command, note);
  step.place_said = !near.empty();
  if (!step.place_said) keep_off_where_it_goes(step, search, state());
  for (auto& candidate : candidates) {
    if (same_name(candidate.location, step.info.location) &&
        (candidate.object.empty() || frame.object.empty() || same_name(candidate.object, frame.object))) {
      continue;  // the place this step tries first
    }
    step.candidates.push_back(std::move(candidate));
  }
  return true;
}

void FramePlanning::pass_the_choice_on(const language::Frame& frame, const std::string& type) {
  for (auto& step : steps_) {
    if (step.info.type != type || step.frame != frame_) continue;
    if (!frame.pick.empty()) tasks::set_parameter(step.info.parameters, "pick", frame.pick);
    if (!frame.except.empty()) tasks::set_parameter(step.info.parameters, "except", frame.except);
  }
}

bool FramePlanning::found_earlier(const language::Frame& frame) const {
  const auto& wanted = named_thing(frame);
  return !wanted.empty() && !state_.last_searched.empty() && same_name(state_.last_searched, wanted);
}

namespace rules {

namespace {

// "Find two lemons in the kitchen", "find all the toys in the bedroom": look over the place and
// count what is there; enough of them (at least one, for all) is the search done. The grabs of
// them that follow look there.
void plan_several(const language::Frame& frame, FramePlanning& planning) {
  const auto what = named_thing(frame);
  if (frame.at.empty()) {
    planning.refuse(find_type, "no_place", "I need to know where to look for all the " + what);
    return;
  }
  if (!planning.go_to(frame.at, "the search covers the " + frame.at, find_type)) return;
  tasks::TaskInfo info;
  info.object = frame.object;
  info.category = frame.category;
  info.location = frame.at;
  const bool all = frame.quantity == language::Frame::all;
  auto& step = planning.count_objects(
      std::move(info), StepOrigin::command,
      all ? "every one there" : "at least " + std::to_string(frame.quantity) + " of them");
  step.needs_at_least = all ? 1 : frame.quantity;
  planning.state().counted_what = what;
  planning.state().counted_at = frame.at;
}

void plan(const language::Frame& frame, FramePlanning& planning) {
  if (frame.quantity >= 2 || frame.quantity == language::Frame::all) return plan_several(frame, planning);
  planning.search_for(frame, FramePlanning::Search::to_find, frame.at);
  planning.state().last_searched = named_thing(frame);
  planning.pass_the_choice_on(frame, find_type);
}

std::string describe_frame(const language::Frame& frame) {
  return "find " + thing_of(frame.object, frame.category) + place_phrase("in", frame.at);
}

std::string describe(const tasks::TaskInfo& info) {
  return "look for " + thing_of(info.object, info.category) + place_phrase("on", info.location);
}

// The answer to "where is the toy?" after a search: where it was seen.
std::string tell(const Observed& observed) {
  auto name = first_of(observed.results, {"object_name", "object", "object_id"});
  auto where = first_of(observed.results, {"location", "room"});
  if (auto place = observed.map.place(where)) where = place->name;
  if (name.empty()) name = observed.seen.object.empty() ? observed.seen.category : observed.seen.object;
  return where.empty() ? "I found the " + name + " here" : "The " + name + " is on the " + where;
}

}  // namespace

TaskRules find_object_rules() {
  return {.type = find_type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .carries_quantities = true,
          .chooses = true,
          .keeps_reference = true,
          .looks_for = Looks::for_object,
          .tell = tell};
}

}  // namespace rules

}  // namespace errand::planner
