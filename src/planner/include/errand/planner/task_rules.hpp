#pragma once
// What the planner knows of one task type, kept beside that type rather than in branches of the
// planner (in the spirit of Nav2's nav2_core plugin interfaces): how a frame of the type is
// verified and completed into steps, how a frame and a step of it are worded, and what its success changes in
// the robot's belief. A type without rules is passed on to the skills as it was said.
//
// The rules of each type live in src/planner/rules/<type>.cpp and are listed once in
// task_rules.cpp. Types move behind this interface one at a time; see docs/adding-a-task.md.

#include <optional>
#include <string>
#include <string_view>

#include "errand/language/frame.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/planner/plan.hpp"
#include "errand/tasks/messages.hpp"

namespace errand::planner {

// What a type's rules may use while planning one frame: the map, the belief before the frame,
// and the planner's own ways to add a step, drive somewhere, or refuse.
class FramePlanning {
 public:
  virtual ~FramePlanning() = default;
  [[nodiscard]] virtual const MapView& map() const = 0;
  [[nodiscard]] virtual const PlannerConfig& config() const = 0;
  [[nodiscard]] virtual RobotBelief& belief() = 0;
  // The person the robot is with ("wait for Jane": Jane, for the frames after), if any.
  [[nodiscard]] virtual const std::optional<tasks::PersonDescription>& person_at_hand() const = 0;
  virtual void set_person_at_hand(std::optional<tasks::PersonDescription> person) = 0;
  // Brings the robot to a person first: the drive and the search (room by room) the planner
  // inserts; "me" is the operator. Returns the person as the step should name them.
  // `from`: where the task starts ("guide Jane from the sofa"): she is looked for there first.
  virtual tasks::PersonDescription meet(const language::PersonRef& person, const std::string& for_task,
                                        const std::string& from) = 0;
  // The robot's belief after it has driven (or been led) to `place`.
  virtual void arrive(const PlaceInfo& place) = 0;

  // Whom a frame's task is with: the person it names (met first, looked for from `from`), else
  // the one the robot is already with; nothing when neither.
  std::optional<tasks::PersonDescription> person_of(const language::Frame& frame, const std::string& from) {
    if (frame.person && !frame.person->empty()) return meet(*frame.person, frame.task, from);
    return person_at_hand();
  }
  // Then tells `recipient` what the latest observation of type `what` found (count, describe,
  // tell_info; `info_key`: which of tell_info's answers).
  virtual void report_to(const language::PersonRef& recipient, const std::string& what, const std::string& info_key) = 0;
  // Adds a navigate step unless the robot is believed to be there already; false (with a
  // refusal added) when the map has no such place.
  virtual bool go_to(const std::string& place, const std::string& why, const std::string& task) = 0;
  // Adds the frame's own step.
  virtual PlanStep& add_step(tasks::TaskInfo info) = 0;
  // The frame cannot be done as said: a skipped step with the reason code and a sentence.
  virtual void refuse(const std::string& task, std::string reason, std::string message) = 0;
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
};

// The rules of a type, or null when the planner passes the type on as said.
[[nodiscard]] const TaskRules* rules_for(std::string_view type);

}  // namespace errand::planner
