#pragma once
// How the planner monitors and recovers tasks (thesis 3.2.7: "the frequency ... defined by the user
// in the xml file", "m_MaxNumRetries"). Read from data/config/planner.yaml; every key is optional
// and falls back to the defaults below.

#include <filesystem>
#include <map>
#include <string>

namespace errand::planner {

struct PlannerConfig {
  // How many times a failed step is restarted (RestartTask) before the planner moves on.
  int max_retries = 2;
  // Seconds between CheckTaskStatus messages while a step runs.
  double status_check_period = 1.0;
  // Seconds without any TaskStatus for the running step after which the planner stops waiting
  // (a skill that never answers must not hang the planner).
  double watchdog_timeout = 10.0;
  // Planner-side limit on one step, in seconds, whatever the skill says; per type below.
  double step_timeout = 600.0;
  std::map<std::string, double> step_timeouts;  // type -> seconds
  // Seconds a running step may go without any change in its progress or its info before the
  // planner takes it for stalled (a skill frozen in PERFORMING_TASK), stops it and tries again;
  // per type below, where 0 turns it off (a follow waits for the person as long as it takes).
  // 0 here: no stall detection.
  double stall_timeout = 0.0;
  std::map<std::string, double> stall_timeouts;  // type -> seconds, 0 = never stalled
  // Seconds to wait for a stopped task to report that it is READY again.
  double stop_timeout = 5.0;
  // The name given to a person learned without one (thesis: a generic "User" name).
  std::string default_learn_name = "operator";
  // How many rooms a person search visits at most (nearest first).
  int max_search_rooms = 8;
  // How many candidate objects a category grab tries at most.
  int max_candidates = 6;
  // How many more surfaces a grab or search looks at, nearest rooms first, when the thing was at
  // none of its candidates and no place was said (it was moved); 0: none.
  int max_search_places = 6;

  [[nodiscard]] double timeout_for(const std::string& type) const;
  [[nodiscard]] double stall_timeout_for(const std::string& type) const;
};

// Reads a planner config file; throws errand::LoadError (file, line, reason) on bad input.
[[nodiscard]] PlannerConfig load_planner_config(const std::filesystem::path& file);
// Parses config text; `source` names it in errors.
[[nodiscard]] PlannerConfig parse_planner_config(const std::string& text, const std::string& source);
// The shipped config (data_dir()/config/planner.yaml), or the defaults when it is missing.
[[nodiscard]] PlannerConfig default_planner_config();

}  // namespace errand::planner
