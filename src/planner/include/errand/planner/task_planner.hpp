#pragma once
// The task planner (thesis 3.2.7, the TaskPlannerModule): runs a verified plan step by step
// through the transport, monitors every step with CheckTaskStatus and its own watchdog,
// recovers from failures (retry, next candidate, search elsewhere, alternatives), obeys STOP and
// CONTINUE at any moment and ends with a report. It is stepped, never threaded: call step(now)
// on the planner's clock; it never blocks.
//
//   TaskPlanner planner(endpoint, map, config);
//   planner.set_event_sink([](const PlannerEvent& e) { std::puts(to_text_line(e).c_str()); });
//   planner.start(frames, context, clock.now());
//   while (!planner.finished()) { skills.step(now); planner.step(now); }
//   planner.report().to_text();

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/planner/config.hpp"
#include "errand/planner/events.hpp"
#include "errand/planner/map_view.hpp"
#include "errand/planner/plan.hpp"
#include "errand/planner/report.hpp"
#include "errand/planner/task_rules.hpp"  // Interrupt
#include "errand/transport/transport.hpp"

namespace errand::planner {

class TaskPlanner {
 public:
  // endpoint and map must outlive the planner.
  TaskPlanner(transport::PlannerEndpoint& endpoint, const MapView& map, PlannerConfig config = {});

  void set_event_sink(EventSink sink) { sink_ = std::move(sink); }

  // Starts a command: first asks every task for its status (CheckTaskStatus with an empty type)
  // to learn where the robot is, what it holds and which types are served; once the first
  // answer arrives (or the watchdog expires) verifies and completes the frames into a plan and
  // runs it. The robot belief in `context` is what is assumed until the skill side says more.
  void start(const std::vector<language::Frame>& frames, const PlanContext& context, double now);

  // Advances the planner to `now`: reads statuses, starts, retries or stops steps.
  void step(double now);

  // STOP or CONTINUE, at any moment. The running task gets a StopTask and the planner waits for
  // it to report that it stopped (or the stop timeout) before it goes on or ends.
  void interrupt(Interrupt kind, double now);

  [[nodiscard]] bool finished() const { return phase_ == Phase::finished; }
  [[nodiscard]] bool running() const { return phase_ != Phase::idle && phase_ != Phase::finished; }
  // The plan as verified (empty until planned).
  [[nodiscard]] const Plan& plan() const { return plan_; }
  // Complete once finished(); while running, what has happened so far.
  [[nodiscard]] const Report& report() const { return report_; }
  // Every event since start, in order.
  [[nodiscard]] const std::vector<PlannerEvent>& events() const { return events_; }
  // The task types the skill side serves, as learned from announcements and statuses.
  [[nodiscard]] const std::vector<tasks::TaskType>& served_types() const { return served_types_; }
  [[nodiscard]] const RobotBelief& belief() const { return belief_; }
  // Whether events are also kept in events() (on by default; benchmarks turn it off).
  void keep_events(bool keep) { keep_events_ = keep; }

 private:
  enum class Phase { idle, discovering, running, stopping, finished };
  enum class AfterStop { abort, next, retry, fail };

  struct Running {
    PlanStep step;
    std::size_t record = 0;  // index into report_.steps
    std::uint64_t request_id = 0;
    int attempts = 0;
    double started = 0.0;     // of the current attempt
    double last_heard = 0.0;  // latest status for this request
    double next_check = 0.0;
    double last_progress = -1.0;
    std::string last_info;
    // Stall detection: the latest progress and info the skill reported, and since when.
    double seen_progress = -1.0;
    std::string seen_info;
    double last_change = 0.0;
  };

  // What a count, describe, tell_info or observed search saw, by the frame it serves: the report
  // of a frame tells its own observation, even when the report waits until the end of the run
  // (PlanContext::reports_at_end) and other frames observed in between.
  struct Observation {
    std::string type;
    tasks::TaskInfo info;
    std::vector<tasks::Parameter> results;
    bool ok = false;  // false: the observing step failed, there is nothing to tell
  };
  struct FrameState {
    bool failed = false;
    bool alternative_used = false;
    bool skipped = false;
    bool ended_by_continue = false;
    bool stopped = false;
    bool condition_false = false;  // it tested something that did not hold
    bool not_needed = false;       // after a condition that did not hold: not to be done
    std::string reason;
    std::string message;
    std::string first_failure;  // the message of the failure that led to the alternative
  };

