#pragma once
// A plan: the frames of a command verified and completed against the robot's map and knowledge
// (thesis 3.2.7) into task requests, with navigation inserted where a task needs the robot
// somewhere, candidates for categories, and what to do when a step fails.

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/tasks/messages.hpp"

namespace errand::planner {

// Where the robot's hands and wheels are believed to be, before a plan or a step.
struct RobotBelief {
  std::string room;      // the room it stands in; empty when unknown
  std::string location;  // the location it last drove to and has not left; empty when none
  std::string holding;   // the object in its hand; empty when the hand is empty
  std::vector<std::string> opened_doors;  // doors seen opened in this run, whatever the map says
};

// Why a step is in the plan.
enum class StepOrigin {
  command,     // one of the person's frames
  inserted,    // navigation or a person search the planner added (thesis: "completed")
  recovery,    // added while running, to recover from a failure
  alternative  // from a frame's `otherwise`
};

[[nodiscard]] const char* to_string(StepOrigin origin);

struct PlanStep {
  int id = -1;  // unique within one run: plan steps 0..n-1, steps added while running after them
  tasks::TaskInfo info;
  StepOrigin origin = StepOrigin::command;
  std::size_t frame = 0;  // index of the command frame it serves
  std::string note;       // why it is there or why it was changed, for a person
  // Skipped before it runs (e.g. talk without text): the reason code and sentence.
  std::string skip_reason;
  std::string skip_message;
  // Other objects to try when this grab/find_object finds nothing (thesis: the next candidate).
  std::vector<ObjectCandidate> candidates;
  // No place was said for this grab/find_object: when every candidate fails, the planner may
  // look further (max_search_places). `tried_places`: where it already looked.
  bool place_said = false;
  bool looked_further = false;
  std::vector<std::string> tried_places;
  std::string not_from;  // a grab never takes from here: where the thing is to be put
  // "Find two lemons in the kitchen": this count succeeds only when it counts at least this many
  // (1 for "all the toys"); 0: any count will do.
  int needs_at_least = 0;
  // Its results are what a later report tells ("where is the toy?": where this search found it).
  bool observed = false;
  // Planned from a frame's `otherwise` (kept by the recovery steps made from it): it tests no
  // condition, even though it serves the condition's frame.
  bool in_alternative = false;
  // A second count of the same place: what it sees is added to the first one's (one look
  // overlooks things; "what is on the table?" must name them all).
  bool second_look = false;
  // Rooms to search next when this find_person finds nobody, nearest first.
  std::vector<std::string> search_rooms;
  // The step takes the object and place an earlier find_object found ("grab it").
  bool uses_found_object = false;
  // The step says what the latest observation found (count, describe, tell_info): its text is
  // made at run time from that step's results.
  bool reports_observation = false;
  // Attempts already spent on this step before it was re-queued (e.g. after driving closer), so
  // that recovery never loops.
  int prior_attempts = 0;
  // "Bring me all the drinks from the cabinet": this step (a count) finds how many there are,
  // and these frames are then planned once per thing it counted, as that thing, each for the
  // frame of the same position in `for_each_frame` ("but not the seaweed": `for_each_except`).
  std::vector<language::Frame> for_each_found;
  std::vector<std::size_t> for_each_frame;
  std::string for_each_except;
};

// What a frame was asked to do, kept for the report.
struct FrameSummary {
  std::string task;
  std::string said;  // the frame in words: "grab a plate from the tv stand"
  std::vector<language::Frame> otherwise;
  // It tests something ("if you find a coke ..."): when it fails, the rest of the command is
  // not done, and `otherwise` is done instead, if given.
  bool condition = false;
};

struct Plan {
  std::vector<PlanStep> steps;
  std::vector<FrameSummary> frames;
  // Problems found while verifying that make the whole plan impossible (missing task types).
  std::vector<std::string> refusals;
  [[nodiscard]] bool refused() const { return !refusals.empty(); }
};

// What the planner knows when it plans: the robot, where the operator ("me") is, and which task
// types the skill side serves (empty: not known, nothing is refused).
struct PlanContext {
  RobotBelief robot;
  std::string operator_place;  // a room or location name where the operator waits
  std::vector<tasks::TaskType> served_types;
  // Frames (by index) whose report to the operator waits until the end of the plan: an
  // interleaved GPSR schedule counts in the laundry, does another command's steps, and tells
  // the count when it comes back to the operator anyway (interleave.hpp).
  std::vector<std::size_t> reports_at_end;
};

// Verifies and completes frames into a plan. Never throws on bad frames: a frame that cannot be
// planned becomes a skipped step whose reason says why.
[[nodiscard]] Plan build_plan(const std::vector<language::Frame>& frames, const MapView& map,
                              const PlanContext& context, const PlannerConfig& config = {});

// What planning one frame after another keeps track of.
struct PlanningState {
  RobotBelief robot;
  std::optional<tasks::PersonDescription> person_at_hand;  // the person the robot is with
  std::string last_searched;  // what the latest find_object looked for ("grasp it" takes it)
  bool moved_by_command = false;  // a navigate frame chose where the robot stands
  // Where the thing the grab being planned takes is to be put ("put the cup in the dishwasher"):
  // a cup already in the dishwasher is not the one meant, nor one the robot just put there.
  std::string taking_to;
  // Where "find two lemons in the kitchen" counted them: the grabs of them that follow look there.
  std::string counted_what;
  std::string counted_at;
  // While build_plan plans a frame of PlanContext::reports_at_end: its report to the operator
  // is noted here instead of planned, and planned after the last frame.
  bool defer_report = false;
  struct DeferredReport {
    std::size_t frame = 0;
    language::PersonRef recipient;
    std::string what, info_key;
  };
  std::vector<DeferredReport> deferred_reports;
};

// "Bring me two apples": the frames as the planner runs them, a grab round per thing (one
// hand), or why it cannot.
[[nodiscard]] std::variant<std::vector<language::Frame>, std::string> rounds_for_quantities(
    const std::vector<language::Frame>& frames);

// The steps for one frame given what the robot is believed to be doing; used by build_plan and
// while running (alternatives). `state` is updated to after the steps.
[[nodiscard]] std::vector<PlanStep> plan_frame(const language::Frame& frame, std::size_t frame_index,
                                               const MapView& map, const PlanContext& context,
                                               const PlannerConfig& config, PlanningState& state);

// The frame in words, for plans and reports ("bring the plate to Robin in the bedroom").
[[nodiscard]] std::string describe_frame(const language::Frame& frame);
// A step in words ("grab the plate from the tv stand").
[[nodiscard]] std::string describe_step(const tasks::TaskInfo& info);
[[nodiscard]] tasks::PersonDescription to_person_description(const language::PersonRef& person);
// The operator ("me").
[[nodiscard]] language::PersonRef operator_person();
[[nodiscard]] std::string describe_person(const tasks::PersonDescription& person);
// True when two descriptions name the same person: they say at least one identifying thing
// alike (name, gesture, pose or garment) and nothing differently (where to look is not
// identifying).
[[nodiscard]] bool same_person(const tasks::PersonDescription& a, const tasks::PersonDescription& b);

}  // namespace errand::planner
