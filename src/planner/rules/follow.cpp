// The planner's rules for follow and guide: with the person named (looked for where the task
// starts, "from the sofa", first), else the one the robot is with, else whoever stands in front of
// it ("follow me"). guide needs a destination; a follow without one goes wherever the person leads.
#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner::rules {

namespace {

void plan(const language::Frame& frame, FramePlanning& planning) {
  tasks::TaskInfo info;
  info.type = frame.task;
  if (auto with = planning.person_of(frame, frame.from)) {
    info.person = *with;
  } else {
    if (!frame.from.empty() && !planning.go_to(frame.from, "the " + frame.task + " starts at the " + frame.from, frame.task))
      return;
    info.person.me = true;  // "follow me" / the person in front of the robot
  }
  if (!frame.from.empty()) tasks::set_parameter(info.parameters, "from", frame.from);
  const auto& to = frame.to;
  if (frame.task == "guide" && to.empty()) {
    planning.refuse("guide", "no_destination", "I was not told where to take " + describe_person(info.person));
    return;
  }
  auto& belief = planning.belief();
  if (same_name(to, "me")) {
    info.location = "me";
    tasks::set_parameter(info.parameters, "to", "me");
    planning.add_step(std::move(info));
    belief.location = "me";
  } else if (!to.empty()) {
    auto place = planning.map().place(to);
    if (!place) {
      planning.refuse(frame.task, "unknown_place", "I do not know where the " + to + " is");
      return;
    }
    info.location = place->name;
    tasks::set_parameter(info.parameters, "to", place->name);
    planning.add_step(std::move(info));
    planning.arrive(*place);
  } else {
    planning.add_step(std::move(info)).note = "until told to continue or the person stops";
    belief.room.clear();  // wherever the person leads
    belief.location.clear();
  }
  if (auto with = planning.person_at_hand()) {
    with->at = belief.location.empty() ? belief.room : belief.location;
    planning.set_person_at_hand(std::move(with));
  }
}

std::string describe_frame(const language::Frame& frame) {
  return frame.task + " " + person_in_frame(frame.person) + place_phrase("from", frame.from) + place_phrase("to", frame.to);
}

std::string describe_follow(const tasks::TaskInfo& info) {
  return "follow " + describe_person(info.person) + (info.location.empty() ? std::string() : place_phrase("to", info.location));
}
std::string describe_guide(const tasks::TaskInfo& info) {
  return "guide " + describe_person(info.person) + place_phrase("to", info.location);
}

}  // namespace

TaskRules follow_rules() {
  return {.type = "follow",
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe_follow,
          .moves = Moves::with_person,
          .with_person = true};
}
TaskRules guide_rules() {
  return {.type = "guide",
          .plan = plan,
          .describe_frame = describe_frame,
          .describe = describe_guide,
          .moves = Moves::leading,
          .with_person = true,
          .leads_person = true};
}

}  // namespace errand::planner::rules
