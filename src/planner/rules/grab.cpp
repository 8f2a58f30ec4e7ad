// The planner's rules for grab: "take the cup from the table". The thing is looked for where it
// was said to be, where "find two lemons" counted it, where the latest search found it ("find a
// drink ... grasp it"), else where it is likely (the object search of object_search.cpp). The
// grab a command leaves out ("find a cup and put it on the table") is inserted here too
// (FramePlanning::take_what_was_found).
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {

constexpr const char* type = "grab";


}  // namespace

void FramePlanning::take_what_was_found(const language::Frame& frame, const std::string& for_task) {
  if (!belief().holding.empty() || !found_earlier(frame)) return;
  tasks::TaskInfo info;
  info.type = type;
  info.object = frame.object;
  info.category = frame.category;
  info.location = belief().location;
  auto& step = add_step(std::move(info), StepOrigin::inserted,
                        "the " + readable(for_task) + " needs the " + named_thing(frame) +
                            " in my hand; I take what the search found");
  step.uses_found_object = true;
  belief().holding = named_thing(frame);
}

namespace rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) {
  const auto wanted = named_thing(frame);
  auto& state = planning.state();
  auto& belief = planning.belief();
  if (frame.from.empty() && !state.counted_at.empty() && same_name(state.counted_what, wanted)) {
    // "Find two lemons in the kitchen and bring them to Axel": each is taken from where they were counted.
    language::Frame there = frame;
    there.from = state.counted_at;
    planning.search_for(there, FramePlanning::Search::to_take, there.from);
  } else if (planning.found_earlier(frame) && frame.from.empty()) {
    // "find a drink ... grasp it": take what the find found, where it found it.
    tasks::TaskInfo info;
    info.type = type;
    info.object = frame.object;
    info.category = frame.category;
    info.location = belief.location;
    planning.add_step(std::move(info), StepOrigin::command, "takes what the search found").uses_found_object =
        true;
  } else if (frame.object.empty() && frame.category.empty()) {
    tasks::TaskInfo info;
    info.type = type;
    info.location = belief.location;
    planning.add_step(std::move(info), StepOrigin::command,
                      "no object named: I take the object in front of me");
  } else {
    planning.search_for(frame, FramePlanning::Search::to_take, frame.from);
  }
  planning.pass_the_choice_on(frame, type);
  belief.holding = wanted;
}

std::string describe_frame(const language::Frame& frame) {
  return "take " + thing_of(frame.object, frame.category) + place_phrase("from", frame.from);
}

std::string describe(const tasks::TaskInfo& info) {
  return "take " + thing_of(info.object, info.category) + place_phrase("from", info.location);
}

}  // namespace

TaskRules grab_rules() {
  return {.type = type,
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe,
          .hand = Hand::takes,
          .carries_quantities = true,
          .chooses = true,
          .keeps_reference = true,
          .looks_for = Looks::for_object};
}

}  // namespace rules

}  // namespace errand::planner
