#pragma once
// What the planner knows of one task type, kept beside that type rather than in branches of the
// planner (in the spirit of Nav2's nav2_core plugin interfaces): how a frame of the type is
// verified and completed into steps, how a frame and a step of it are worded, what its success
// changes in the robot's belief, and which of version 2's additions ("two apples", "the
// heaviest") it carries out. A type without rules is passed on to the skills as it was said.
//
// The rules of each type live in src/planner/rules/, one file per type or family of types
// (<type>.cpp; object_search.cpp for find_object, observation.cpp for count and describe, ...),
// and are listed once in task_rules.cpp. What one type inserts for another (the drive before a grab, the search for a
// person, the report of a count) is planned by the inserted type's own file: the FramePlanning
// member that inserts it is defined there (see each member's comment). docs/adding-a-task.md.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/planner/plan.hpp"
#include "errand/tasks/messages.hpp"

namespace errand::planner {

struct TaskRules;

// What the operator's STOP or CONTINUE does to a running command (TaskPlanner::interrupt).
enum class Interrupt {
  stop,          // abort the whole sequence
  continue_task  // end the running task (e.g. following) and go on with the next
};

// Planning one frame: the map, the belief before the frame and what planning the frames before
// it noted (PlanningState), the steps added so far, and the planner's ways to add a step, drive
// somewhere, meet a person, look for a thing, report, or refuse.
class FramePlanning {
 public:
  FramePlanning(std::size_t frame_index, const MapView& map, const PlanContext& context, const PlannerConfig& config,
                PlanningState& state);

  // The steps of the frame (plan_builder.cpp): by the rules of its type, else as it was said.
  std::vector<PlanStep> plan(const language::Frame& frame);
  // The steps added so far, handed over (the planning starts again with none).
  std::vector<PlanStep> take_steps() { return std::move(steps_); }

  [[nodiscard]] const MapView& map() const { return map_; }
  [[nodiscard]] const PlanContext& context() const { return context_; }
  [[nodiscard]] const PlannerConfig& config() const { return config_; }
  [[nodiscard]] PlanningState& state() { return state_; }
  [[nodiscard]] RobotBelief& belief() { return state_.robot; }
  [[nodiscard]] std::size_t frame_index() const { return frame_; }
  // The steps added for this frame so far.
  [[nodiscard]] std::span<PlanStep> steps() { return steps_; }

  // The person the robot is with ("wait for Jane": Jane, for the frames after), if any.
  [[nodiscard]] const std::optional<tasks::PersonDescription>& person_at_hand() const { return state_.person_at_hand; }
  void set_person_at_hand(std::optional<tasks::PersonDescription> person) { state_.person_at_hand = std::move(person); }

  // Adds a step; `origin` says whether the person asked for it or the planner inserted it.
  PlanStep& add_step(tasks::TaskInfo info, StepOrigin origin = StepOrigin::command, std::string note = "");
  // The frame cannot be done as said: a skipped step with the reason code and a sentence.
  void refuse(const std::string& task, std::string reason, std::string message);

  // --- navigate (rules/navigate.cpp) ---
  // Adds a drive unless the robot is believed to be there already; false (with a refusal added)
  // when the map has no such place. "me" is the operator.
  bool go_to(const std::string& place, const std::string& why, const std::string& task);
  // The drive the person asked for ("go to the kitchen"), even where the robot is believed to be.
  void go_as_told(const std::string& place);
  // The robot's belief after it has driven (or been led) to `place`.
  void arrive(const PlaceInfo& place);

  // --- find_person (rules/find_person.cpp) ---
  // Brings the robot to a person first: the drive and the search (room by room) the planner
  // inserts; "me" is the operator. Returns the person as the step should name them.
  // `from`: where the task starts ("guide Jane from the sofa"): she is looked for there first.
  tasks::PersonDescription meet(const language::PersonRef& person, const std::string& for_task, const std::string& from = "");
  // Whom a frame's task is with: the person it names (met first, looked for from `from`), else
  // the one the robot is already with; nothing when neither.
  std::optional<tasks::PersonDescription> person_of(const language::Frame& frame, const std::string& from);

  // --- find_object and grab (rules/object_search.cpp) ---
  enum class Search { to_find, to_take };
  // The search for the frame's thing near `near` (a room: looked over whole; a place; or the
  // likely places): the drive there, then the step that looks (to_find) or takes (to_take) with
  // the other candidates kept for recovery. False when refused (a refusal is added instead).
  bool search_for(const language::Frame& frame, Search search, const std::string& near);
  // "The heaviest drink", "a drink but not the coke": the frame's steps of `type` choose.
  void pass_the_choice_on(const language::Frame& frame, const std::string& type);
  // The latest search looked for what the frame names ("find a drink ... grasp it").
  [[nodiscard]] bool found_earlier(const language::Frame& frame) const;

  // --- grab (rules/grab.cpp) ---
  // "find a cup and put it on the table": what a search just found is taken first when the hand
  // is empty (the grab the command left out).
  void take_what_was_found(const language::Frame& frame, const std::string& for_task);

  // --- count (rules/observation.cpp) ---
  // A look that counts (and so names) the things at `location`; what the info says, else all objects.
  PlanStep& count_objects(tasks::TaskInfo info, StepOrigin origin, std::string note);
  // A count for an answer, and a second one of the same place whose sightings are added: one look
  // overlooks things (a robot's perception misses some in every view).
  void count_twice(tasks::TaskInfo info, const std::string& why);

