// Running a plan (thesis 3.2.7: "Monitoring the execution of tasks", "Error handling").

#include "errand/planner/task_planner.hpp"

#include <algorithm>
#include <cstdlib>

#include "errand/common/text.hpp"
#include "errand/planner/task_rules.hpp"
#include "errand/planner/wording.hpp"

namespace errand::planner {

namespace {

using tasks::Parameter;
using tasks::PersonDescription;
using tasks::Status;
using tasks::TaskInfo;
using tasks::TaskStatus;

// A step that is done with someone the robot has to find (not the operator).
bool involves_person(const TaskInfo& info) {
  return rules_of(info.type).with_person && identifies(info.person) && !info.person.me;
}

// The search for a thing that ends with it seen, not in the hand (find_object).
bool finds_object(const TaskRules& rules) { return rules.looks_for == Looks::for_object && rules.hand == Hand::none; }

// The reason code of what an interruption ends, in events and reports: the name of the type
// that declares it (rules/interruption.cpp).
std::string reason_of(Interrupt kind) {
  for (const auto& rules : all_rules())
    if (rules.interrupts == kind) return std::string(rules.type);
  return {};
}

// A drive the planner puts before a step: to where the step needs the robot.
PlanStep drive_step(int id, const std::string& location, std::size_t frame, StepOrigin origin, std::string note) {
  PlanStep drive;
  drive.id = id;
  drive.info = inserted::drive_to(location);
  drive.origin = origin;
  drive.frame = frame;
  drive.note = std::move(note);
  return drive;
}

// Failures a retry cannot mend.
bool hopeless(std::string_view reason) {
  return reason == tasks::reason::unknown_task || reason == tasks::reason::bad_request ||
         reason == tasks::reason::hand_full || reason == tasks::reason::hand_empty ||
         reason == tasks::reason::not_placeable;
}

}  // namespace

TaskPlanner::TaskPlanner(transport::PlannerEndpoint& endpoint, const MapView& map, PlannerConfig config)
    : endpoint_(endpoint), map_(map), config_(std::move(config)) {}

void TaskPlanner::emit(EventKind kind, double now, const PlanStep* step, std::string message, std::string reason,
                       double progress) {
  if (!keep_events_ && !sink_) return;
  PlannerEvent event{now, kind, step ? step->id : -1, step ? step->info.type : std::string{}, std::move(message),
                     std::move(reason), progress};
  if (sink_) sink_(event);
  if (keep_events_) events_.push_back(std::move(event));
}

void TaskPlanner::start(const std::vector<language::Frame>& frames, const PlanContext& context, double now) {
  frames_ = frames;
  context_ = context;
  belief_ = context.robot;
  plan_ = {};
  report_ = {};
  report_.started = now;
  events_.clear();
  agenda_.clear();
  current_.reset();
  frame_states_.assign(frames.size(), {});
  next_step_id_ = 0;
  found_person_.reset();
  people_not_found_.clear();
  doors_tried_.clear();
  found_object_.clear();
  found_location_.clear();
  found_in_rooms_.clear();
  observations_.clear();
  learn_types(now);
  // Ask every task for its status first (thesis: CheckTaskStatus): the answers say where the
  // robot stands, what it holds and which types are served. Planning waits for the first
  // answer, or the watchdog; then a skill side that never answered refuses nothing.
  endpoint_.send(tasks::CheckTaskStatus{});
  discovery_deadline_ = now + config_.watchdog_timeout;
  heard_anything_ = false;
  phase_ = Phase::discovering;
  emit(EventKind::decision, now, nullptr, "asking the robot where it is and which tasks it can do", "discover");
}

void TaskPlanner::learn_types(double /*now*/) {
  for (auto& type : endpoint_.served_types()) {
    if (std::find(served_types_.begin(), served_types_.end(), type) == served_types_.end()) served_types_.push_back(type);
  }
  served_tasks_ = endpoint_.served_tasks();
}

void TaskPlanner::make_plan(double now) {
  auto context = context_;
  context.robot = belief_;
  if (context.served_types.empty()) context.served_types = served_types_;
  plan_ = build_plan(frames_, map_, context, config_);
  // "Both apples": the plan carries a grab round per apple, so it may have more frames than given.
  frame_states_.assign(plan_.frames.size(), {});
  next_step_id_ = static_cast<int>(plan_.steps.size());
  for (const auto& step : plan_.steps) {
    std::string message = describe_step(step.info);
    if (!step.note.empty()) message += " — " + step.note;
    if (!step.skip_reason.empty()) message = "skip: " + step.skip_message;
    emit(EventKind::plan, now, &step, std::move(message), to_string(step.origin));
  }
  for (std::size_t i = 0; i < plan_.frames.size(); ++i) {
    report_.frames.push_back({plan_.frames[i].task, plan_.frames[i].said, Outcome::not_started, "", ""});
  }
  if (plan_.refused()) {
    report_.refused = true;
    report_.refusals = plan_.refusals;
    for (const auto& refusal : plan_.refusals) emit(EventKind::decision, now, nullptr, "I refuse the plan: " + refusal, "missing_task_type");
    for (auto& frame : report_.frames) {
      frame.reason = "missing_task_type";
      frame.message = "not started: the plan needs a task this robot cannot do";
    }
    finish(now);
    return;
  }
  agenda_.assign(plan_.steps.begin(), plan_.steps.end());
  phase_ = Phase::running;
  begin_next(now);
}

void TaskPlanner::step(double now) {
  if (phase_ == Phase::idle || phase_ == Phase::finished) {
    // Statuses still arrive (late answers); read them so the queue never grows.
    for (const auto& status : endpoint_.receive()) observe_robot(status);
    return;
  }
  take_statuses(now);
  if (phase_ == Phase::discovering) {
    learn_types(now);
    if (heard_anything_ || now >= discovery_deadline_) make_plan(now);
    return;
  }
  check_watchdogs(now);
}

void TaskPlanner::observe_robot(const TaskStatus& status) {
  if (status.type.empty()) return;
  heard_anything_ = true;
  if (status.reason != tasks::Reason::unknown_task &&
      std::find(served_types_.begin(), served_types_.end(), status.type) == served_types_.end()) {
    served_types_.push_back(status.type);
  }
  pose_known_ = true;
  robot_x_ = status.robot_pose.x;
  robot_y_ = status.robot_pose.y;
  if (auto room = map_.room_at(robot_x_, robot_y_)) belief_.room = *room;
  belief_.holding = status.holding;
}

void TaskPlanner::take_statuses(double now) {
  for (const auto& status : endpoint_.receive()) {
    observe_robot(status);
    if (phase_ == Phase::finished) continue;
    handle_status(status, now);
  }
}

void TaskPlanner::handle_status(const TaskStatus& status, double now) {
  if (phase_ == Phase::stopping) {
    bool ours = status.type == stopping_type_ &&
                (status.request_id == stopping_request_ || status.request_id == 0 || stopping_request_ == 0);
    if (ours && status.state != tasks::State::PERFORMING_TASK && status.state != tasks::State::CLEANING_UP) finish_stop(now);
    return;
  }
  if (!current_ || phase_ != Phase::running) return;
  auto& running = *current_;
  if (status.type != running.step.info.type || status.request_id != running.request_id) return;
  running.last_heard = now;
  switch (status.status) {
    case Status::SUCCESS:
      succeed(status, now);
      return;
    case Status::ERROR:
      if (!status.info.empty()) emit(EventKind::status, now, &running.step, status.info, std::string(tasks::to_string(status.reason)));
      if (status.reason == tasks::Reason::unreachable &&
          open_door_in_the_way(first_of(status.results, {"door"}), status.info, now)) {
        return;
      }
      fail_attempt(std::string(tasks::to_string(status.reason == tasks::Reason::none ? tasks::Reason::internal_error : status.reason)),
                   status.info.empty() ? "the " + readable(status.type) + " task failed" : status.info, now);
      return;
    case Status::RUNNING:
    case Status::NOT_STARTED:
      if (status.progress != running.seen_progress || status.info != running.seen_info) {
        running.seen_progress = status.progress;
        running.seen_info = status.info;
        running.last_change = now;
      }
      if (status.progress >= running.last_progress + 0.25 || (status.progress >= 1.0 && running.last_progress < 1.0) ||
          (!status.info.empty() && status.info != running.last_info)) {
        running.last_progress = status.progress;
        running.last_info = status.info;
        emit(EventKind::progress, now, &running.step, status.info.empty() ? "working" : status.info, "", status.progress);
      }
      return;
  }
}

void TaskPlanner::check_watchdogs(double now) {
  if (phase_ == Phase::stopping) {
    if (now >= stop_deadline_) {
      emit(EventKind::decision, now, current_ ? &current_->step : nullptr,
           "the task did not confirm that it stopped; going on anyway", "stop_unconfirmed");
      finish_stop(now);
    }
    return;
  }
  if (phase_ != Phase::running || !current_) return;
  auto& running = *current_;
  const auto& type = running.step.info.type;
  if (now - running.started > config_.timeout_for(type)) {
    request_stop(AfterStop::fail, std::string(tasks::reason::timeout),
                 "the " + readable(type) + " took longer than " + std::to_string(static_cast<int>(config_.timeout_for(type))) + " s",
                 now);
    return;
  }
  if (double stall = config_.stall_timeout_for(type); stall > 0.0 && now - running.last_change > stall) {
    // The skill answers but does nothing: a real robot's frozen driver. Stopping it and starting
    // again costs seconds; waiting for its own timeout costs minutes.
    emit(EventKind::decision, now, &running.step, "the " + readable(type) + " is stuck; stopping it to start it again", "stalled");
    request_stop(AfterStop::retry, "stalled",
                 "the " + readable(type) + " made no progress for " + std::to_string(static_cast<int>(stall)) + " s", now);
    return;
  }
  if (now - running.last_heard > config_.watchdog_timeout) {
    request_stop(AfterStop::fail, "no_status",
                 "the " + readable(type) + " skill stopped answering for " +
                     std::to_string(static_cast<int>(config_.watchdog_timeout)) + " s",
                 now);
    return;
  }
  if (now >= running.next_check) {
    endpoint_.send(tasks::CheckTaskStatus{type});
    running.next_check = now + config_.status_check_period;
  }
}

std::size_t TaskPlanner::add_record(const PlanStep& step, double now) {
  StepReport record;
  record.id = step.id;
  record.info = step.info;
  record.origin = to_string(step.origin);
  record.frame = step.frame;
  record.started = now;
  report_.steps.push_back(std::move(record));
  return report_.steps.size() - 1;
}

void TaskPlanner::close_record(std::size_t record, Outcome outcome, std::string reason, std::string message, double now) {
  auto& step = report_.steps[record];
  step.outcome = outcome;
  step.reason = std::move(reason);
  step.message = std::move(message);
  step.ended = now;
}

void TaskPlanner::begin_next(double now) {
  while (phase_ == Phase::running && !current_) {
    if (agenda_.empty()) {
      finish(now);
      return;
    }
    PlanStep step = std::move(agenda_.front());
    agenda_.pop_front();
    if (!ready_to_start(step, now)) continue;
    send_start(std::move(step), now);
  }
}

bool TaskPlanner::ready_to_start(PlanStep& step, double now) {
  auto& frame = frame_states_[step.frame];
  auto skip = [&](const std::string& reason, const std::string& message, bool frame_skipped) {
    auto record = add_record(step, now);
    emit(EventKind::decision, now, &step, "skip " + describe_step(step.info) + ": " + message, reason);
    close_record(record, Outcome::skipped, reason, message, now);
    if (frame_skipped && step.origin == StepOrigin::command) {
      frame.skipped = true;
      frame.reason = reason;
      frame.message = message;
    }
    return false;
  };
  auto refuse = [&](const std::string& reason, const std::string& message) {
    auto record = add_record(step, now);
    emit(EventKind::decision, now, &step, "not doing " + describe_step(step.info) + ": " + message, reason);
    emit(EventKind::step_failed, now, &step, message, reason);
    close_record(record, Outcome::failed, reason, message, now);
    frame.failed = true;
    frame.reason = reason;
    frame.message = message;
    drop_rest_of_frame(step.frame);
    start_alternative(step.frame, now);
    return false;
  };

  if (!step.skip_reason.empty()) return skip(step.skip_reason, step.skip_message, true);
  auto& info = step.info;
  const auto& rules = rules_of(info.type);
  if (rules.skipped_when_there) {
    auto place = map_.place(info.location);
    bool there = !belief_.location.empty() && same_name(belief_.location, info.location);
    if (!there && place && place->kind == PlaceKind::room && pose_known_) {
      auto room = map_.room_at(robot_x_, robot_y_);
      there = room && same_name(*room, place->name);
    }
    if (there) return skip("already_there", "I am already " + place_words(info.location), false);
    return true;
  }
  const auto found_room = finds_object(rules) && !step.place_said ? room_where_found(step) : std::nullopt;
  if (const auto place = found_room ? map_.place(info.location) : std::nullopt;
      place && place->kind == PlaceKind::room && !same_name(place->name, *found_room)) {
    // "Both cups": the second is looked for first in the room where the first one was found.
    const auto& wanted = info.category.empty() ? info.object : info.category;
    step.tried_places.push_back(info.location);
    info.location = *found_room;
    std::vector<ObjectCandidate> surfaces;
    for (auto& surface : map_.surfaces_in(*found_room))
      surfaces.push_back({"", std::move(surface), "where the last one was found: the " + *found_room});
    step.candidates.insert(step.candidates.begin(), surfaces.begin(), surfaces.end());
    PlanStep drive = drive_step(next_id(), *found_room, step.frame, StepOrigin::inserted, "the last " + wanted + " was found there");
    emit(EventKind::decision, now, &step, "the last " + wanted + " was found in the " + *found_room + "; looking there first",
         "look_where_found_before");
    agenda_.push_front(std::move(step));
    agenda_.push_front(std::move(drive));
    return false;
  }
  if (rules.hand == Hand::takes) {
    if (step.uses_found_object && !found_object_.empty()) {
      info.object = found_object_;
      if (!found_location_.empty()) info.location = found_location_;
      step.uses_found_object = false;
      if (!found_location_.empty() && !same_name(found_location_, belief_.location)) {
        // Seen from afar (over a room): drive to where it stands before reaching for it.
        PlanStep drive = drive_step(next_id(), found_location_, step.frame, StepOrigin::inserted, "the " + found_name_ + " was seen on the " + found_location_);
        emit(EventKind::decision, now, &step, "the " + found_name_ + " is on the " + found_location_ + "; driving there first",
             "drive_to_found_object");
        agenda_.push_front(std::move(step));
        agenda_.push_front(std::move(drive));
        return false;
      }
    }
    if (!belief_.holding.empty()) {
      auto wanted = info.object.empty() ? info.category : info.object;
      if (!wanted.empty() && same_name(belief_.holding, wanted)) {
        return skip("already_holding", "I already hold the " + belief_.holding, false);
      }
      return refuse(std::string(tasks::reason::hand_full),
                    "my hand is full with the " + belief_.holding + ", so I cannot take a second object");
    }
    return true;
  }
  if (rules.hand == Hand::puts_down) {
    if (belief_.holding.empty()) {
      // Thesis 3.2.7: after a failed grab the robot still drives, but skips the arm motion.
      return refuse(std::string(tasks::reason::hand_empty),
                    "I hold nothing, so I went " + (info.location.empty() ? std::string("there") : "to the " + info.location) +
                        " without " + (rules.doing != nullptr ? rules.doing : "putting down") + " anything");
    }
    if (info.object.empty()) info.object = belief_.holding;
  }
  if (involves_person(info) && found_person_ && same_person(*found_person_, info.person) && !found_person_->at.empty()) {
    info.person.at = found_person_->at;  // where the search actually found them
  }
  const bool person_search = rules.looks_for == Looks::for_person;
  if (involves_person(info) || person_search) {
    // A person searched everywhere without success is not searched again for each later step.
    for (const auto& missing : people_not_found_) {
      if (same_person(missing, info.person) && !(found_person_ && same_person(*found_person_, info.person))) {
        if (person_search && !info.person.at.empty() && !same_name(info.person.at, missing.at)) break;
        return refuse(std::string(tasks::reason::not_found), "I could not find " + describe_person(info.person));
      }
    }
  }
  if (step.reports_observation) {
    const Observation* seen = observation_for(step);
    if (seen == nullptr || !seen->ok) {
      return refuse("nothing_observed", "I have nothing to tell: the " + readable(tasks::parameter_or(info.parameters, "report")) + " did not succeed");
    }
    info.text = observation_text(step, *seen);
  }
  // The step against its type's declared parameters: a request the skill would refuse is not sent.
  if (const auto* declared = tasks::find_declaration(served_tasks_, info.type)) {
    if (auto fits = tasks::check_request(*declared, info); !fits) {
      return refuse(std::string(tasks::reason::bad_request), fits.error().info);
    }
  }
  return true;
}

void TaskPlanner::send_start(PlanStep step, double now) {
  Running running;
  running.record = add_record(step, now);
  running.request_id = next_request_id_++;
  running.attempts = 1 + step.prior_attempts;
  running.started = now;
  running.last_heard = now;
  running.last_change = now;
  running.seen_progress = -1.0;
  running.seen_info.clear();
  running.next_check = now + config_.status_check_period;
  running.step = std::move(step);
  report_.steps[running.record].attempts = running.attempts;
  endpoint_.send(tasks::StartTask{running.request_id, running.step.info});
  auto message = describe_step(running.step.info);
  if (!running.step.note.empty() && running.step.origin != StepOrigin::command) message += " — " + running.step.note;
  current_ = std::move(running);
  emit(EventKind::step_started, now, &current_->step, std::move(message));
}

// Is what the grab took (or the search found) what the step asked for? A robot that took the
// wrong thing (it looked like a toy) finds out when it holds it or looks again.
bool TaskPlanner::took_what_was_asked(const tasks::TaskInfo& info, const TaskStatus& status) const {
  auto held_id = first_of(status.results, {"object_id"});
  auto held_name = first_of(status.results, {"object_name", "object"});
  auto held_category = first_of(status.results, {"category"});
  if (held_name.empty() && held_id.empty()) return true;  // a robot that does not say
  if (!info.object.empty()) {
    if (same_name(info.object, held_name) || same_name(info.object, held_id)) return true;
    // The step names a thing by a synonym or an id the map knows under its category.
    auto asked_category = map_.category_of(info.object);
    return !map_.is_object(info.object) && !asked_category.empty() && map_.category_is_a(held_category, asked_category);
  }
  if (!info.category.empty()) {
    if (held_category.empty()) held_category = map_.category_of(held_name);
    return held_category.empty() || map_.category_is_a(held_category, info.category);
  }
  return true;
}

// The grab took the wrong object: put it back where it was taken, then grab again while retries
// last; the step fails otherwise, with the hand empty again.
void TaskPlanner::put_back_wrong_object(const TaskStatus& status, double now) {
  auto& running = *current_;
  auto held_name = first_of(status.results, {"object_name", "object", "object_id"});
  auto from = first_of(status.results, {"location"});
  if (auto place = map_.place(from)) from = place->name;
  if (from.empty()) from = running.step.info.location;
  auto wanted = running.step.info.object.empty() ? "a " + running.step.info.category : "the " + running.step.info.object;
  std::string message = "I took the " + held_name + ", not " + wanted;
  PlanStep put_back;
  put_back.id = next_id();
  put_back.info = inserted::put_on(first_of(status.results, {"object_id", "object_name"}), from);
  put_back.origin = StepOrigin::recovery;
  put_back.frame = running.step.frame;
  put_back.note = "putting back what I took by mistake";
  bool again = running.attempts <= config_.max_retries && !from.empty();
  emit(EventKind::decision, now, &running.step,
       message + (again ? "; I put it back and try again" : "; I put it back"), std::string(tasks::reason::wrong_object));
  close_record(running.record, Outcome::failed, std::string(tasks::reason::wrong_object), message, now);
  if (again) {
    PlanStep retry = running.step;
    retry.id = next_id();
    retry.origin = StepOrigin::recovery;
    retry.prior_attempts = running.attempts;
    agenda_.push_front(std::move(retry));
  }
  current_.reset();
  if (!from.empty()) agenda_.push_front(std::move(put_back));
  begin_next(now);
}

void TaskPlanner::succeed(const TaskStatus& status, double now) {
  const auto& running_rules = rules_of(current_->step.info.type);
  if (running_rules.hand == Hand::takes && !took_what_was_asked(current_->step.info, status)) {
    put_back_wrong_object(status, now);
    return;
  }
  if (finds_object(running_rules) && !took_what_was_asked(current_->step.info, status)) {
    // What the search took for a plate is, looked at again, the instant noodles: not found yet.
    const auto& info = current_->step.info;
    fail_attempt(std::string(tasks::reason::wrong_object),
                 "the " + first_of(status.results, {"object_name", "object", "object_id"}) + " is not " +
                     (info.object.empty() ? "a " + info.category : "the " + info.object),
                 now);
    return;
  }
  if (const int needed = current_->step.needs_at_least; needed > 0) {
    // "Find two lemons": fewer seen than asked for is not found yet (perception misses some).
    const auto seen = running_rules.how_many != nullptr ? running_rules.how_many(status.results) : std::nullopt;
    if (!seen || *seen < needed) {
      const auto& asked = current_->step.info;
      fail_attempt(std::string(tasks::reason::not_found),
                   "I found " + (seen ? std::to_string(*seen) : std::string("none")) + " of the " + std::to_string(needed) + " " +
                       (asked.object.empty() ? asked.category : asked.object) + " asked for",
                   now);
      return;
    }
  }
  auto running = std::move(*current_);
  current_.reset();
  const auto& info = running.step.info;
  const auto& type = info.type;
  auto message = status.info.empty() ? "done: " + describe_step(info) : status.info;
  const auto& rules = rules_of(type);
  if (rules.succeeded != nullptr) rules.succeeded(info, status, belief_);
  const bool led = rules.moves == Moves::leading || rules.moves == Moves::with_person;
  if (rules.moves == Moves::to_location || (led && !info.location.empty())) {
    auto place = map_.place(info.location);
    if (same_name(info.location, "me")) belief_.location = "me";
    else belief_.location = place && place->kind != PlaceKind::room ? place->name : std::string{};
    if (place && !place->room.empty() && !pose_known_) belief_.room = place->room;
  } else if (rules.moves == Moves::with_person) {
    belief_.location.clear();  // wherever the person led
  }
  if (finds_object(rules)) {
    found_object_ = first_of(status.results, {"object_id", "object", "object_name"});
    found_name_ = first_of(status.results, {"object_name", "object", "object_id"});
    found_location_ = first_of(status.results, {"location", "location_name", "where"});
    if (auto place = map_.place(found_location_)) found_location_ = place->name;
    if (found_location_.empty()) found_location_ = info.location;
    if (auto place = map_.place(found_location_); place && !place->room.empty())
      found_in_rooms_.emplace_back(info.category.empty() ? info.object : info.category, place->room);
  }
  if (rules.hand == Hand::takes) {
    found_object_.clear();
    found_location_.clear();
  }
  if (rules.looks_for == Looks::for_person) {
    found_person_ = info.person;
    auto name = first_of(status.results, {"name", "person_name"});
    if (!name.empty() && found_person_->name.empty()) found_person_->name = name;
  }
  if (!running.step.for_each_found.empty()) plan_for_each_found(running.step, status, now);
  auto earlier = observations_.find(running.step.frame);
  if (running.step.second_look && rules.with_second_look != nullptr && earlier != observations_.end() &&
      earlier->second.ok && earlier->second.type == type) {
    earlier->second.results = rules.with_second_look(earlier->second.results, status.results);
  } else if (rules.observes || running.step.observed) {
    observations_[running.step.frame] = {type, info, status.results, true};
  }
  auto& record = report_.steps[running.record];
  record.results = status.results;
  close_record(running.record, Outcome::done, "", message, now);
  emit(EventKind::step_done, now, &running.step, message);
  begin_next(now);
}

void TaskPlanner::fail_attempt(const std::string& reason, const std::string& message, double now) {
  auto& running = *current_;
  const auto& rules = rules_of(running.step.info.type);
  // Where the command or the map says the thing is, one more look comes before searching
  // elsewhere: people turn away and objects hide behind others, and the way to the next room
  // and back costs far more than a second look.
  bool first_look_here = reason == tasks::reason::not_found && running.step.origin != StepOrigin::recovery &&
                         running.attempts == 1 && running.step.prior_attempts == 0 && config_.max_retries > 0 &&
                         rules.looks_for != Looks::for_nothing;
  if (!first_look_here && (reason == tasks::reason::not_found || reason == "wrong_object")) {
    // A condition is tested where it was said: not there is the answer, not a reason to search on.
    if (tests_condition(running.step)) {
      fail_step(reason, message, now);
      return;
    }
    const bool object_search = rules.looks_for == Looks::for_object;
    if (object_search && running.step.candidates.empty() && !running.step.place_said) look_further(running.step);
    if (object_search && try_next_candidate(now)) return;
    if (rules.looks_for == Looks::for_person && try_search_elsewhere(now)) return;
  }
  if (reason == "out_of_reach" && running.attempts <= config_.max_retries && !running.step.info.location.empty() &&
      map_.place(running.step.info.location)) {
    // Not close enough to see or reach: drive there, then try again.
    const int drive_id = next_id();
    PlanStep again = running.step;
    again.id = next_id();
    again.origin = StepOrigin::recovery;
    again.prior_attempts = running.attempts;
    PlanStep drive = drive_step(drive_id, running.step.info.location, running.step.frame, StepOrigin::recovery, "to get within reach");
    emit(EventKind::decision, now, &running.step, message + "; driving closer and trying again", "drive_closer");
    close_record(running.record, Outcome::failed, reason, message, now);
    belief_.location.clear();
    current_.reset();
    agenda_.push_front(std::move(again));
    agenda_.push_front(std::move(drive));
    begin_next(now);
    return;
  }
  // A door that stayed shut when the robot tried it (locked, and nobody came when it asked)
  // stays shut when it tries again; a frozen or timed-out try is tried again.
  const bool door_stays_shut = rules.opens_door != nullptr && reason == tasks::reason::unreachable;
  if (door_stays_shut && running.step.origin == StepOrigin::recovery) {
    // The step it was opened for comes next anyway: it may find another way round.
    auto shut = std::move(*current_);
    current_.reset();
    close_record(shut.record, Outcome::failed, reason, message, now);
    emit(EventKind::step_failed, now, &shut.step, message + "; looking for another way", reason);
    begin_next(now);
    return;
  }
  if (!hopeless(reason) && !door_stays_shut && running.attempts <= config_.max_retries) {
    ++running.attempts;
    running.request_id = next_request_id_++;
    running.started = now;
    running.last_heard = now;
    running.last_change = now;
    running.seen_progress = -1.0;
    running.seen_info.clear();
    running.next_check = now + config_.status_check_period;
    running.last_progress = -1.0;
    report_.steps[running.record].attempts = running.attempts;
    emit(EventKind::decision, now, &running.step,
         "retry " + std::to_string(running.attempts - 1) + " of " + std::to_string(config_.max_retries) + ": " + message, reason);
    endpoint_.send(tasks::RestartTask{running.request_id, running.step.info.type});
    emit(EventKind::step_started, now, &running.step, "again: " + describe_step(running.step.info));
    return;
  }
  fail_step(reason, message, now);
}

std::optional<std::string> TaskPlanner::room_where_found(const PlanStep& step) const {
  const auto& wanted = step.info.category.empty() ? step.info.object : step.info.category;
  for (auto found = found_in_rooms_.rbegin(); found != found_in_rooms_.rend(); ++found) {
    if (same_name(found->first, wanted)) return found->second;
  }
  return std::nullopt;
}

bool TaskPlanner::look_further(PlanStep& step) {
  if (step.looked_further) return false;
  step.looked_further = true;
  auto tried = step.tried_places;
  tried.push_back(step.info.location);
  if (!step.not_from.empty()) tried.push_back(step.not_from);
  auto looked = [&](const std::string& place) {
    return std::any_of(tried.begin(), tried.end(), [&](const std::string& done) { return same_name(done, place); });
  };
  int left = config_.max_search_places;
  auto rooms = map_.rooms_nearest_first(belief_.room);
  if (const auto found = room_where_found(step)) {
    auto room = std::find_if(rooms.begin(), rooms.end(), [&](const std::string& r) { return same_name(r, *found); });
    if (room != rooms.end()) std::rotate(rooms.begin(), room, room + 1);
  }
  for (const auto& room : rooms) {
    for (auto& surface : map_.surfaces_in(room)) {
      if (left <= 0) return !step.candidates.empty();
      if (looked(surface)) continue;
      step.candidates.push_back({"", surface, "not where I expected it: looking over the " + room});
      --left;
    }
  }
  return !step.candidates.empty();
}

bool TaskPlanner::try_next_candidate(double now) {
  auto& running = *current_;
  auto& candidates = running.step.candidates;
  // Never from where the thing is to go (a room's surfaces may include it).
  while (!candidates.empty() && !running.step.not_from.empty() && same_name(candidates.front().location, running.step.not_from))
    candidates.erase(candidates.begin());
  if (candidates.empty()) return false;
  auto candidate = candidates.front();
  const bool drive_first = !same_name(candidate.location, belief_.location);
  const int drive_id = drive_first ? next_id() : -1;
  PlanStep retry = running.step;
  retry.id = next_id();
  retry.origin = StepOrigin::recovery;
  retry.candidates.erase(retry.candidates.begin());
  retry.tried_places.push_back(running.step.info.location);
  retry.uses_found_object = false;
  if (!candidate.object.empty()) retry.info.object = candidate.object;
  else if (!retry.info.category.empty()) retry.info.object.clear();  // any of the kind, not the last one tried
  retry.info.location = candidate.location;
  retry.note = candidate.reason;
  std::vector<PlanStep> inserted;
  if (drive_first) {
    PlanStep drive = drive_step(drive_id, candidate.location, running.step.frame, StepOrigin::recovery, "to try the next candidate");
    inserted.push_back(std::move(drive));
  }
  inserted.push_back(std::move(retry));
  std::string what = !candidate.object.empty() ? "the " + candidate.object
                     : !running.step.info.category.empty() ? "a " + running.step.info.category
                                                           : std::string("an object");
  emit(EventKind::decision, now, &running.step,
       "not found; next candidate: " + what + " on the " + candidate.location + " (" + candidate.reason + ")", "next_candidate");
  close_record(running.record, Outcome::failed, std::string(tasks::reason::not_found), "not found; trying the next candidate", now);
  current_.reset();
  agenda_.insert(agenda_.begin(), inserted.begin(), inserted.end());
  begin_next(now);
  return true;
}

bool TaskPlanner::try_search_elsewhere(double now) {
  auto& running = *current_;
  if (running.step.search_rooms.empty()) return false;
  auto room = running.step.search_rooms.front();
  const int drive_id = next_id();
  PlanStep retry = running.step;
  retry.id = next_id();
  retry.origin = StepOrigin::recovery;
  retry.search_rooms.erase(retry.search_rooms.begin());
  retry.info.location = room;
  retry.info.person.at = room;
  retry.note = "searching room by room, nearest first";
  PlanStep drive = drive_step(drive_id, room, running.step.frame, StepOrigin::recovery, "to look for " + describe_person(running.step.info.person) + " there");
  emit(EventKind::decision, now, &running.step,
       describe_person(running.step.info.person) + " is not " + place_words(running.step.info.location) + "; searching the " + room,
       "search_elsewhere");
  close_record(running.record, Outcome::failed, std::string(tasks::reason::not_found), "not there; searching elsewhere", now);
  current_.reset();
  agenda_.push_front(std::move(retry));
  agenda_.push_front(std::move(drive));
  begin_next(now);
  return true;
}

PlanStep TaskPlanner::recovery_step(tasks::TaskInfo info, std::string note) {
  PlanStep step;
  step.id = next_id();
  step.info = std::move(info);
  step.origin = StepOrigin::recovery;
  step.frame = current_->step.frame;
  step.note = std::move(note);
  return step;
}

bool TaskPlanner::open_door_in_the_way(const std::string& door, const std::string& message, double now) {
  auto& running = *current_;
  if (door.empty() || std::find(doors_tried_.begin(), doors_tried_.end(), door) != doors_tried_.end() ||
      running.attempts > config_.max_retries) {
    return false;
  }
  // A served type that opens doors makes the step (open_door); without one the way stays shut.
  std::optional<tasks::TaskInfo> opener;
  for (const auto& rules : all_rules())
    if (rules.opens_door != nullptr && tasks::find_declaration(served_tasks_, std::string(rules.type)) != nullptr) {
      opener = rules.opens_door(door);
      break;
    }
  if (!opener) return false;
  auto open_it = std::move(*opener);
  doors_tried_.push_back(door);
  auto place = map_.place(door);
  const std::string door_name = place ? place->name : door;
  open_it.location = door_name;
  PlanStep drive = recovery_step(inserted::drive_to(door_name), "to the closed door in the way");
  PlanStep open = recovery_step(std::move(open_it), "it shuts the way");
  PlanStep again = running.step;
  again.id = next_id();
  again.origin = StepOrigin::recovery;
  again.prior_attempts = running.attempts;
  // A person being guided stayed where the robot left them for the door: it fetches them first.
  std::optional<PlanStep> back;
  if (rules_of(running.step.info.type).leads_person && !running.step.info.person.empty()) {
    back = recovery_step(inserted::drive_to(""), "back to " + describe_person(running.step.info.person) + " to guide them through");
    back->info.person = running.step.info.person;
  }
  emit(EventKind::decision, now, &running.step, message + "; opening the " + door_name + " and trying again", open.info.type);
  close_record(running.record, Outcome::failed, std::string(tasks::reason::unreachable), message, now);
  belief_.location.clear();
  current_.reset();
  agenda_.push_front(std::move(again));
  if (back) agenda_.push_front(std::move(*back));
  agenda_.push_front(std::move(open));
  agenda_.push_front(std::move(drive));
  begin_next(now);
  return true;
}

void TaskPlanner::fail_step(const std::string& reason, const std::string& message, double now) {
  auto running = std::move(*current_);
  current_.reset();
  close_record(running.record, Outcome::failed, reason, message, now);
  emit(EventKind::step_failed, now, &running.step, message, reason);
  // A condition looked only where it was said: the person may well be elsewhere.
  const auto& rules = rules_of(running.step.info.type);
  if (rules.looks_for == Looks::for_person && !tests_condition(running.step)) {
    people_not_found_.push_back(running.step.info.person);
    if (found_person_ && same_person(*found_person_, running.step.info.person)) found_person_.reset();
  }
  if (rules.observes) {
    observations_[running.step.frame] = {running.step.info.type, running.step.info, {}, false};
  }
  auto& frame = frame_states_[running.step.frame];
  frame.failed = true;
  frame.reason = reason;
  frame.message = message;
  // The rest of this frame made sense only after this step; later frames still run (thesis: the
  // robot goes on with the rest of the command in a reasonable way).
  drop_rest_of_frame(running.step.frame);
  if (tests_condition(running.step)) {
    // "If you find a coke, bring it to me": not found is the condition's answer. The rest of
    // the command depended on it and is not done; the alternative, if any, is done instead.
    const bool answered = reason == tasks::reason::not_found || reason == tasks::reason::wrong_object;
    frame.condition_false = answered;
    frame.failed = !answered;  // a condition that could not be tested (no way there) failed
    for (std::size_t later = running.step.frame + 1; later < frame_states_.size(); ++later) {
      frame_states_[later].not_needed = true;
      frame_states_[later].message = message;
      drop_rest_of_frame(later);
    }
    emit(EventKind::decision, now, &running.step,
         message + (plan_.frames[running.step.frame].otherwise.empty() ? "; so the rest is not done"
                                                                         : "; so I do what was asked otherwise"),
         "condition_not_met");
  }
  start_alternative(running.step.frame, now);
  begin_next(now);
}

// "All the drinks": the count named what it saw; the round is planned once per thing, as that
// thing, and runs next. Nothing seen is an answer too: there is nothing to bring.
void TaskPlanner::plan_for_each_found(const PlanStep& count, const TaskStatus& status, double now) {
  std::vector<std::string> names;
  for (const auto& result : status.results) {
    if (result.key != "name" || result.value.empty()) continue;
    if (!count.for_each_except.empty() && same_name(result.value, count.for_each_except)) continue;
    names.push_back(result.value);
  }
  const auto what = count.info.object.empty() ? count.info.category : count.info.object;
  if (names.empty()) {
    emit(EventKind::decision, now, &count, "there is no " + what + " on the " + count.info.location + ": nothing to take",
         "none_found");
    return;
  }
  auto [state, context] = planning_from_here();
  std::vector<PlanStep> steps;
  for (const auto& name : names) {
    for (std::size_t k = 0; k < count.for_each_found.size(); ++k) {
      auto frame = count.for_each_found[k];
      frame.object = name;  // this one, by name: the grab looks for it, the deliver hands it over
      frame.category.clear();
      frame.except.clear();
      for (auto& step : plan_frame(frame, count.for_each_frame[k], map_, context, config_, state)) {
        step.id = next_id();
        steps.push_back(std::move(step));
      }
    }
  }
  emit(EventKind::decision, now, &count,
       std::to_string(names.size()) + " " + what + " on the " + count.info.location + ": taking them one by one",
       "for_each_found");
  agenda_.insert(agenda_.begin(), steps.begin(), steps.end());
}

std::pair<PlanningState, PlanContext> TaskPlanner::planning_from_here() const {
  PlanningState state;
  state.robot = belief_;
  state.person_at_hand = found_person_;
  auto context = context_;
  context.robot = belief_;
  return {std::move(state), std::move(context)};
}

bool TaskPlanner::tests_condition(const PlanStep& step) const {
  return step.origin != StepOrigin::alternative && !step.in_alternative && step.frame < plan_.frames.size() &&
         plan_.frames[step.frame].condition;
}

void TaskPlanner::drop_rest_of_frame(std::size_t frame) {
  std::deque<PlanStep> kept;
  for (auto& step : agenda_) {
    if (step.frame == frame) {
      auto record = add_record(step, report_.ended);
      close_record(record, Outcome::not_started, "earlier_step_failed", "not started: an earlier step of it failed", report_.ended);
    } else {
      kept.push_back(std::move(step));
    }
  }
  agenda_ = std::move(kept);
}

void TaskPlanner::start_alternative(std::size_t frame_index, double now) {
  if (frame_index >= plan_.frames.size()) return;
  auto& frame = frame_states_[frame_index];
  const auto& alternatives = plan_.frames[frame_index].otherwise;
  if (alternatives.empty() || frame.alternative_used) return;
  frame.alternative_used = true;
  frame.first_failure = frame.message;
  frame.failed = false;
  auto [state, context] = planning_from_here();
  std::vector<PlanStep> steps;
  // "Otherwise put both apples on the counter": a round per apple, as for the command itself.
  auto rounds = rounds_for_quantities(alternatives);
  const auto& planned = std::holds_alternative<std::vector<language::Frame>>(rounds)
                            ? std::get<std::vector<language::Frame>>(rounds)
                            : alternatives;
  for (const auto& alternative : planned) {
    for (auto& step : plan_frame(alternative, frame_index, map_, context, config_, state)) {
      step.id = next_id();
      step.origin = StepOrigin::alternative;
      step.in_alternative = true;
      steps.push_back(std::move(step));
    }
  }
  std::string said;
  for (const auto& alternative : alternatives) said += (said.empty() ? "" : ", then ") + describe_frame(alternative);
  emit(EventKind::decision, now, nullptr, "that failed, so I do the alternative instead: " + said, "alternative");
  agenda_.insert(agenda_.begin(), steps.begin(), steps.end());
}

void TaskPlanner::interrupt(Interrupt kind, double now) {
  const char* name = kind == Interrupt::stop ? "STOP" : "CONTINUE";
  if (phase_ == Phase::idle || phase_ == Phase::finished) {
    emit(EventKind::interrupt, now, nullptr, std::string(name) + " ignored: nothing is running", "nothing_running");
    return;
  }
  emit(EventKind::interrupt, now, current_ ? &current_->step : nullptr,
       kind == Interrupt::stop ? "STOP: aborting the command" : "CONTINUE: ending the current task", reason_of(kind));
  if (phase_ == Phase::discovering) {
    if (kind == Interrupt::stop) {
      report_.stopped = true;
      finish(now);
    }
    return;
  }
  if (phase_ == Phase::stopping) {
    // A STOP while a stop is under way turns it into an abort; a CONTINUE changes nothing.
    if (kind == Interrupt::stop) {
      after_stop_ = AfterStop::abort;
      stop_requested_by_user_ = true;
    }
    return;
  }
  if (!current_) {
    if (kind == Interrupt::stop) {
      report_.stopped = true;
      finish(now);
    }
    return;
  }
  request_stop(kind == Interrupt::stop ? AfterStop::abort : AfterStop::next,
               reason_of(kind), kind == Interrupt::stop ? "stopped by STOP" : "ended by CONTINUE", now);
  stop_requested_by_user_ = true;
}

void TaskPlanner::request_stop(AfterStop after, std::string reason, std::string message, double now) {
  auto& running = *current_;
  after_stop_ = after;
  stop_requested_by_user_ = false;
  stopping_request_ = running.request_id;
  stopping_type_ = running.step.info.type;
  stop_deadline_ = now + config_.stop_timeout;
  stop_reason_ = std::move(reason);
  stop_message_ = std::move(message);
  phase_ = Phase::stopping;
  if (after == AfterStop::fail) emit(EventKind::decision, now, &running.step, stop_message_ + "; stopping it", stop_reason_);
  endpoint_.send(tasks::StopTask{running.request_id, stopping_type_});
}

void TaskPlanner::finish_stop(double now) {
  phase_ = Phase::running;
  if (!current_) {
    finish(now);
    return;
  }
  switch (after_stop_) {
    case AfterStop::abort: {
      auto running = std::move(*current_);
      current_.reset();
      close_record(running.record, Outcome::stopped, "stopped", "stopped by STOP", now);
      frame_states_[running.step.frame].stopped = true;
      emit(EventKind::step_failed, now, &running.step, "stopped; the robot is ready again", "stopped");
      for (auto& step : agenda_) {
        auto record = add_record(step, now);
        close_record(record, Outcome::not_started, "stopped", "not started: STOP", now);
      }
      agenda_.clear();
      report_.stopped = true;
      finish(now);
      return;
    }
    case AfterStop::next: {
      auto running = std::move(*current_);
      current_.reset();
      close_record(running.record, Outcome::ended, reason_of(Interrupt::continue_task), "ended by CONTINUE", now);
      if (running.step.origin == StepOrigin::command) frame_states_[running.step.frame].ended_by_continue = true;
      emit(EventKind::step_done, now, &running.step, "ended by CONTINUE; going on", reason_of(Interrupt::continue_task));
      if (rules_of(running.step.info.type).moves == Moves::with_person) belief_.location.clear();
      begin_next(now);
      return;
    }
    case AfterStop::retry:
    case AfterStop::fail:
      fail_attempt(stop_reason_, stop_message_, now);
      return;
  }
}

// The observation a report tells: its own frame's (the step that looked and the report are
// planned together, for one frame). None: nothing was seen for it, and another frame's look is
// not told in its place.
const TaskPlanner::Observation* TaskPlanner::observation_for(const PlanStep& report) const {
  auto own = observations_.find(report.frame);
  return own == observations_.end() ? nullptr : &own->second;
}

std::string TaskPlanner::observation_text(const PlanStep& step, const Observation& observation) const {
  const auto& rules = rules_of(observation.type);
  if (rules.tell == nullptr) return "The " + readable(observation.type) + " is done";
  return rules.tell({step.info, observation.info, observation.results, map_});
}

void TaskPlanner::finish(double now) {
  phase_ = Phase::finished;
  report_.ended = now;
  bool all_done = !report_.refused && !report_.stopped;
  for (std::size_t i = 0; i < report_.frames.size() && i < frame_states_.size(); ++i) {
    auto& frame = report_.frames[i];
    const auto& state = frame_states_[i];
    if (report_.refused) {
      frame.outcome = Outcome::not_started;
    } else if (state.stopped) {
      frame.outcome = Outcome::stopped;
      frame.reason = "stopped";
      frame.message = "stopped by STOP";
    } else if (state.failed) {
      frame.outcome = Outcome::failed;
      frame.reason = state.reason;
      frame.message = state.alternative_used ? state.first_failure + "; the alternative failed too: " + state.message : state.message;
    } else if (state.alternative_used) {
      frame.outcome = Outcome::done_otherwise;
      frame.reason = "alternative";
      frame.message = state.first_failure + ", so I did the alternative";
    } else if (state.condition_false) {
      frame.outcome = Outcome::done;
      frame.reason = "condition_not_met";
      frame.message = state.message + ", so there was nothing more to do";
    } else if (state.not_needed) {
      frame.outcome = Outcome::done_otherwise;
      frame.reason = "condition_not_met";
      frame.message = "not needed: " + state.message;
    } else if (state.skipped) {
      frame.outcome = Outcome::skipped;
      frame.reason = state.reason;
      frame.message = state.message;
    } else if (report_.stopped) {
      // A STOP: frames whose steps all ran before it are done, the others never started.
      bool any = false;
      bool all = true;
      for (const auto& step : report_.steps) {
        if (step.frame != i) continue;
        any = true;
        if (step.outcome != Outcome::done && step.outcome != Outcome::skipped && step.outcome != Outcome::ended) all = false;
      }
      frame.outcome = any && all ? Outcome::done : Outcome::not_started;
      frame.reason = any && all ? "" : "stopped";
      frame.message = any && all ? "done" : "not started: STOP";
    } else if (state.ended_by_continue) {
      frame.outcome = Outcome::ended;
      frame.reason = reason_of(Interrupt::continue_task);
      frame.message = "ended by CONTINUE";
    } else {
      frame.outcome = Outcome::done;
      frame.message = "done";
    }
    if (!counts_as_done(frame.outcome)) all_done = false;
  }
  report_.carried_out = all_done && !report_.frames.empty();
  emit(EventKind::report, now, nullptr, report_.to_text(), report_.carried_out ? "carried_out" : "not_carried_out");
}

}  // namespace errand::planner
