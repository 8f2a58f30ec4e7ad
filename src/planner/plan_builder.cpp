// Verifying and completing frames into a plan (thesis 3.2.7, "Verifying the information
// received"): each frame by the rules of its type (task_rules.hpp, rules/), and what holds across
// frames by the types' declarations: quantities as rounds of one hand, "all of a kind" after a
// count, the grab that keeps off where the thing goes, reports kept for the end.

#include <algorithm>
#include <optional>
#include <set>
#include <variant>

#include "errand/common/text.hpp"
#include "errand/planner/plan.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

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

// What a type does with the thing the robot carries (TaskRules::hand).
Hand hand_of(const language::Frame& frame) { return rules_of(frame.task).hand; }

}  // namespace

FramePlanning::FramePlanning(std::size_t frame_index, const MapView& map, const PlanContext& context,
                             const PlannerConfig& config, PlanningState& state)
    : frame_(frame_index), map_(map), context_(context), config_(config), state_(state) {}

std::vector<PlanStep> FramePlanning::plan(const language::Frame& frame) {
  if (const auto& rules = rules_of(frame.task); rules.plan != nullptr) {
    rules.plan(frame, *this);
  } else {
    // An open set of task types: a type the planner has no rules for is passed on as it is.
    tasks::TaskInfo info;
    info.type = frame.task;
    info.object = frame.object;
    info.category = frame.category;
    info.location = frame.at;  // a place task ("place_tasks" in the language file) said where
    if (frame.person) info.person = to_person_description(*frame.person);
    info.text = frame.text;
    add_step(std::move(info));
  }
  return take_steps();
}

PlanStep& FramePlanning::add_step(tasks::TaskInfo info, StepOrigin origin, std::string note) {
  PlanStep step;
  step.info = std::move(info);
  step.origin = origin;
  step.frame = frame_;
  step.note = std::move(note);
  steps_.push_back(std::move(step));
  return steps_.back();
}

void FramePlanning::refuse(const std::string& type, std::string reason, std::string message) {
  tasks::TaskInfo info;
  info.type = type;
  auto& step = add_step(std::move(info));
  step.skip_reason = std::move(reason);
  step.skip_message = std::move(message);
}

namespace {

// What of version 2 of the frames this planner cannot carry out faithfully yet, in words, or
// nothing. Such a command is refused up front (the robot says what it cannot do) rather than
// carried out without the part it would drop: bringing one apple for "two apples" is acting on a
// misunderstanding.
std::optional<std::string> not_carried_out_yet(const language::Frame& frame) {
  const auto& what = named_thing(frame);
  const auto& rules = rules_of(frame.task);
  const bool quantities = rules.carries_quantities;
  const bool chooses = rules.chooses;
  if (frame.quantity == language::Frame::all && !quantities)
    return "I cannot yet " + readable(frame.task) + " all the " + what + " at once";
  if (!frame.pick.empty() && !chooses)
    return "I cannot yet choose the " + frame.pick + " " + what + " when I " + readable(frame.task);
  if (!frame.except.empty() && !chooses)
    return "I cannot yet leave out the " + frame.except + " when I " + readable(frame.task);
  if (frame.quantity >= 2 && !quantities) {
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
    if (hand_of(frame) != Hand::takes || frame.quantity < 2) {
      if (hand_of(frame) == Hand::puts_down && frame.quantity >= 2) {
        return "I have one hand: tell me where to take each of the " + std::to_string(frame.quantity) + " first";
      }
      out.push_back(frame);
      continue;
    }
    std::size_t end = i + 1;
    while (end < frames.size() &&
           !(hand_of(frames[end]) == Hand::puts_down && frames[end].quantity == frame.quantity)) {
      if (hand_of(frames[end]) == Hand::takes) break;
      ++end;
    }
    if (end == frames.size() || hand_of(frames[end]) == Hand::takes) {
      return "I have one hand and can carry one " + named_thing(frame) +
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
  FramePlanning planning(frame_index, map, context, config, state);
  auto steps = planning.plan(frame);
  // "grasp it" refers to the latest find; any other step in between ends that reference.
  if (!rules_of(frame.task).keeps_reference) state.last_searched.clear();
  return steps;
}

namespace {

// The place the grab of frames[index] puts its thing: the `on` of the place, or the place a
// deliver goes to, before the next grab; empty when it is handed to a person or kept.
std::string destination_of_grab(const std::vector<language::Frame>& frames, std::size_t index) {
  for (std::size_t k = index + 1; k < frames.size(); ++k) {
    const auto& rules = rules_of(frames[k].task);
    if (rules.hand == Hand::takes) break;
    if (rules.hand == Hand::puts_down && rules.puts_at != nullptr) return rules.puts_at(frames[k]);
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
  const auto& what = named_thing(grab);
  std::size_t last = index;
  for (std::size_t k = index + 1; k < frames.size(); ++k) {
    if (hand_of(frames[k]) == Hand::takes) break;
    if (hand_of(frames[k]) == Hand::puts_down) {
      last = k;
      break;
    }
  }
  if (last == index) return "I have one hand: tell me where to take all the " + what + " first";
  if (grab.from.empty()) return "I need to know where the " + what + " are to take all of them";
  FramePlanning planning(index, map, context, config, state);
  planning.go_as_told(grab.from);
  state.last_searched.clear();  // the drive ends the reference of "it", as a navigate frame does
  tasks::TaskInfo info;
  info.object = grab.object;
  info.category = grab.category;
  info.location = grab.from;
  auto& count = planning.count_objects(std::move(info), StepOrigin::inserted, "to see how many " + what + " there are");
  for (std::size_t k = index; k <= last; ++k) {
    auto one = frames[k];
    one.quantity = language::Frame::one;
    count.for_each_found.push_back(std::move(one));
    count.for_each_frame.push_back(k);
  }
  count.for_each_except = grab.except;
  auto steps = planning.take_steps();
  for (auto& step : steps) step.origin = StepOrigin::inserted;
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
    if (hand_of(frame) == Hand::takes && frame.quantity == language::Frame::all) {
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
    state.taking_to = hand_of(frame) == Hand::takes && frame.from.empty() ? destination_of_grab(frames, index) : "";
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
    FramePlanning planning(report.frame, map, context, config, state);
    planning.report_to(report.recipient, report.what, report.info_key);
    for (auto& step : planning.take_steps()) {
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
