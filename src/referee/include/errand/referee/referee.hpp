#pragma once
// The referee of one command: judges a run from the frames the command was meant to have
// (`expected`, or the robot's own parse when a corpus line has none, which the summary says),
// against the scenario it set up. A misunderstanding carried out perfectly is a failure: the
// verdict's cause is then "misunderstood: <slot>", the first slot where the parse differs.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "errand/language/frame.hpp"
#include "errand/referee/checks.hpp"
#include "errand/referee/scenario.hpp"
#include "errand/simulation/simulation_run.hpp"

namespace errand::referee {

struct FrameVerdict {
  std::size_t frame = 0;
  std::string task;
  bool done = false;
  bool checked = true;  // false: no check could be made (then `what` says why)
  std::string what;     // what was checked
  std::string failure;  // why it was not done
};

struct Verdict {
  bool solved = false;
  bool checks_passed = false;  // every check held, whatever the robot understood
  std::string reason;          // the first failure in words ("" when solved)
  std::string cause;           // a short code: see docs/evaluation.md
  std::vector<FrameVerdict> frames;
  std::vector<std::string> faults;          // kinds of the faults injected during the run
  [[nodiscard]] double share_done() const;  // frames done / frames checked (partial credit)
};

// The first slot where `understood` differs from `meant` ("object", "[2].to.name", "steps"),
// or nullopt when it is the same command.
[[nodiscard]] std::optional<std::string> misunderstood_slot(const std::vector<language::Frame>& meant,
                                                            const std::vector<language::Frame>& understood);

// Each frame's check as JSON, in frame order: frame (from 1), task, done, checked, what,
// failure. The same in `eval run --json` lines and the studio's verdicts.
[[nodiscard]] nlohmann::ordered_json checks_json(const Verdict& verdict);

// The record the checks read, from a finished simulation.
[[nodiscard]] RunRecord record_of(const Scenario& scenario, const simulation::SimulationResult& result,
                                  double reach);

// Judges a run: every check in frame order, then the cause of a failure.
// `command_starts`: where each command of several given at once begins in `meant` (a GPSR test):
// each command's checks hold in its own order, but commands may be interleaved with each other.
[[nodiscard]] Verdict judge(const Scenario& scenario, const std::vector<language::Frame>& meant,
                            const std::vector<language::Frame>& understood,
                            const simulation::SimulationResult& result, double reach,
                            const std::vector<std::size_t>& command_starts = {});
// The same on a record made by hand (tests); `planner_failure` is the planner's own first failure, if any.
[[nodiscard]] Verdict judge(const Scenario& scenario, const std::vector<language::Frame>& meant,
                            const std::vector<language::Frame>& understood, const RunRecord& record,
                            const std::string& planner_failure = {},
                            const std::vector<std::size_t>& command_starts = {});

}  // namespace errand::referee
