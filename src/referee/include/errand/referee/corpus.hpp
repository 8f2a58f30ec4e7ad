#pragma once
// A corpus evaluated line by line, as `errand eval run` and the studio's evaluations do: each
// JSON line (id, type, text, optionally expected frames and "ok": false for a request that must
// be asked back) parsed by the robot, refereed in a fresh simulation (evaluation.hpp), and
// turned into one record; the records tallied into the run's summary (docs/evaluation.md).
//
//   CorpusEvaluator evaluator(bench, &parser, settings);
//   auto corpus = errand::read_corpus(path, evaluator.line_shape());  // refuses a bad line
//   CorpusTally tally;
//   for (const auto& line : corpus.lines) tally.add(evaluator.evaluate(line));
//   auto summary = tally.summary(settings, seconds);

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/corpus.hpp"
#include "errand/language/parser.hpp"
#include "errand/referee/evaluation.hpp"

namespace errand::referee {

struct CorpusSettings {
  std::string faults = "none";  // as named by the user, for the summary
  std::uint64_t seed = 1;       // each line's run gets its own seed from this and its line number
  bool from_expected = false;   // act on the expected frames instead of parsing the text
  bool details = false;         // each record also carries the plan, the event log and what was said
};

// What became of one line.
struct LineOutcome {
  std::string id;
  std::string type;
  std::string text;
  bool ok = false;
  bool trivial = false;  // nothing to do in the scenario: left out of the figures
  std::string reason;
  std::string cause;        // docs/evaluation.md's cause codes ("" when solved)
  std::string judged_from;  // "expected" or "parse"
  double sim_time = -1.0;   // -1: not run
  double oracle_time = -1.0;
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();  // parse, checks, plan, events...

  // The line's record: the fields above, then `extra`'s.
  [[nodiscard]] nlohmann::ordered_json record() const;
};

class CorpusEvaluator {
 public:
  // `bench` is the robot's map, knowledge, simulation, planner and referee settings shared by
  // every line (its sink, if any, hears every run's events). `parser` may be null only with
  // `from_expected`; it must outlive the evaluator.
  CorpusEvaluator(Bench bench, const language::Parser* parser, CorpusSettings settings);
  // Its event sink (with `details`) points back at it: it stays where it was made.
  CorpusEvaluator(const CorpusEvaluator&) = delete;
  CorpusEvaluator& operator=(const CorpusEvaluator&) = delete;

  // What a line of the corpus may hold: id, type, phenomenon, text (required), ok, and expected
  // frames that are frames. read_corpus refuses any other line before a command runs.
  [[nodiscard]] static CorpusShape line_shape();

  // A line of a corpus read with line_shape(). The record carries the line's `expected` frames
  // and `seed`: judging the same frames with that seed (referee_command) sets the same scene
  // and run again.
  [[nodiscard]] LineOutcome evaluate(const CorpusLine& line);

  // The seed of a line's scenario and run.
  [[nodiscard]] std::uint64_t line_seed(std::size_t line_number) const { return settings_.seed * 1000003 + line_number; }

 private:
  LineOutcome run(LineOutcome outcome, const std::vector<language::Frame>& meant,
                  const std::vector<language::Frame>& acted_on, std::size_t line_number);

  Bench bench_;
  const language::Parser* parser_;
  CorpusSettings settings_;
  std::vector<std::string> events_;  // of the line being run, with `details`
};

// Success and times per command type, and the causes of failure, over the outcomes added.
class CorpusTally {
 public:
  struct Figures {
    std::size_t ok = 0;
    std::size_t total = 0;
    std::vector<double> times;
    std::vector<double> oracle_times;
  };

  void add(const LineOutcome& outcome);

  [[nodiscard]] const std::map<std::string, Figures>& by_type() const { return by_type_; }
  [[nodiscard]] const Figures& all() const { return all_; }
  [[nodiscard]] const std::map<std::string, std::size_t>& causes() const { return causes_; }
  [[nodiscard]] std::size_t trivial() const { return trivial_; }
  [[nodiscard]] double rate() const;  // of the lines counted (not trivial); 0 when none
  // "expected", "parse" or "expected and parse": what the lines were judged from.
  [[nodiscard]] std::string judged_from() const;

  // eval run's summary line: {"summary": true, total, ok, rate, trivial, judged_from, faults,
  // scramble, seconds, time {p50, p95, oracle_p50, oracle_p95}, by_type, causes}.
  [[nodiscard]] nlohmann::ordered_json summary(const CorpusSettings& settings, bool scramble, double seconds) const;

 private:
  std::map<std::string, Figures> by_type_;
  Figures all_;
  std::map<std::string, std::size_t> causes_;
  std::size_t trivial_ = 0;
  std::size_t lines_ = 0;
  std::size_t from_parse_ = 0;
};

// The value below which `share` of the values lie (nearest rank); 0 for none.
[[nodiscard]] double percentile(std::vector<double> values, double share);

}  // namespace errand::referee
