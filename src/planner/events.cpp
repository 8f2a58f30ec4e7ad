#include "errand/planner/events.hpp"

#include <fmt/format.h>

#include <algorithm>

#include <nlohmann/json.hpp>

namespace errand::planner {

std::string_view to_string(EventKind kind) {
  switch (kind) {
    case EventKind::plan: return "plan";
    case EventKind::step_started: return "step_started";
    case EventKind::progress: return "progress";
    case EventKind::status: return "status";
    case EventKind::decision: return "decision";
    case EventKind::step_done: return "step_done";
    case EventKind::step_failed: return "step_failed";
    case EventKind::interrupt: return "interrupt";
    case EventKind::report: return "report";
  }
  return "plan";
}

std::string to_json_line(const PlannerEvent& event) {
  nlohmann::json line;
  line["time"] = event.time;
  line["event"] = to_string(event.kind);
  if (event.step >= 0) line["step"] = event.step;
  if (!event.task.empty()) line["task"] = event.task;
  line["message"] = event.message;
  if (!event.reason.empty()) line["reason"] = event.reason;
  if (event.kind == EventKind::progress) line["progress"] = event.progress;
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string to_text_line(const PlannerEvent& event) {
  std::string where = event.step >= 0 ? fmt::format("step {} {}", event.step + 1, event.task) : std::string("plan");
  std::string kind(to_string(event.kind));
  std::replace(kind.begin(), kind.end(), '_', ' ');
  std::string text = fmt::format("[{:7.1f} s] {:<18} {:<12} {}", event.time, where, kind, event.message);
  if (!event.reason.empty() && event.kind != EventKind::progress) text += " (" + event.reason + ")";
  return text;
}

}  // namespace errand::planner
