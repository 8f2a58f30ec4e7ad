#pragma once
// What the studio needs from errand's language, planner and simulator to take a command from the
// page: parse it into frames, and run it on the simulated robot while reporting what happens. The
// server only sees this interface, so its HTTP layer is tested on its own and the robot side can
// be swapped (the simulated home today, a real robot's transport later).

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "errand/common/corpus.hpp"
#include "errand/world/world.hpp"

namespace errand::studio {

// One event of a run as the page receives it over server-sent events: `type` is the SSE event
// name ("plan", "step_started", "progress", "decision", "robot", "report", ...), `data` its body.
struct RunEvent {
  std::string type;
  nlohmann::json data;
};

using RunEmitter = std::function<void(RunEvent)>;

// How a run is carried out. By default the robot acts in the home exactly as the map has it, as
// `errand run` does. With `judge`, the run is refereed as `errand eval run` referees a corpus
// line: the referee sets the scene from what the command means (`expected`, else the robot's
// own parse), moves what the command does not name (`scramble`), injects `faults`, and judges
// the outcome against the truth; the report then carries a "verdict".
struct RunOptions {
  bool judge = false;
  nlohmann::json expected;     // frames (JSON array) the command means; null: judge from the parse
  std::string faults = "none";  // none, default, rough
  bool scramble = true;
  std::uint64_t seed = 1;
};

// An evaluation of a corpus, as `errand eval run` runs one: every line refereed in its own fresh
// simulation, as fast as the machine goes (not at the studio's watching speed).
struct EvaluationOptions {
  std::string faults = "none";  // none, default, rough
  bool scramble = true;
  std::uint64_t seed = 1;
};

// A corpus being evaluated, a line at a time, by one thread.
class CorpusEvaluation {
 public:
  virtual ~CorpusEvaluation() = default;
  // What a line of the corpus must be: the studio reads the corpus with it, and refuses the
  // request naming the first line that is not, before any line is evaluated.
  [[nodiscard]] virtual CorpusShape line_shape() const = 0;
  // The line's record as `errand eval run --json` prints it: id, type, text, ok, reason, cause,
  // judged_from, trivial, sim_time, checks...
  virtual nlohmann::ordered_json evaluate(const CorpusLine& line) = 0;
  // eval run's summary line over the lines evaluated so far.
  [[nodiscard]] virtual nlohmann::ordered_json summary(double seconds) const = 0;
};

class CommandService {
 public:
  virtual ~CommandService() = default;

  // The parse result of the command against the world's vocabulary, as language::to_json.
  [[nodiscard]] virtual nlohmann::json parse(const std::string& text, const world::World& world) const = 0;

  // Parses, plans and carries out the command on a simulated robot in a copy of `world`,
  // emitting events as they happen, and returns the final report's JSON. Returns early when
  // `cancelled` becomes true. Throws on failures that are not the command's fault.
  virtual nlohmann::json run(const std::string& text, const world::World& world, const RunOptions& options,
                             const RunEmitter& emit, const std::atomic<bool>& cancelled) const = 0;

  // Throws std::invalid_argument, with a sentence naming the field, for options this service
  // cannot run (unknown faults, expected frames that are not frames). Called before a run starts.
  virtual void check(const RunOptions& options) const { (void)options; }

  // An evaluation of corpus lines in a copy of `world`. Throws std::invalid_argument, naming the
  // field, for options it cannot run; the default service cannot evaluate and says so.
  [[nodiscard]] virtual std::unique_ptr<CorpusEvaluation> evaluate_corpus(const world::World& world,
                                                                          const EvaluationOptions& options) const {
    (void)world;
    (void)options;
    throw std::invalid_argument("this studio's robot cannot evaluate a corpus");
  }
};

// errand's own command service: its parser, its planner and the simulated home. `speed` is how
// many times faster than real time the simulation runs (0: as fast as possible).
[[nodiscard]] std::unique_ptr<CommandService> make_simulated_command_service(double speed);

}  // namespace errand::studio
