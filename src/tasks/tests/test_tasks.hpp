#pragma once
// Test doubles for the task state machine: a task whose outcome the test decides.

#include <string>

#include "errand/tasks/task.hpp"

namespace errand::tasks::testing {

// Succeeds after `work` seconds, or fails when the request says fail=<reason>; never finishes
// when it says freeze=true. Counts the hooks it saw, so tests can check the base calls them.
class ScriptedTask : public Task {
 public:
  explicit ScriptedTask(double work = 1.0, int cleanup_steps = 0)
      : work_(work), cleanup_steps_(cleanup_steps) {}

  static ParameterList provided_parameters() {
    return {{"freeze", ParameterType::boolean, "false", "never report an outcome"},
            {"fail", ParameterType::text, "", "the wire string of the reason to fail with after the work"}};
  }

  int starts = 0;
  int aborts = 0;
  int cleanups = 0;  // cleanup hook calls
  std::string last_text;

 protected:
  void on_start(const TaskInfo& info, double now) override {
    ++starts;
    last_text = info.text;
    begun_ = now;
    remaining_cleanup_ = cleanup_steps_;
    if (info.text == "instant") succeed("done at once");
    if (info.text == "throw") throw std::runtime_error("broken skill");
  }
  void on_update(double now) override {
    if (parameter<bool>("freeze").value_or(false)) return;
    std::string failure = parameter<std::string>("fail").value_or("");
    set_progress(work_ > 0 ? (now - begun_) / work_ : 1.0);
    if (now - begun_ >= work_) {
      if (!failure.empty()) {
        fail(parse_reason(failure).value_or(Reason::internal_error), "failed as asked");
      } else {
        set_result("answer", "42");
        succeed("done");
      }
    }
  }
  void on_abort(double) override { ++aborts; }
  bool on_cleanup(double) override {
    ++cleanups;
    if (remaining_cleanup_ > 0) {
      --remaining_cleanup_;
      return false;
    }
    return true;
  }

 private:
  double work_;
  int cleanup_steps_;
  int remaining_cleanup_ = 0;
  double begun_ = 0.0;
};

inline StartTask start_request(std::uint64_t id, const std::string& type, const std::string& text = "",
                               std::vector<Parameter> parameters = {}) {
  StartTask request;
  request.request_id = id;
  request.info.type = type;
  request.info.text = text;
  request.info.parameters = std::move(parameters);
  return request;
}

}  // namespace errand::tasks::testing
