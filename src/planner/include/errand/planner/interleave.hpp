#pragma once
// Interleaving several commands given at once (the GPSR test's "consecutively"): one schedule
// for all of them, a scheduling step before the plan is built. It keeps each command's own order
// and what depends on what (an object is held from its grab until its delivery; a person the
// robot found stays with the steps about "them"), the robot has one hand, and while it carries an
// object for one command it may do another command's steps that need no hand on the way. A
// command that ends telling the operator what it saw may tell it when the robot is back with
// the operator at the end, after the other commands' steps (Schedule::reports_at_end). It
// chooses an interleaved order only when, on the planner's map, it saves travel against doing the
// commands one after another; otherwise the schedule is the commands in the order given.
//
//   auto schedule = interleave(commands, map, "living room");
//   auto frames = scheduled_frames(schedule, commands);  // one frame list for TaskPlanner::start

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/planner/map_view.hpp"

namespace errand::planner {

// How far apart two places are (rooms or locations by name, "me" for the operator), in any unit;
// nullopt when it does not know.
using PlaceDistance = std::function<std::optional<double>(const std::string& from, const std::string& to)>;

struct InterleaveOptions {
  // Travel between places; without it, the rank of rooms on the map (nearest first) stands in.
  PlaceDistance distance;
  // Orders are searched exhaustively up to this many movable blocks in all (three GPSR commands
  // have at most 6); beyond it the commands run in the order given.
  std::size_t max_blocks = 12;
  // Take the shortest interleaved order when it travels less than the commands one after
  // another, even when a reordering without interleaving would travel a little less.
  bool prefer_interleaving = true;
};

struct ScheduledFrame {
  std::size_t command = 0;  // index into the commands given
  std::size_t frame = 0;    // index into that command's frames
};

struct Schedule {
  std::vector<ScheduledFrame> order;
  bool interleaved = false;   // the order mixes commands (it is not their plain concatenation)
  double estimated_cost = 0;  // travel of the order: options.distance's unit, else room ranks
  double one_after_another_cost = 0;
  std::string why;  // why it interleaved or not, for the report and the studio
  // Indexes into `order` of frames whose report to the operator ("tell me how many people are in
  // the laundry") waits until the robot is back with the operator at the end: for
  // PlanContext::reports_at_end (and SimulationRequest::reports_at_end).
  std::vector<std::size_t> reports_at_end;
};

// Builds the schedule; `operator_room` is where "me" is and where the robot returns at the end.
[[nodiscard]] Schedule interleave(const std::vector<std::vector<language::Frame>>& commands,
                                  const MapView& map, const std::string& operator_room,
                                  const InterleaveOptions& options = {});

// Several commands given at once, ready for TaskPlanner::start: their frames in the schedule's
// order, the reports that wait until the end (for PlanContext::reports_at_end) and the order in
// words. `errand planner` over DDS and the GPSR test run several commands this way.
struct CommandsAtOnce {
  Schedule schedule;
  std::vector<language::Frame> frames;
  std::vector<std::size_t> reports_at_end;
  std::string order;  // describe_order's
};
[[nodiscard]] CommandsAtOnce schedule_commands(const std::vector<std::vector<language::Frame>>& commands,
                                               const MapView& map, const std::string& operator_room,
                                               const InterleaveOptions& options = {});

// The frames of all commands in the schedule's order.
[[nodiscard]] std::vector<language::Frame> scheduled_frames(
    const Schedule& schedule, const std::vector<std::vector<language::Frame>>& commands);

// "1.1 grab (command 1), 2.1 find_person (command 2), 1.2 deliver (command 1)": the order as the
// report and the studio show it.
[[nodiscard]] std::string describe_order(const Schedule& schedule,
                                         const std::vector<std::vector<language::Frame>>& commands);

}  // namespace errand::planner
