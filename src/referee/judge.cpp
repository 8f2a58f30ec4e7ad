#include <algorithm>

#include "errand/language/json.hpp"
#include "errand/referee/referee.hpp"
#include "set_up_rules.hpp"

namespace errand::referee {
namespace {

// "[2].to.name: expected ..." -> "to.name" (the first frame's index is dropped only when the
// command has one frame, so that "[2].object" still says which step).
std::string slot_of(const std::string& why, std::size_t frames) {
  // json_matches says "<path>expected ..." or "<path>missing 'key' ...".
  std::size_t cut = std::min(why.find("expected"), why.find("missing '"));
  std::string path = why.substr(0, cut);
  if (cut != std::string::npos && why.compare(cut, 9, "missing '") == 0) {
    path += why.substr(cut + 9, why.find('\'', cut + 9) - cut - 9);
  }
  while (!path.empty() && path.back() == '.') path.pop_back();
  if (path.empty()) return "steps";
  if (frames == 1 && path.rfind("[1].", 0) == 0) path = path.substr(4);
  return path;
}

// Faults in the order a referee blames them: the ones that stop a command outright first.
int blame_rank(const std::string& kind) {
  // door_in_the_way: the way was shut, and the robot may have opened the door after it.
  static const char* order[] = {"door_closed",     "frozen",          "walked_away",   "misheard",
                                "false_detection", "grasp_failed",    "misclassified", "unreachable",
                                "missed",          "door_in_the_way", "door_opened",   "door_opened_by_someone",
                                "door_shut"};
  constexpr int kinds = static_cast<int>(std::size(order));
  for (int i = 0; i < kinds; ++i) {
    if (kind == order[i]) return i;
  }
  return kinds;
}

std::string cause_of_failure(const Verdict& verdict, const std::string& planner_failure) {
  if (!verdict.faults.empty()) {
    auto worst =
        *std::min_element(verdict.faults.begin(), verdict.faults.end(),
                          [](const auto& a, const auto& b) { return blame_rank(a) < blame_rank(b); });
    if (worst != "door_opened" && worst != "door_opened_by_someone" && worst != "door_shut") return "fault: " + worst;
  }
  if (!planner_failure.empty()) return "planner: " + planner_failure;
  for (const auto& frame : verdict.frames) {
    if (!frame.checked) return "unchecked: " + frame.task;
    if (!frame.done) return "check: " + frame.task;
  }
  return "check";
}

}  // namespace

nlohmann::ordered_json checks_json(const Verdict& verdict) {
  auto checks = nlohmann::ordered_json::array();
  for (const auto& frame : verdict.frames) {
    checks.push_back({{"frame", frame.frame + 1}, {"task", frame.task}, {"done", frame.done}, {"checked", frame.checked},
                      {"what", frame.what}, {"failure", frame.failure}});
  }
  return checks;
}

double Verdict::share_done() const {
  std::size_t checked = 0, done = 0;
  for (const auto& frame : frames) {
    if (!frame.checked) continue;
    ++checked;
    done += frame.done ? 1 : 0;
  }
  return checked == 0 ? 0.0 : static_cast<double>(done) / static_cast<double>(checked);
}

std::optional<std::string> misunderstood_slot(const std::vector<language::Frame>& meant,
                                              const std::vector<language::Frame>& understood) {
  nlohmann::json expected = nlohmann::json::array();
  nlohmann::json got = nlohmann::json::array();
  for (const auto& frame : meant) expected.push_back(nlohmann::json::parse(language::to_json(frame).dump()));
  for (const auto& frame : understood) got.push_back(nlohmann::json::parse(language::to_json(frame).dump()));
  std::string why;
  if (language::json_matches(expected, got, &why)) return std::nullopt;
  return slot_of(why, meant.size());
}

RunRecord record_of(const Scenario& scenario, const simulation::SimulationResult& result, double reach) {
  RunRecord record;
  record.before = &scenario.truth;
  record.after = &result.robot->ground_truth();
  record.skills = result.robot->skill_log();
  record.speech = result.speech;
  record.faults = result.robot->fault_log();
  record.final_pose = result.robot_pose;
  record.held_object = result.held_object;
  const sim::SimulatedRobot* robot = result.robot.get();
  record.holder = [robot](const std::string& id) { return robot->holder_of(id); };
  record.reach = reach;
  return record;
}

Verdict judge(const Scenario& scenario, const std::vector<language::Frame>& meant,
              const std::vector<language::Frame>& understood, const RunRecord& record,
              const std::string& planner_failure, const std::vector<std::size_t>& command_starts) {
  Verdict verdict;
  // A door in the way that was opened after (by the robot, or by someone it asked) no longer
  // explains a failure; door_opened stays in the list to say it happened.
  auto opened_later = [&](const sim::FaultEvent& shut) {
    return std::any_of(record.faults.begin(), record.faults.end(), [&](const sim::FaultEvent& event) {
      return (event.kind == "door_opened" || event.kind == "door_opened_by_someone") && event.detail == shut.detail &&
             event.time >= shut.time;
    });
  };
  for (const auto& fault : record.faults) {
    if (fault.kind == "door_in_the_way" && opened_later(fault)) continue;
    if (std::find(verdict.faults.begin(), verdict.faults.end(), fault.kind) == verdict.faults.end()) {
      verdict.faults.push_back(fault.kind);
    }
  }
  // One verdict per frame: its check, in order, each counted from when the one before was done
  // (the one before in the same command, when several were given at once).
  double since = 0.0;
  for (std::size_t i = 0; i < meant.size(); ++i) {
    if (std::find(command_starts.begin(), command_starts.end(), i) != command_starts.end()) since = 0.0;
    FrameVerdict frame{i, meant[i].task, true, false, {}, {}};
    // A frame with several checks (a condition's alternative) is done when all of them are.
    for (const auto& check : scenario.checks) {
      if (check.frame != i) continue;
      if (!frame.checked) frame.what = check.what;
      frame.checked = true;
      if (!frame.done) continue;
      auto result = judge_check(check, record, since);
      if (!result.done) {
        frame.done = false;
        frame.what = check.what;
        frame.failure = result.failure;
        continue;
      }
      if (result.at > since) since = result.at;
    }
    if (!frame.checked) {
      frame.done = setup::set_up_rules_of(meant[i].task).interrupts;
      frame.checked = frame.done;
      frame.what = frame.done ? "an interruption" : "no check could be made";
      for (const auto& why : scenario.unchecked) {
        if (why.rfind("frame " + std::to_string(i + 1) + " ", 0) == 0) frame.what = why;
      }
    }
    verdict.frames.push_back(std::move(frame));
  }
  verdict.checks_passed = std::all_of(verdict.frames.begin(), verdict.frames.end(),
                                      [](const FrameVerdict& frame) { return frame.checked && frame.done; });
  if (auto slot = misunderstood_slot(meant, understood)) {
    verdict.cause = "misunderstood: " + *slot;
    verdict.reason = "the robot understood another command (" + *slot + " differs)";
    return verdict;
  }
  verdict.solved = verdict.checks_passed;
  if (verdict.solved) return verdict;
  for (const auto& frame : verdict.frames) {
    if (!frame.checked) {
      verdict.reason = frame.what;
      break;
    }
    if (!frame.done) {
      verdict.reason = frame.task + ": " + frame.failure;
      break;
    }
  }
  verdict.cause = cause_of_failure(verdict, planner_failure);
  return verdict;
}

Verdict judge(const Scenario& scenario, const std::vector<language::Frame>& meant,
              const std::vector<language::Frame>& understood, const simulation::SimulationResult& result,
              double reach, const std::vector<std::size_t>& command_starts) {
  std::string planner_failure;
  const auto& report = result.report;
  if (report.refused) planner_failure = "refused";
  for (const auto& frame : report.frames) {
    if (!planner_failure.empty()) break;
    if (!planner::counts_as_done(frame.outcome))
      planner_failure = std::string(planner::to_string(frame.outcome));
  }
  if (result.time_limit_reached) planner_failure = "time_limit";
  return judge(scenario, meant, understood, record_of(scenario, result, reach), planner_failure,
               command_starts);
}

}  // namespace errand::referee