  void emit(EventKind kind, double now, const PlanStep* step, std::string message, std::string reason = {},
            double progress = 0.0);
  void learn_types(double now);
  void make_plan(double now);
  void take_statuses(double now);
  void observe_robot(const tasks::TaskStatus& status);
  void handle_status(const tasks::TaskStatus& status, double now);
  void check_watchdogs(double now);
  void begin_next(double now);
  // Runtime verification just before a step starts: false when the step was skipped or failed.
  bool ready_to_start(PlanStep& step, double now);
  void send_start(PlanStep step, double now);
  void succeed(const tasks::TaskStatus& status, double now);
  [[nodiscard]] bool took_what_was_asked(const tasks::TaskInfo& info, const tasks::TaskStatus& status) const;
  void put_back_wrong_object(const tasks::TaskStatus& status, double now);
  void fail_attempt(const std::string& reason, const std::string& message, double now);
  void fail_step(const std::string& reason, const std::string& message, double now);
  bool try_next_candidate(double now);
  // Every candidate failed and no place was said: the surfaces of the nearest rooms become the
  // step's candidates (once per step). False when there is nowhere more to look.
  bool look_further(PlanStep& step);
  // The room where the latest thing of what this step looks for was found in this run, if any.
  [[nodiscard]] std::optional<std::string> room_where_found(const PlanStep& step) const;
  // Rooms where things were found in this run, by what was looked for ("cup", "drink"): "both
  // cups" are often side by side, so the search for the second looks there first.
  std::vector<std::pair<std::string, std::string>> found_in_rooms_;
  bool try_search_elsewhere(double now);
  // After a count that stands for "all the ...": the round once per thing it counted.
  void plan_for_each_found(const PlanStep& count, const tasks::TaskStatus& status, double now);
  // What plan_frame needs to plan more steps while running: the robot as believed now.
  [[nodiscard]] std::pair<PlanningState, PlanContext> planning_from_here() const;
  // Is the step the test of a condition ("if you find a coke ...")? Its alternative's steps are not.
  [[nodiscard]] bool tests_condition(const PlanStep& step) const;
  // A closed door shut the way (the skill named it in result "door"): drive to it, open it,
  // then try the step again. False when the robot serves no open_door, the door already stayed
  // shut once, or the retries are spent.
  bool open_door_in_the_way(const std::string& door, const std::string& message, double now);
  // The step `info` (made by its type's file, task_rules.hpp's inserted::) added to recover the
  // running step, for its frame.
  PlanStep recovery_step(tasks::TaskInfo info, std::string note);
  void start_alternative(std::size_t frame, double now);
  void drop_rest_of_frame(std::size_t frame);
  void request_stop(AfterStop after, std::string reason, std::string message, double now);
  void finish_stop(double now);
  void finish(double now);
  std::size_t add_record(const PlanStep& step, double now);
  void close_record(std::size_t record, Outcome outcome, std::string reason, std::string message, double now);
  [[nodiscard]] std::string observation_text(const PlanStep& step, const Observation& seen) const;
  [[nodiscard]] int next_id() { return next_step_id_++; }

  transport::PlannerEndpoint& endpoint_;
  const MapView& map_;
  PlannerConfig config_;
  EventSink sink_;
  bool keep_events_ = true;

  Phase phase_ = Phase::idle;
  std::vector<language::Frame> frames_;
  PlanContext context_;
  Plan plan_;
  Report report_;
  std::vector<PlannerEvent> events_;
  std::vector<tasks::TaskType> served_types_;
  std::vector<tasks::TaskDeclaration> served_tasks_;  // with their declared parameters
  double discovery_deadline_ = 0.0;
  bool heard_anything_ = false;

  std::deque<PlanStep> agenda_;
  std::optional<Running> current_;
  std::vector<FrameState> frame_states_;
  std::uint64_t next_request_id_ = 1;
  int next_step_id_ = 0;

  // Stopping: which request, what to do after, until when to wait.
  AfterStop after_stop_ = AfterStop::abort;
  std::uint64_t stopping_request_ = 0;
  tasks::TaskType stopping_type_;
  double stop_deadline_ = 0.0;
  std::string stop_reason_;
  std::string stop_message_;
  bool stop_requested_by_user_ = false;

  // What the robot reports about itself, and what earlier steps found.
  RobotBelief belief_;
  bool pose_known_ = false;
  double robot_x_ = 0.0;
  double robot_y_ = 0.0;
  std::string found_object_;  // id (or name) of what the latest find_object found
  std::string found_name_;
  std::string found_location_;
  std::optional<tasks::PersonDescription> found_person_;
  std::vector<tasks::PersonDescription> people_not_found_;
  std::vector<std::string> doors_tried_;  // doors an open_door was inserted for in this run
  std::map<std::size_t, Observation> observations_;
  [[nodiscard]] const Observation* observation_for(const PlanStep& report) const;
};

}  // namespace errand::planner
