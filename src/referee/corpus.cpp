// A corpus line evaluated and tallied: what `errand eval run` and the studio's evaluations share
// (corpus.hpp).
#include "errand/referee/corpus.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>
#include <utility>

#include "errand/frames/json.hpp"
#include "errand/language/json.hpp"
#include "errand/planner/events.hpp"

namespace errand::referee {

namespace {

using Json = nlohmann::ordered_json;

LineOutcome failed(LineOutcome outcome, std::string cause, std::string reason) {
  if (outcome.type.empty()) outcome.type = cause == "not_understood" ? "unparsed" : cause;
  outcome.cause = std::move(cause);
  outcome.reason = std::move(reason);
  return outcome;
}

}  // namespace

Json LineOutcome::record() const {
  Json out = {{"id", id},         {"type", type},     {"text", text},
              {"ok", ok},         {"reason", reason}, {"cause", cause},
              {"judged_from", judged_from}, {"trivial", trivial}};
  out["sim_time"] = sim_time >= 0.0 ? Json(sim_time) : Json(nullptr);
  out["oracle_time"] = oracle_time >= 0.0 ? Json(oracle_time) : Json(nullptr);
  for (const auto& [key, value] : extra.items()) out[key] = value;
  return out;
}

CorpusEvaluator::CorpusEvaluator(Bench bench, const language::Parser* parser, CorpusSettings settings)
    : bench_(std::move(bench)), parser_(parser), settings_(std::move(settings)) {
  if (parser_ == nullptr && !settings_.from_expected) {
    throw std::invalid_argument("CorpusEvaluator: a parser is needed unless acting on the expected frames");
  }
  if (settings_.details) {
    // Why a command failed is in its event log: the same lines `errand run` prints.
    auto given = std::move(bench_.sink);
    bench_.sink = [this, given](const planner::PlannerEvent& event) {
      events_.push_back(planner::to_text_line(event));
      if (given) given(event);
    };
  }
}

CorpusShape CorpusEvaluator::line_shape() {
  CorpusShape shape;
  shape.fields = {{"id", FieldKind::string},         {"type", FieldKind::string}, {"phenomenon", FieldKind::string},
                  {"text", FieldKind::string, true}, {"ok", FieldKind::boolean},  {"expected", FieldKind::array}};
  shape.check = [](const nlohmann::ordered_json& entry) {
    if (!entry.contains("expected")) return;
    try {
      (void)frames::frames_from_json(entry["expected"]);
    } catch (const std::exception& error) {
      throw std::invalid_argument(std::string("bad expected frames: ") + error.what());
    }
  };
  return shape;
}

LineOutcome CorpusEvaluator::evaluate(const CorpusLine& line) {
  const std::size_t line_number = line.number;
  LineOutcome outcome;
  outcome.id = line.string("id", "line-" + std::to_string(line_number));
  outcome.type = line.string("type");
  outcome.text = line.string("text");
  // In the key order the records have always had.
  const nlohmann::json entry = line.entry;
  std::vector<language::Frame> meant, acted_on;
  if (entry.contains("expected")) meant = frames::frames_from_json(entry["expected"]);
  outcome.judged_from = entry.contains("expected") ? "expected" : "parse";
  // What a replay needs to set the same scene again (the studio's Results panel): the frames
  // meant and the seed of this line's scenario and run.
  if (entry.contains("expected")) outcome.extra["expected"] = entry["expected"];
  outcome.extra["seed"] = line_seed(line_number);
  // "ok": false: the robot must ask back ("cook dinner", "bring it to me" out of the blue). A
  // refusal is the right outcome; carrying anything out is acting on a guess.
  if (entry.contains("ok") && entry["ok"].is_boolean() && !entry["ok"].get<bool>()) {
    if (outcome.type.empty()) outcome.type = "refusal";
    if (settings_.from_expected) return failed(std::move(outcome), "setup", "a line to be refused has no frames to act on");
    auto parsed = parser_->parse(outcome.text);
    outcome.extra["parse"] = language::to_json(parsed)["steps"];
    if (parsed.ok) return failed(std::move(outcome), "misunderstood: steps", "acted on a request it should have asked back about");
    outcome.ok = true;
    outcome.reason = "asked back, as it should: " + parsed.error;
    return outcome;
  }
  if (settings_.from_expected) {
    if (!entry.contains("expected")) return failed(std::move(outcome), "setup", "no 'expected' frames");
    acted_on = meant;
  } else {
    auto parsed = parser_->parse(outcome.text);
    outcome.extra["parse"] = language::to_json(parsed)["steps"];
    if (!parsed.ok) return failed(std::move(outcome), "not_understood", "not understood: " + parsed.error);
    acted_on = parsed.steps;
    if (!entry.contains("expected")) meant = parsed.steps;
  }
  if (outcome.type.empty()) outcome.type = meant.empty() ? "empty" : meant.front().task;
  return run(std::move(outcome), meant, acted_on, line_number);
}

LineOutcome CorpusEvaluator::run(LineOutcome outcome, const std::vector<language::Frame>& meant,
                                 const std::vector<language::Frame>& acted_on, std::size_t line_number) {
  events_.clear();
  auto refereed = referee_command(bench_, meant, acted_on, line_seed(line_number));
  const auto& scenario = refereed.scenario;
  if (!scenario.problem.empty()) return failed(std::move(outcome), "setup", "referee could not set the world up: " + scenario.problem);
  if (scenario.trivial) {
    outcome.trivial = true;
    return failed(std::move(outcome), "trivial", "trivial: " + scenario.trivial_because);
  }
  const auto& verdict = *refereed.verdict;
  const auto& result = *refereed.result;
  outcome.sim_time = result.sim_time;
  outcome.oracle_time = refereed.oracle_time;
  outcome.ok = verdict.solved;
  outcome.reason = verdict.reason;
  outcome.cause = verdict.cause;
  std::size_t done = 0, total = 0;
  for (const auto& frame : verdict.frames) {
    total += frame.checked ? 1 : 0;
    done += frame.checked && frame.done ? 1 : 0;
  }
  outcome.extra["checks_passed"] = verdict.checks_passed;
  outcome.extra["frames_done"] = done;
  outcome.extra["frames_total"] = total;
  outcome.extra["checks"] = checks_json(verdict);
  outcome.extra["faults"] = verdict.faults;
  if (settings_.details) {
    Json plan = Json::array();
    for (const auto& step : result.report.steps) {
      plan.push_back(step.info.type + (step.info.location.empty() ? "" : " " + step.info.location) +
                     (step.info.object.empty() ? "" : " " + step.info.object) + " [" +
                     planner::to_string(step.outcome) + "]");
    }
    outcome.extra["plan"] = plan;
    outcome.extra["events"] = events_;
    Json said = Json::array();
    for (const auto& line : result.speech) said.push_back({{"time", line.time}, {"text", line.text}, {"to", line.addressee}});
    outcome.extra["speech"] = said;
  }
  return outcome;
}

double percentile(std::vector<double> values, double share) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  auto index = static_cast<std::size_t>(share * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

void CorpusTally::add(const LineOutcome& outcome) {
  ++lines_;
  if (outcome.judged_from == "parse") ++from_parse_;
  if (outcome.trivial) {
    ++trivial_;
    return;
  }
  for (auto* figures : {&by_type_[outcome.type], &all_}) {
    figures->total += 1;
    figures->ok += outcome.ok ? 1 : 0;
    if (outcome.sim_time >= 0.0) figures->times.push_back(outcome.sim_time);
    if (outcome.oracle_time >= 0.0) figures->oracle_times.push_back(outcome.oracle_time);
  }
  // The cause without its detail: "fault: grasp_failed" stays, "planner: not_found" stays.
  if (!outcome.ok) ++causes_[outcome.cause.empty() ? "unknown" : outcome.cause];
}

double CorpusTally::rate() const {
  return all_.total == 0 ? 0.0 : static_cast<double>(all_.ok) / static_cast<double>(all_.total);
}

std::string CorpusTally::judged_from() const {
  return from_parse_ == 0 ? "expected" : from_parse_ == lines_ ? "parse" : "expected and parse";
}

Json CorpusTally::summary(const CorpusSettings& settings, bool scramble, double seconds) const {
  auto times_of = [](const Figures& figures) {
    return Json{{"p50", percentile(figures.times, 0.5)},
                {"p95", percentile(figures.times, 0.95)},
                {"oracle_p50", percentile(figures.oracle_times, 0.5)},
                {"oracle_p95", percentile(figures.oracle_times, 0.95)}};
  };
  Json types = Json::object();
  for (const auto& [type, figures] : by_type_) {
    types[type] = {{"ok", figures.ok}, {"total", figures.total}};
    const Json times = times_of(figures);  // named: a temporary would die before the loop ran
    for (const auto& [key, value] : times.items()) types[type][key] = value;
  }
  return {{"summary", true},          {"total", all_.total},   {"ok", all_.ok},
          {"rate", rate()},           {"trivial", trivial_},   {"judged_from", judged_from()},
          {"faults", settings.faults}, {"scramble", scramble}, {"seconds", seconds},
          {"time", times_of(all_)},   {"by_type", types},      {"causes", causes_}};
}

}  // namespace errand::referee
