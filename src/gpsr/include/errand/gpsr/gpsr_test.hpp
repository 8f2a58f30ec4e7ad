#pragma once
// One RoboCup@Home GPSR test on the simulated robot (`errand eval gpsr`, docs/gpsr-test.md): the
// robot enters through the entrance door, drives to the instruction point, asks for its three
// commands (consecutively or one by one), hears them (asking for a rephrasing when it did not
// understand), repeats them and shows its plan, carries them out (interleaved when that saves
// time) and returns to the instruction point. A referee sets the world up from each command's
// expected frames and judges what was done; the 2026 score sheet scores it.
//
// What the robot hears goes through a FrontEnd (text straight into the parser, or speech through
// the voice front end); what the referee does is a Judge, so that the referee of `errand eval
// run` judges GPSR tests the same way it judges single commands.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "errand/gpsr/score_sheet.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/language/frame.hpp"
#include "errand/language/parser.hpp"
#include "errand/planner/config.hpp"
#include "errand/sim/simulated_robot.hpp"
#include "errand/simulation/simulation_run.hpp"
#include "errand/world/world.hpp"

namespace errand::gpsr {

// A command of a GPSR corpus: the generator's text, up to three rewordings (simpler each) the
// operator says when the robot asks for a rephrasing, and the frames it means.
struct GpsrCommand {
  std::string id;
  std::string type;
  std::string text;
  std::vector<std::string> rephrasings;
  std::vector<language::Frame> expected;
};

// Reads JSON lines {id, type, text, expected, [rephrasings]}. Throws errand::LoadError naming the
// file and line for a line that is not JSON, has no text, or has no expected frames, and when
// fewer than three lines are usable.
[[nodiscard]] std::vector<GpsrCommand> load_gpsr_corpus(const std::filesystem::path& file);

// One try at hearing a command.
struct Attempt {
  language::ParseResult parse;
  bool ask_back = false;  // the robot would ask instead of acting (asks for a rephrasing)
  // The robot asks "Did you say the sponge?" before acting: the operator says yes when what it
  // understood is what was meant, else the robot asks for a rephrasing.
  bool confirm = false;
  std::string heard;  // the words heard ("" for text)
};

class FrontEnd {
 public:
  virtual ~FrontEnd() = default;
  virtual Attempt hear(const std::string& text, std::uint64_t seed) = 0;
  // True when the text goes in without speech recognition (the bypass penalty applies).
  [[nodiscard]] virtual bool bypasses_speech() const = 0;
};

// Straight into the parser.
class TextFrontEnd final : public FrontEnd {
 public:
  explicit TextFrontEnd(const language::Parser& parser) : parser_(parser) {}
  Attempt hear(const std::string& text, std::uint64_t seed) override;
  [[nodiscard]] bool bypasses_speech() const override { return true; }

 private:
  const language::Parser& parser_;
};

// What a referee set up for the commands of a test.
struct Scenario {
  virtual ~Scenario() = default;
  world::World truth;
  std::vector<std::string> heard;  // what people say when the robot listens (answers)
  std::string problem;             // non-empty: the world could not be set up, and why
  // Where the referee has the operator wait (the instruction point when none is announced).
  std::optional<world::Pose2D> start_pose;
  // Where each command's frames begin in the expected frames of the test: the judge holds each
  // command's checks in its own order, not the three commands in the order they were given.
  std::vector<std::size_t> command_starts;
};

struct FrameCheck {
  bool done = false;
  bool checked = true;  // false: nothing could be checked for this frame (left out of the share)
  std::string failure;  // why not, when not done
};

class Judge {
 public:
  virtual ~Judge() = default;
  // Sets the world up for the expected frames of all of a test's commands, one after another
  // (the arena is set up for every command, whatever the robot will understand).
  virtual std::unique_ptr<Scenario> set_up(const std::vector<language::Frame>& expected,
                                           std::uint64_t seed) = 0;
  // One check per expected frame.
  virtual std::vector<FrameCheck> judge(const Scenario& scenario,
                                        const std::vector<language::Frame>& expected,
                                        const std::vector<language::Frame>& acted_on,
                                        const simulation::SimulationResult& result) = 0;
};

struct GpsrOptions {
  Delivery delivery = Delivery::consecutive;  // how the robot asks for its commands
  bool interleave = true;                     // let the planner interleave consecutive commands
  std::string instruction_point;              // a room or location; "" lets the referee pick one per test
  ScoreRules rules;
  sim::SimOptions sim;
  planner::PlannerConfig planner;
  double words_per_second = 2.5;  // the operator's and the robot's speaking rate
  double plan_seconds = 4.0;      // showing the plan
  double door_seconds = 2.0;      // the door opening before the robot may move
  bool custom_operator = false;
  // Also run the same commands one by one on the same world when the robot did not interleave
  // (for the time saved; the bonus needs it only when it did).
  bool measure_one_by_one = false;
  // Hears the events of the robot's run (not of the one-by-one measurement): `eval gpsr --trace`.
  planner::EventSink sink;
};

struct CommandResult {
  const GpsrCommand* command = nullptr;
  std::string text_acted_on;  // the wording the robot understood in the end
  std::vector<language::Frame> acted_on;
  CommandOutcome outcome;
  std::size_t frames_done = 0;
  std::size_t frames_checked = 0;  // the expected frames the referee could check
  bool ran_out_of_time = false;
};

struct TestResult {
  std::string instruction_point;
  std::vector<CommandResult> commands;
  ScoreSheet sheet;
  Delivery delivery = Delivery::consecutive;
  bool interleaved = false;
  std::string order;             // the schedule the robot ran ("1.1 grab, 2.1 find_person, ...")
  double entry_time = 0.0;       // door to instruction point
  double listening_time = 0.0;   // hearing, repeating, showing the plans
  double run_time = 0.0;         // carrying the commands out and returning
  double sim_time = 0.0;         // the whole test
  double one_by_one_time = 0.0;  // the same commands one by one (measured when interleaved)
  bool time_ran_out = false;
  std::string problem;  // the test could not be run at all, and why
};

// The rooms and locations an instruction point may be: the world's rooms.
[[nodiscard]] std::vector<std::string> instruction_points(const world::World& map);

// Runs one test. Throws std::invalid_argument for an unknown instruction point.
[[nodiscard]] TestResult run_gpsr_test(const world::World& map,
                                       std::shared_ptr<const knowledge::KnowledgeBase> knowledge,
                                       const std::vector<const GpsrCommand*>& commands, FrontEnd& front_end,
                                       Judge& judge, const GpsrOptions& options, std::uint64_t seed);

// The test as one JSON object: score, its items, times, and per command what happened.
[[nodiscard]] nlohmann::ordered_json to_json(const TestResult& result);
// The score table of one test, for a person.
[[nodiscard]] std::string to_table(const TestResult& result, std::size_t test_number);

}  // namespace errand::gpsr
