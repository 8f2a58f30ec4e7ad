#include "errand/tasks/task.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <exception>

namespace errand::tasks {
namespace {

// A request's own "timeout" parameter (checked against the declaration before a run starts).
std::optional<double> requested_timeout(const TaskInfo& info) {
  const std::string* text = find_parameter(info.parameters, "timeout");
  if (!text) return std::nullopt;
  auto seconds = parse_number("timeout", *text);
  return seconds ? std::optional<double>(*seconds) : std::nullopt;
}

bool is_true(const std::string* text) { return text && parse_boolean("hold_finished", *text).value_or(false); }

}  // namespace

void Task::configure(TaskDeclaration declaration, double timeout_seconds) {
  declaration_ = std::move(declaration);
  configured_timeout_ = timeout_seconds;
  timeout_ = timeout_seconds;
}

bool Task::start(const StartTask& request, double now) {
  switch (state_) {
    case State::PERFORMING_TASK:
      return false;
    case State::READY:
      begin(request, now);
      return true;
    case State::CLEANING_UP:
      pending_ = request;
      return true;
    case State::FINISHED:
    case State::ERROR:
      pending_ = request;
      enter_cleanup(now);
      return true;
  }
  return false;
}

void Task::stop(const StopTask& request, double now) {
  if (pending_ && (request.request_id == 0 || request.request_id == pending_->request_id)) {
    pending_.reset();
    mark_changed();
  }
  const bool addressed = request.request_id == 0 || request.request_id == request_.request_id;
  if (!addressed) return;  // a stale stop for an earlier run
  switch (state_) {
    case State::PERFORMING_TASK:
      end_run(Reason::stopped, "stopped on request", now);
      enter_cleanup(now);
      break;
    case State::FINISHED:
    case State::ERROR:
      enter_cleanup(now);
      break;
    case State::CLEANING_UP:
    case State::READY:
      break;
  }
}

bool Task::restart(const RestartTask& request, double now) {
  if (!has_request_) return false;
  StartTask again = request_;
  if (request.request_id != 0) again.request_id = request.request_id;
  switch (state_) {
    case State::READY:
      begin(again, now);
      break;
    case State::PERFORMING_TASK:
      end_run(Reason::stopped, "restarted on request", now);
      pending_ = again;
      enter_cleanup(now);
      break;
    case State::CLEANING_UP:
      pending_ = again;
      break;
    case State::FINISHED:
    case State::ERROR:
      pending_ = again;
      enter_cleanup(now);
      break;
  }
  return true;
}

void Task::update(double now) {
  if (state_ == State::PERFORMING_TASK) {
    run_hook_safely(now, false);
    if (state_ == State::PERFORMING_TASK && timeout_ > 0.0 && now - started_at_ >= timeout_) {
      end_run(Reason::timeout, "no outcome within " + std::to_string(static_cast<long>(timeout_)) +
                                   " s",
              now);
      state_ = State::ERROR;
    }
  } else if (state_ == State::CLEANING_UP) {
    step_cleanup(now);
  }
}

TaskStatus Task::status() const {
  TaskStatus status;
  status.request_id = request_.request_id;
  status.type = declaration_.type;
  status.status = status_;
  status.state = state_;
  status.info = info_;
  status.reason = reason_;
  status.progress = progress_;
  status.results = results_;
  return status;
}

bool Task::take_changed() {
  bool changed = changed_;
  changed_ = false;
  return changed;
}

void Task::succeed(std::string info) {
  if (state_ != State::PERFORMING_TASK) return;
  status_ = Status::SUCCESS;
  info_ = std::move(info);
  reason_ = Reason::none;
  progress_ = 1.0;
  mark_changed();
  if (hold_finished_) {
    state_ = State::FINISHED;
  } else {
    // The cleanup starts on this same step so that a task with nothing to clean is READY again
    // at once; succeed may be called from on_start or on_update, both with a valid time.
    enter_cleanup(last_now_);
  }
}

void Task::fail(Reason why, std::string info) {
  if (state_ != State::PERFORMING_TASK) return;
  end_run(why, std::move(info), last_now_);
  state_ = State::ERROR;
}

void Task::set_progress(double progress) {
  progress = std::clamp(progress, 0.0, 1.0);
  if (std::abs(progress - progress_) >= 0.01 || (progress == 1.0 && progress_ != 1.0)) {
    progress_ = progress;
    mark_changed();
  }
}

void Task::set_info(std::string info) {
  if (info != info_) {
    info_ = std::move(info);
    mark_changed();
  }
}

void Task::set_result(std::string_view key, std::string value) {
  set_parameter(results_, key, std::move(value));
  mark_changed();
}

void Task::add_result(std::string key, std::string value) {
  results_.push_back({std::move(key), std::move(value)});
  mark_changed();
}

void Task::clear_results() {
  if (!results_.empty()) {
    results_.clear();
    mark_changed();
  }
}

const ParameterDeclaration& Task::declared(std::string_view name) const {
  const ParameterDeclaration* declaration = declaration_.find(name);
  if (!declaration) {
    throw Misuse("the " + declaration_.type + " task reads parameter '" + std::string(name) +
                           "' without declaring it in provided_parameters()");
  }
  return *declaration;
}

expected<std::string, Refusal> Task::parameter_text(std::string_view name) const {
  const ParameterDeclaration& declaration = declared(name);
  if (const std::string* value = find_parameter(request_.info.parameters, name)) return *value;
  if (declaration.required || (declaration.default_value.empty() && declaration.type != ParameterType::text)) {
    return refuse(Reason::bad_request, "the " + declaration_.type + " task needs parameter '" + std::string(name) +
                                           "' (" + declaration.description + ")");
  }
  return declaration.default_value;
}

std::string Task::parameter(std::string_view name) const { return parameter_text(name).value_or(""); }

std::string Task::parameter(std::string_view name, std::string_view fallback) const {
  (void)declared(name);
  return parameter_or(request_.info.parameters, name, fallback);
}

void Task::begin(const StartTask& request, double now) {
  request_ = request;
  has_request_ = true;
  pending_.reset();
  state_ = State::PERFORMING_TASK;
  status_ = Status::RUNNING;
  info_.clear();
  reason_ = Reason::none;
  progress_ = 0.0;
  results_.clear();
  started_at_ = now;
  last_now_ = now;
  timeout_ = requested_timeout(request.info).value_or(configured_timeout_);
  hold_finished_ = is_true(find_parameter(request.info.parameters, "hold_finished"));
  mark_changed();
  if (auto fits = check_request(declaration_, request.info); !fits) {
    end_run(fits.error().reason, fits.error().info, now);
    state_ = State::ERROR;
    return;
  }
  run_hook_safely(now, true);
}

// Ends a run that did not succeed: actuators are halted first, then the outcome is recorded.
void Task::end_run(Reason why, std::string info, double now) {
  status_ = Status::ERROR;
  reason_ = why;
  info_ = std::move(info);
  mark_changed();
  try {
    on_abort(now);
  } catch (const std::exception&) {
    // Halting must not keep the state machine from recording why the run ended.
  }
}

void Task::enter_cleanup(double now) {
  state_ = State::CLEANING_UP;
  mark_changed();
  step_cleanup(now);
}

void Task::step_cleanup(double now) {
  bool done = true;
  try {
    done = on_cleanup(now);
  } catch (const std::exception&) {
    done = true;  // a cleanup that throws cannot be retried usefully; the task becomes READY
  }
  if (!done) return;
  state_ = State::READY;
  mark_changed();
  if (pending_) {
    StartTask next = *pending_;
    pending_.reset();
    begin(next, now);
  }
}

void Task::run_hook_safely(double now, bool starting) {
  last_now_ = now;
  try {
    if (starting) {
      on_start(request_.info, now);
    } else {
      on_update(now);
    }
  } catch (const Misuse&) {
    throw;  // a programming error in the task, not a failure of the run: the code must change
  } catch (const std::exception& error) {
    if (state_ == State::PERFORMING_TASK) {
      end_run(Reason::internal_error, std::string("the skill failed: ") + error.what(), now);
      state_ = State::ERROR;
    }
  }
}

}  // namespace errand::tasks
