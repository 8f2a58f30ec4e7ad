// The referee's set-up for find_object and grab: the thing said (or one of its category) stands
// where the command says, or somewhere the robot must search; the check is that the robot found
// or holds that very thing. "All the drinks" and "the heaviest drink" are checked.
#include "scenario_builder.hpp"

namespace errand::referee::setup {

std::string ScenarioBuilder::set_up_object_search(const Frame& frame) {
  const bool grab = frame.task == "grab";
  std::string place = grab ? frame.from : frame.at;
  bool refers_back = grab && place.empty() && !it_.empty() && matches_it(frame);
  if (!refers_back) {
    auto id =
        ensure_object(frame.object, frame.category, place.empty() ? current_place_ : place, place.empty());
    if (id.empty())
      return "no object '" + (frame.object.empty() ? frame.category : frame.object) + "' can be put there";
    it_ = id;
    it_frame_ = frame;
  }
  if (frame.quantity >= 2 || frame.quantity == Frame::all) {
    // Where none was said: beside the first one. "All the drinks": at least two of them.
    std::string where = place.empty() ? current_place_ : place;
    if (where.empty())
      if (const auto* first = truth().object(it_)) where = truth().name_of(first->placement.location);
    auto missing = ensure_more(frame, where, frame.quantity == Frame::all ? 2 : frame.quantity);
    if (!missing.empty()) return missing;
    if (frame.quantity == Frame::all) close_place(place_id(where));  // nothing more is put there
  }
  if (auto problem = make_the_choice_matter(frame, place.empty() ? current_place_ : place); !problem.empty())
    return problem;
  if (frame.quantity == Frame::all) {
    // Every one that stands there (but the one left out) must be taken, and then put down.
    int there = 0;
    for (const auto& object : truth().semantic().objects) {
      if (object_matches(object, frame.object, frame.category) && at_place(object, place) &&
          !(!frame.except.empty() && same_name(object.name, frame.except)))
        ++there;
    }
    it_frame_.quantity = there;
  }
  auto& check = add_check(grab ? CheckKind::object_taken : CheckKind::object_found, frame,
                          wanted(frame) + (place.empty() ? std::string() : " from the " + place));
  set_object(check, frame);
  check.count = std::max(1, frame.quantity == Frame::all ? it_frame_.quantity : frame.quantity);
  check.pick = frame.pick;
  check.except = frame.except;
  check.place_id = place_id(place);
  if (grab) {
    holding_ = it_;
    holding_frame_ = it_frame_;
  }
  if (const auto* object = truth().object(it_)) current_place_ = truth().name_of(object->placement.location);
  return {};
}

namespace {

// "If you find a coke in the kitchen": looked for where the find looks; "if you can take a coke
// from the fridge": where the grab takes from.
std::string looked_for_at(const Frame& frame) { return frame.at; }
std::string taken_from(const Frame& frame) { return frame.from; }

}  // namespace

SetUpRules find_object_set_up() {
  return {.type = "find_object",
          .set_up = &ScenarioBuilder::set_up_object_search,
          .checks_quantities = true,
          .checks_choice = true,
          .thing_looked_for_at = looked_for_at,
          .evidence = object_reported,
          .looks = true};
}
SetUpRules grab_set_up() {
  return {.type = "grab",
          .set_up = &ScenarioBuilder::set_up_object_search,
          .checks_quantities = true,
          .checks_choice = true,
          .thing_looked_for_at = taken_from,
          .undone = Undone::thing_handled,
          .takes = true,
          .evidence = object_reported | object_taken};
}

}  // namespace errand::referee::setup