  // --- talk (rules/talk.cpp) ---
  // Then tells `recipient` what the latest observation of type `what` found (count, describe,
  // tell_info; `info_key`: which of tell_info's answers).
  void report_to(const language::PersonRef& recipient, const std::string& what, const std::string& info_key);
  // Goes to `recipient` and says `text`.
  void say_to(const language::PersonRef& recipient, std::string text, std::string note);

 private:
  std::size_t frame_;
  const MapView& map_;
  const PlanContext& context_;
  const PlannerConfig& config_;
  PlanningState& state_;
  std::vector<PlanStep> steps_;
};

// What a step's observation is told from (TaskRules::tell): the report that tells it, what the
// observing step was asked, and what it reported.
struct Observed {
  const tasks::TaskInfo& report;
  const tasks::TaskInfo& seen;
  const std::vector<tasks::Parameter>& results;
  const MapView& map;
};

// What a step of the type looks for, for the task planner's recoveries: not found, it is looked
// once more where it was expected, then at the next candidate (an object) or in the next room (a
// person).
enum class Looks { for_nothing, for_object, for_person };

// Where the robot is believed to be after a step of the type.
enum class Moves {
  no,           // where it was
  to_location,  // at the step's location; nowhere known when it names none (navigate)
  leading,      // at the destination it led the person to, when it had one (guide)
  with_person   // at the step's location when it has one, else wherever the person led (follow)
};

// Where a thing is taken by a type that handles it.
enum class Hand {
  none,      // the type does not handle a thing
  takes,     // it ends in the hand (grab)
  puts_down  // it leaves the hand (place, deliver)
};

struct TaskRules {
  std::string_view type;
  // The steps for one frame of the type.
  void (*plan)(const language::Frame& frame, FramePlanning& planning) = nullptr;
  // A frame of the type in words, as the person asked it ("open the door to the kitchen").
  std::string (*describe_frame)(const language::Frame& frame) = nullptr;
  // A step of the type in words ("open the door between kitchen and living room").
  std::string (*describe)(const tasks::TaskInfo& info) = nullptr;
  // What the step's success tells the robot about the world.
  void (*succeeded)(const tasks::TaskInfo& info, const tasks::TaskStatus& status, RobotBelief& belief) = nullptr;

  // What the type does with the thing the robot carries.
  Hand hand = Hand::none;
  // For a type that puts the thing down: where, in the frame (the place of "put it on the
  // table"); empty when it is handed to a person. A grab before it leaves alone what is there.
  std::string (*puts_at)(const language::Frame& frame) = nullptr;
  // Which of version 2's additions the type carries out; the others are refused up front.
  bool carries_quantities = false;  // "two apples", "all the drinks"
  bool chooses = false;             // "the heaviest drink", "a drink but not the coke"
  // A frame of the type keeps "it" referring to the latest search ("find a cup ... grasp it").
  bool keeps_reference = false;
  // Whether the frame's planning ends with a report to the operator ("tell me how many drinks
  // there are"): an interleaved schedule may keep that report until the robot is back.
  bool (*tells_the_operator)(const language::Frame& frame) = nullptr;

  // --- while the plan runs (task_planner.cpp) ---
  Looks looks_for = Looks::for_nothing;
  Moves moves = Moves::no;
  // The step only brings the robot to its location (navigate): skipped when it is there already.
  bool skipped_when_there = false;
  // The step is done with the person it names: where the search before it found them, and not
  // looked for again once searched everywhere in vain.
  bool with_person = false;
  // The person goes along (guide): left behind at a door the robot opens, they are fetched.
  bool leads_person = false;
  // The type opens doors (open_door): the step that opens this door, which the task planner
  // inserts when a closed door shuts the robot's way. A door that stayed shut when tried
  // ("unreachable") stays shut when tried again.
  tasks::TaskInfo (*opens_door)(const std::string& door) = nullptr;
  // The type is the operator's interruption of a running command (stop, continue): its name is
  // the reason code of what the interruption ends.
  std::optional<Interrupt> interrupts = std::nullopt;
  // The step's results are an observation that a report after it tells.
  bool observes = false;
  // How many things a step of the type saw, from its results (count): "find two lemons" is not
  // found while fewer are seen. Nothing when it reported no number.
  std::optional<long> (*how_many)(const std::vector<tasks::Parameter>& results) = nullptr;
  // A second look at the same place, with the first, as one observation (count: everything
  // either look saw; one look overlooks things).
  std::vector<tasks::Parameter> (*with_second_look)(const std::vector<tasks::Parameter>& first,
                                                    const std::vector<tasks::Parameter>& second) = nullptr;
  // The type as an -ing word, for messages ("I went to the table without putting anything").
  const char* doing = nullptr;
  // The observation of a step of the type in a sentence, for the report that tells it.
  std::string (*tell)(const Observed& observed) = nullptr;
};

// Steps the task planner inserts while it runs, each made in the file of its type.
namespace inserted {
tasks::TaskInfo drive_to(const std::string& place);                             // rules/navigate.cpp
tasks::TaskInfo put_on(const std::string& object, const std::string& place);    // rules/place.cpp
}  // namespace inserted

// The rules of a type, or null when the planner passes the type on as said.
[[nodiscard]] const TaskRules* rules_for(std::string_view type);
// The rules of a type; for a type without rules, rules with none of the properties (no plan, no
// hand, nothing declared), so that a question about a property needs no null check.
[[nodiscard]] const TaskRules& rules_of(std::string_view type);
// The rules of every type that has them.
[[nodiscard]] std::span<const TaskRules> all_rules();

}  // namespace errand::planner
