// What a report shows, computed from the records: the page's script only draws it.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>

#include "errand/report/report.hpp"

namespace errand::report {

namespace {

// A failing command's event log is cut to this many lines in the report (the run's own JSON has
// them all): 10 000 commands must stay a file a browser opens at once.
constexpr std::size_t events_kept = 300;
constexpr std::size_t names_listed = 12;

std::string text_of(const Json& record, const char* key) {
  if (!record.is_object()) return {};
  auto it = record.find(key);
  if (it == record.end() || it->is_null()) return {};
  if (it->is_string()) return it->get<std::string>();
  return it->dump();
}

std::optional<double> number_of(const Json& record, const char* key) {
  if (!record.is_object()) return std::nullopt;
  auto it = record.find(key);
  if (it == record.end() || !it->is_number()) return std::nullopt;
  double value = it->get<double>();
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<bool> bool_of(const Json& record, const char* key) {
  if (!record.is_object()) return std::nullopt;
  auto it = record.find(key);
  if (it == record.end() || !it->is_boolean()) return std::nullopt;
  return it->get<bool>();
}

Json value_or_null(const Json& record, const char* key) {
  if (!record.is_object()) return nullptr;
  auto it = record.find(key);
  return it == record.end() ? Json(nullptr) : *it;
}

Json number_or_null(std::optional<double> value) { return value ? Json(*value) : Json(nullptr); }

// Nearest-rank percentile of unsorted values; nullopt when there are none.
std::optional<double> percentile(std::vector<double> values, double share) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  auto rank = static_cast<std::size_t>(std::ceil(share * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::string listed(const std::set<std::string>& names) {
  std::string text;
  std::size_t shown = 0;
  for (const auto& name : names) {
    if (shown == names_listed) {
      text += ", and " + std::to_string(names.size() - shown) + " more";
      break;
    }
    text += (shown++ == 0 ? "" : ", ") + name;
  }
  return text;
}

// Ranked failure reasons: each class with the keys of its failures, most frequent first.
Json rank_reasons(const Json& failures) {
  std::map<std::string, Json> by_class;
  for (std::size_t i = 0; i < failures.size(); ++i) {
    auto& entry = by_class[failures[i]["class"].get<std::string>()];
    if (entry.is_null()) entry = Json::array();
    entry.push_back(i);
  }
  Json reasons = Json::array();
  for (auto& [name, indexes] : by_class)
    reasons.push_back({{"reason", name}, {"count", indexes.size()}, {"failures", indexes}});
  std::stable_sort(reasons.begin(), reasons.end(), [](const Json& a, const Json& b) {
    return a["count"].get<std::size_t>() > b["count"].get<std::size_t>();
  });
  return reasons;
}

Json new_model(const RunFile& run, RunKind kind) {
  Json model;
  model["kind"] = std::string(to_string(kind));
  model["source"] = run.source;
  model["notes"] = Json::array();
  for (const auto& problem : run.problems) model["notes"].push_back(problem);
  return model;
}

void add_note(Json& model, std::string note) { model["notes"].push_back(std::move(note)); }

const std::set<std::string>& run_fields() {
  static const std::set<std::string> fields = {
      "id",       "type",     "text",        "ok",          "reason",       "cause",  "judged_from",
      "trivial",  "sim_time", "oracle_time", "frames_done", "frames_total", "checks", "parse",
      "expected", "seed",     "plan",        "events",      "line",         "error"};
  return fields;
}

Json summarize_eval_run(const RunFile& run) {
  Json model = new_model(run, RunKind::eval_run);
  Json summary = nullptr;
  struct TypeTally {
    std::size_t ok = 0, total = 0;
    std::vector<double> sim, oracle;
  };
  std::map<std::string, TypeTally> types;
  Json failures = Json::array();
  Json commands = Json::array();
  std::set<std::string> extra;
  std::size_t without_type = 0, without_time = 0, without_oracle = 0, without_text = 0, without_details = 0,
              other = 0;
  std::size_t ok = 0;
  for (const auto& record : run.records) {
    if (bool_of(record, "summary").value_or(false)) {
      summary = record;
      continue;
    }
    auto passed = bool_of(record, "ok");
    if (!record.contains("id") || !passed) {
      ++other;
      continue;
    }
    for (const auto& [key, _] : record.items())
      if (!run_fields().contains(key)) extra.insert(key);
    std::string type = text_of(record, "type");
    if (type.empty()) {
      ++without_type;
      type = "(no type)";
    }
    auto sim_time = number_of(record, "sim_time");
    auto oracle_time = number_of(record, "oracle_time");
    auto& tally = types[type];
    ++tally.total;
    tally.ok += *passed ? 1 : 0;
    ok += *passed ? 1 : 0;
    if (sim_time)
      tally.sim.push_back(*sim_time);
    else
      ++without_time;
    if (oracle_time)
      tally.oracle.push_back(*oracle_time);
    else
      ++without_oracle;
    std::string id = text_of(record, "id");
    commands.push_back({{"id", id},
                        {"type", type},
                        {"ok", *passed},
                        {"text", text_of(record, "text")},
                        {"reason", text_of(record, "reason")},
                        {"cause", text_of(record, "cause")}});
    if (*passed) continue;
    if (text_of(record, "text").empty()) ++without_text;
    Json failure = {{"id", id},
                    {"type", type},
                    {"text", text_of(record, "text")},
                    {"reason", text_of(record, "reason")},
                    {"cause", text_of(record, "cause")},
                    {"class", reason_class(text_of(record, "reason"), text_of(record, "cause"))},
                    {"sim_time", number_or_null(sim_time)},
                    {"oracle_time", number_or_null(oracle_time)},
                    {"frames_done", value_or_null(record, "frames_done")},
                    {"frames_total", value_or_null(record, "frames_total")},
                    {"judged_from", value_or_null(record, "judged_from")},
                    {"checks", value_or_null(record, "checks")},
                    {"parse", value_or_null(record, "parse")},
                    {"expected", value_or_null(record, "expected")},
                    {"seed", value_or_null(record, "seed")},
                    {"plan", value_or_null(record, "plan")}};
    Json events = value_or_null(record, "events");
    if (events.is_array() && events.size() > events_kept) {
      auto total = events.size();
      events.erase(events.begin() + static_cast<std::ptrdiff_t>(events_kept), events.end());
      events.push_back("... " + std::to_string(total - events_kept) + " more lines in the run's JSON");
    }
    if (events.is_null() && failure["plan"].is_null()) ++without_details;
    failure["events"] = events;
    failures.push_back(std::move(failure));
  }
  std::size_t total = commands.size();
  model["totals"] = {{"total", total},
                     {"ok", ok},
                     {"rate", total == 0 ? 0.0 : static_cast<double>(ok) / static_cast<double>(total)}};
  const Json* summary_types =
      summary.is_object() && summary.contains("by_type") && summary["by_type"].is_object()
          ? &summary["by_type"]
          : nullptr;
  Json type_rows = Json::array();
  bool oracle_any = false;
  for (const auto& [type, tally] : types) {
    Json row = {{"type", type},
                {"ok", tally.ok},
                {"total", tally.total},
                {"rate", static_cast<double>(tally.ok) / static_cast<double>(tally.total)},
                {"p50", number_or_null(percentile(tally.sim, 0.5))},
                {"p95", number_or_null(percentile(tally.sim, 0.95))},
                {"oracle_p50", number_or_null(percentile(tally.oracle, 0.5))},
                {"oracle_p95", number_or_null(percentile(tally.oracle, 0.95))}};
    // Figures only the summary line has (records without times): taken from it.
    if (summary_types != nullptr && summary_types->contains(type)) {
      const auto& given = (*summary_types)[type];
      for (const char* key : {"p50", "p95", "oracle_p50", "oracle_p95"})
        if (row[key].is_null()) row[key] = number_or_null(number_of(given, key));
    }
    oracle_any |= !row["oracle_p50"].is_null();
    type_rows.push_back(std::move(row));
  }
  model["types"] = std::move(type_rows);
  model["has_oracle"] = oracle_any;
  model["failures"] = std::move(failures);
  model["reasons"] = rank_reasons(model["failures"]);
  model["commands"] = std::move(commands);
  model["summary"] = summary;
  if (summary.is_object()) {
    for (const char* key : {"errand_version", "faults", "seconds", "scramble", "judged_from", "trivial"})
      if (summary.contains(key)) model["run"][key] = summary[key];
    auto said_total = number_of(summary, "total");
    if (said_total && static_cast<std::size_t>(*said_total) != total) {
      add_note(model, "the summary counts " + std::to_string(static_cast<std::size_t>(*said_total)) +
                          " commands but the file has " + std::to_string(total) +
                          " command lines: some are missing; figures are from the lines present");
    }
  } else if (total > 0) {
    add_note(model,
             "no summary line: the run did not finish or the file is cut short; figures are from the " +
                 std::to_string(total) + " command lines present");
  }
  if (total == 0)
    add_note(model, "no command lines (records with \"id\" and \"ok\"): nothing to show per command");
  if (without_type > 0)
    add_note(model, std::to_string(without_type) +
                        " commands have no \"type\": they are counted under \"(no type)\"");
  if (without_time > 0 && total > 0)
    add_note(model,
             std::to_string(without_time) + " commands have no \"sim_time\": simulated time per type is " +
                 (without_time == total ? std::string("not shown") : std::string("from the others only")));
  if (without_oracle == total && total > 0)
    add_note(model, "no \"oracle_time\": simulated time is not compared with an oracle");
  if (without_text > 0)
    add_note(model,
             std::to_string(without_text) + " failing commands have no \"text\": they are listed by id");
  if (without_details > 0)
    add_note(model, std::to_string(without_details) +
                        " failing commands have no plan or event log (`eval run --details` records them)");
  if (other > 0)
    add_note(model, std::to_string(other) + " records are neither a command nor the summary: left out");
  if (!extra.empty()) add_note(model, "fields this report does not show: " + listed(extra));
  return model;
}

Json summarize_eval_parse(const RunFile& run) {
  Json model = new_model(run, RunKind::eval_parse);
  const Json* report = nullptr;
  for (const auto& record : run.records)
    if (record.contains("accuracy") || record.contains("types")) report = &record;
  if (report == nullptr) {
    add_note(model, "no eval parse report in the file");
    return model;
  }
  if (run.records.size() > 1)
    add_note(model, "the file holds " + std::to_string(run.records.size()) + " reports: the last is shown");
  auto total = number_of(*report, "total").value_or(0);
  auto passed = number_of(*report, "passed").value_or(0);
  model["totals"] = {{"total", total},
                     {"ok", passed},
                     {"rate", number_of(*report, "accuracy").value_or(total > 0 ? passed / total : 0)}};
  model["corpus"] = text_of(*report, "corpus");
  Json types = Json::array();
  if (report->contains("types") && (*report)["types"].is_object()) {
    for (const auto& [type, tally] : (*report)["types"].items()) {
      auto type_total = number_of(tally, "total").value_or(0);
      auto type_passed = number_of(tally, "passed").value_or(0);
      types.push_back(
          {{"type", type},
           {"ok", type_passed},
           {"total", type_total},
           {"rate", number_of(tally, "accuracy").value_or(type_total > 0 ? type_passed / type_total : 0)}});
    }
  } else {
    add_note(model, "no \"types\": accuracy per command type is not shown");
  }
  model["types"] = std::move(types);
  Json failures = Json::array();
  if (report->contains("failures") && (*report)["failures"].is_array()) {
    for (const auto& failure : (*report)["failures"]) {
      auto why = text_of(failure, "why");
      failures.push_back({{"id", text_of(failure, "id")},
                          {"type", text_of(failure, "type")},
                          {"text", text_of(failure, "text")},
                          {"reason", why},
                          {"class", reason_class(why)},
                          {"expected", value_or_null(failure, "expected")},
                          {"parse", value_or_null(failure, "got")}});
    }
  } else {
    add_note(model, "no \"failures\": the failing commands cannot be listed");
  }
  model["failures"] = std::move(failures);
  model["reasons"] = rank_reasons(model["failures"]);
  return model;
}

// The heard words with their confidences, as [word, confidence] pairs; anything else in the
// record's "words" is left out rather than shown as a word.
Json heard_words(const Json& failure) {
  Json words = Json::array();
  if (!failure.contains("words") || !failure["words"].is_array()) return words;
  for (const auto& word : failure["words"]) {
    if (!word.is_array() || word.size() != 2 || !word[0].is_string() || !word[1].is_number()) continue;
    words.push_back(word);
  }
  return words;
}

// How badly the spoken shapes fitted, when they were heard: eval listen writes 0 for a command
// the shapes were not heard for.
Json shapes_misfit(const Json& failure) {
  auto misfit = number_of(failure, "shapes_misfit");
  return misfit && *misfit != 0.0 ? Json(*misfit) : Json(nullptr);
}

Json summarize_eval_listen(const RunFile& run) {
  Json model = new_model(run, RunKind::eval_listen);
  Json voices = Json::array();
  Json failures = Json::array();
  double total = 0, right = 0;
  for (const auto& record : run.records) {
    if (!record.contains("voices")) continue;
    auto noise = value_or_null(record, "noise_db");
    if (record["voices"].is_object()) {
      for (const auto& [voice, tally] : record["voices"].items()) {
        Json row = {{"voice", voice}, {"noise_db", noise}};
        for (const char* key : {"commands", "frame_accuracy", "word_error_rate", "empty_results", "ask_backs",
                                "acted_on_wrong_frames", "heard_by_language_model", "to_refuse",
                                "refused_or_asked", "to_serve", "served_accuracy", "real_time_factor"})
          row[key] = number_or_null(number_of(tally, key));
        // Reports before the language model of what people say called it the fallback.
        if (row["heard_by_language_model"].is_null())
          row["heard_by_language_model"] = number_or_null(number_of(tally, "heard_by_fallback"));
        voices.push_back(std::move(row));
      }
    }
    if (record.contains("all")) {
      auto commands = number_of(record["all"], "commands").value_or(0);
      total += commands;
      right += number_of(record["all"], "frames_right")
                   .value_or(commands * number_of(record["all"], "frame_accuracy").value_or(0));
    }
    if (record.contains("failures") && record["failures"].is_array()) {
      for (const auto& failure : record["failures"]) {
        auto why = text_of(failure, "why");
        failures.push_back({{"id", text_of(failure, "id")},
                            {"voice", text_of(failure, "voice")},
                            {"noise_db", noise},
                            {"text", text_of(failure, "text")},
                            {"heard", text_of(failure, "heard")},
                            {"heard_by", text_of(failure, "heard_by")},
                            {"ask_back", text_of(failure, "ask_back")},
                            {"words", heard_words(failure)},
                            {"shapes_misfit", shapes_misfit(failure)},
                            {"reason", why},
                            {"class", reason_class(why.empty() ? "not understood" : why)}});
      }
    }
  }
  if (voices.empty()) add_note(model, "no \"voices\": WER and frame accuracy per voice are not shown");
  model["totals"] = {{"total", total}, {"ok", right}, {"rate", total > 0 ? right / total : 0.0}};
  model["voices"] = std::move(voices);
  model["failures"] = std::move(failures);
  model["reasons"] = rank_reasons(model["failures"]);
  return model;
}

// The score items of one eval gpsr test, summed by item ("understand", "solve", "interleave"...).
// eval gpsr writes them as the rulebook's sheet: a list of {item, points, possible, command,
// why}; a plain {"item": points} object is read too. Each item that lost points says why in
// `lost` ("command 3 solve 125 of 250: 50% of the command done ...").
struct GpsrItems {
  Json sums = Json::object();
  Json lost = Json::array();
};

GpsrItems gpsr_items(const Json& record) {
  GpsrItems items;
  if (!record.contains("items")) return items;
  const Json& given = record["items"];
  if (given.is_object()) {
    for (const auto& [name, value] : given.items())
      if (value.is_number()) items.sums[name] = value;
    return items;
  }
  if (!given.is_array()) return items;
  for (const auto& entry : given) {
    if (!entry.is_object() || !entry.contains("item") || !entry["item"].is_string()) continue;
    const std::string name = entry["item"].get<std::string>();
    const double points = number_of(entry, "points").value_or(0.0);
    const double possible = number_of(entry, "possible").value_or(0.0);
    items.sums[name] = (items.sums.contains(name) ? items.sums[name].get<double>() : 0.0) + points;
    if (points >= possible && points >= 0) continue;
    std::string line;
    if (auto command = number_of(entry, "command")) line = "command " + std::to_string(static_cast<int>(*command)) + " ";
    line += name + " " + std::to_string(static_cast<int>(points));
    if (possible > 0) line += " of " + std::to_string(static_cast<int>(possible));
    if (entry.contains("why") && entry["why"].is_string()) line += ": " + entry["why"].get<std::string>();
    items.lost.push_back(line);
  }
  return items;
}

// The commands of a test as their texts when eval gpsr recorded them as objects.
Json gpsr_commands(const Json& record) {
  Json commands = value_or_null(record, "commands");
  if (!commands.is_array()) return commands;
  Json texts = Json::array();
  for (const auto& command : commands)
    texts.push_back(command.is_object() && command.contains("text") ? command["text"] : command);
  return texts;
}

// Adds a test's lost points per item (what its sheet could have given and did not, penalties
// included) to `lost`.
void count_lost_points(const Json& record, std::map<std::string, std::pair<double, std::size_t>>& lost) {
  if (!record.contains("items") || !record["items"].is_array()) return;
  std::map<std::string, double> of_this_test;
  for (const auto& entry : record["items"]) {
    if (!entry.is_object() || !entry.contains("item") || !entry["item"].is_string()) continue;
    const double points = number_of(entry, "points").value_or(0.0);
    const double possible = number_of(entry, "possible").value_or(0.0);
    const double missing = possible - points;
    if (missing > 0) of_this_test[entry["item"].get<std::string>()] += missing;
  }
  for (const auto& [item, points] : of_this_test) {
    lost[item].first += points;
    lost[item].second += 1;
  }
}

Json summarize_eval_gpsr(const RunFile& run) {
  Json model = new_model(run, RunKind::eval_gpsr);
  Json tests = Json::array();
  Json summary = nullptr;
  std::vector<double> scores;
  std::vector<std::string> item_names;
  std::map<std::string, std::pair<double, std::size_t>> lost_by_item;  // points lost, tests losing them
  std::size_t without_score = 0;
  for (const auto& record : run.records) {
    if (bool_of(record, "summary").value_or(false)) {
      summary = record;
      continue;
    }
    if (!record.contains("test")) continue;
    auto score = number_of(record, "score");
    if (score)
      scores.push_back(*score);
    else
      ++without_score;
    auto items = gpsr_items(record);
    for (const auto& [name, _] : items.sums.items())
      if (std::find(item_names.begin(), item_names.end(), name) == item_names.end())
        item_names.push_back(name);
    count_lost_points(record, lost_by_item);
    tests.push_back({{"test", record["test"]},
                     {"score", number_or_null(score)},
                     {"items", items.sums},
                     {"lost", items.lost},
                     {"commands", gpsr_commands(record)},
                     {"order", value_or_null(record, "order")},
                     {"interleaved", value_or_null(record, "interleaved")},
                     {"sim_time", number_or_null(number_of(record, "sim_time"))}});
  }
  Json lost = Json::array();
  for (const auto& [item, figures] : lost_by_item)
    lost.push_back({{"item", item}, {"points", figures.first}, {"tests", figures.second}});
  std::sort(lost.begin(), lost.end(),
            [](const Json& a, const Json& b) { return a["points"].get<double>() > b["points"].get<double>(); });
  model["points_lost"] = std::move(lost);
  double mean = 0;
  for (double s : scores) mean += s;
  if (!scores.empty()) mean /= static_cast<double>(scores.size());
  model["scores"] = {
      {"tests", tests.size()},
      {"mean", scores.empty() ? Json(nullptr) : Json(mean)},
      {"p10", number_or_null(percentile(scores, 0.1))},
      {"worst", scores.empty() ? Json(nullptr) : Json(*std::min_element(scores.begin(), scores.end()))},
      {"best", scores.empty() ? Json(nullptr) : Json(*std::max_element(scores.begin(), scores.end()))},
      {"max_possible", number_or_null(number_of(summary, "max_possible"))}};
  model["tests"] = std::move(tests);
  model["item_names"] = item_names;
  model["summary"] = summary;
  if (summary.is_null())
    add_note(model,
             "no summary line: the run did not finish or the file is cut short; figures are from the tests "
             "present");
  if (summary.is_object() && !number_of(summary, "max_possible"))
    add_note(model, "no \"max_possible\" in the summary: scores are not shown against the maximum");
  if (without_score > 0)
    add_note(model, std::to_string(without_score) + " tests have no \"score\": left out of the distribution");
  return model;
}

}  // namespace

std::string reason_class(std::string_view reason_view, std::string_view cause) {
  if (!cause.empty()) return std::string(cause.substr(0, 120));
  // The start of a reason says its class; std::regex recurses per character, so a reason of
  // any length must not reach it whole.
  std::string reason(reason_view.substr(0, 300));
  if (reason.empty()) return "(no reason given)";
  auto starts = [&](std::string_view prefix) { return reason.rfind(prefix, 0) == 0; };
  if (starts("not understood")) return "not understood";
  if (starts("referee could not set the world up")) return "referee could not set the world up";
  if (starts("reported done, but ")) {
    if (reason.find("expected the robot to say") != std::string::npos)
      return "reported done, but did not say what was asked";
    if (reason.find("expected the robot to hold") != std::string::npos)
      return "reported done, but does not hold what was asked";
    if (reason.find(" handed to ") != std::string::npos) return "reported done, but did not hand it over";
    if (reason.find(" taken to ") != std::string::npos) return "reported done, but the person is not there";
    return "reported done, but the world is not as asked";
  }
  // eval parse / eval listen: "[2].object: expected \"cup\", got \"mug\"", "missing 'to' ...".
  static const std::regex mismatch(
      R"(^((?:\[\d+\]\.)?)([A-Za-z_][\w.]*?)?\.?:? ?(expected|missing) ('[^']*'|\S+)?.*)");
  std::smatch match;
  if (reason.find("items, got") != std::string::npos) return "wrong number of task frames";
  if (std::regex_match(reason, match, mismatch)) {
    std::string field = match[2].str();
    field = std::regex_replace(field, std::regex(R"(\[\d+\]\.?)"), "");
    if (match[3] == "missing") return "missing " + match[4].str();
    if (!field.empty()) return "wrong " + field;
  }
  // The planner's first failing frame: "<what the frame said>: <outcome> (<message>)".
  static const std::regex outcome(R"(^.*: ([a-z_]+) \(.*\)$)");
  if (std::regex_match(reason, match, outcome)) return "not carried out: " + match[1].str();
  // Otherwise the reason without what it names in quotes, cut to a readable length.
  auto general = std::regex_replace(reason, std::regex(R"('[^']*'|"[^"]*")"), "'…'");
  if (general.size() > 80) general = general.substr(0, 77) + "...";
  return general;
}

Json summarize(const RunFile& run) {
  switch (detect_kind(run)) {
    case RunKind::eval_run:
      return summarize_eval_run(run);
    case RunKind::eval_parse:
      return summarize_eval_parse(run);
    case RunKind::eval_listen:
      return summarize_eval_listen(run);
    case RunKind::eval_gpsr:
      return summarize_eval_gpsr(run);
    case RunKind::unknown:
      break;
  }
  Json model = new_model(run, RunKind::unknown);
  std::set<std::string> fields;
  for (const auto& record : run.records)
    for (const auto& [key, _] : record.items()) fields.insert(key);
  add_note(model, std::to_string(run.records.size()) +
                      " records that no errand eval command writes (not eval run, parse, listen or gpsr): "
                      "nothing can be shown" +
                      (fields.empty() ? std::string() : "; their fields: " + listed(fields)));
  return model;
}

}  // namespace errand::report
