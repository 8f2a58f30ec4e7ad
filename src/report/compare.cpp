// Two runs side by side, command by command.
#include <map>
#include <stdexcept>

#include "errand/report/report.hpp"

namespace errand::report {

namespace {

// One command (or GPSR test) of a run, as far as the run file tells.
struct Item {
  std::string id;
  Json entry;  // {id, type, text, ok, reason, class, score?}
};

std::string key_text(const Json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::vector<Item> items_of(const Json& model, RunKind kind) {
  std::vector<Item> items;
  auto add = [&](std::string key, Json entry) { items.push_back({std::move(key), std::move(entry)}); };
  if (kind == RunKind::eval_run) {
    for (const auto& command : model["commands"]) {
      Json entry = command;
      entry["class"] = command["ok"].get<bool>()
                           ? ""
                           : reason_class(command.value("reason", ""), command.value("cause", ""));
      add(command["id"].get<std::string>(), std::move(entry));
    }
  } else if (kind == RunKind::eval_gpsr) {
    for (const auto& test : model["tests"]) {
      Json entry = {{"id", "test " + key_text(test["test"])},
                    {"type", "gpsr test"},
                    {"text", ""},
                    {"score", test["score"]},
                    {"items", test["items"]}};
      add("test " + key_text(test["test"]), std::move(entry));
    }
  } else {
    // eval parse and eval listen list only their failures.
    for (const auto& failure : model.value("failures", Json::array())) {
      std::string key = failure.value("id", "");
      if (failure.contains("voice")) key += " (" + failure.value("voice", "") + ")";
      Json entry = {
          {"id", key},   {"type", failure.value("type", "")},     {"text", failure.value("text", "")},
          {"ok", false}, {"reason", failure.value("reason", "")}, {"class", failure.value("class", "")}};
      add(key, std::move(entry));
    }
  }
  // An id a run repeats (a corpus with a duplicate line) is told apart by its turn, the same way
  // in both runs.
  std::map<std::string, std::size_t> seen;
  for (auto& item : items) {
    auto turn = ++seen[item.id];
    if (turn > 1) {
      item.id += " (" + std::to_string(turn) + ")";
      item.entry["id"] = item.id;
    }
  }
  return items;
}

Json side(const Json& model) {
  return {{"source", model["source"]},
          {"totals", model.value("totals", Json(nullptr))},
          {"notes", model["notes"]},
          {"run", model.value("run", Json(nullptr))}};
}

Json type_rows(const Json& a, const Json& b) {
  std::map<std::string, std::pair<Json, Json>> rows;
  for (const auto& row : a.value("types", Json::array())) rows[row["type"].get<std::string>()].first = row;
  for (const auto& row : b.value("types", Json::array())) rows[row["type"].get<std::string>()].second = row;
  Json out = Json::array();
  for (auto& [type, pair] : rows) out.push_back({{"type", type}, {"a", pair.first}, {"b", pair.second}});
  return out;
}

}  // namespace

Json compare(const RunFile& run_a, const RunFile& run_b) {
  auto kind = detect_kind(run_a);
  auto kind_b = detect_kind(run_b);
  if (kind == RunKind::unknown || kind_b == RunKind::unknown) {
    throw std::invalid_argument(
        (kind == RunKind::unknown ? run_a.source : run_b.source) +
        " holds no records of an errand eval command (eval run, parse, listen or gpsr)");
  }
  if (kind != kind_b) {
    throw std::invalid_argument(run_a.source + " is an " + std::string(to_string(kind)) + " run and " +
                                run_b.source + " an " + std::string(to_string(kind_b)) +
                                " run: only runs of one kind compare command by command");
  }
  Json a = summarize(run_a);
  Json b = summarize(run_b);
  Json model;
  model["kind"] = "compare";
  model["of"] = std::string(to_string(kind));
  model["a"] = side(a);
  model["b"] = side(b);
  model["notes"] = Json::array();
  model["types"] = type_rows(a, b);
  auto items_a = items_of(a, kind);
  auto items_b = items_of(b, kind);
  std::map<std::string, const Json*> in_b;
  for (const auto& item : items_b) in_b[item.id] = &item.entry;
  std::map<std::string, const Json*> in_a;
  for (const auto& item : items_a) in_a[item.id] = &item.entry;
  Json better = Json::array(), worse = Json::array(), changed = Json::array(), only_a = Json::array(),
       only_b = Json::array();
  std::size_t shared = 0, other_text = 0;
  bool scored = kind == RunKind::eval_gpsr;
  bool failures_only = kind == RunKind::eval_parse || kind == RunKind::eval_listen;
  for (const auto& item : items_a) {
    auto found = in_b.find(item.id);
    if (found == in_b.end()) {
      if (failures_only) {
        // Failing in A and not listed in B: passed in B, when both ran over one corpus.
        better.push_back({{"id", item.id},
                          {"type", item.entry["type"]},
                          {"text", item.entry["text"]},
                          {"a", item.entry},
                          {"b", nullptr}});
      } else {
        only_a.push_back(item.entry);
      }
      continue;
    }
    ++shared;
    const Json& other = *found->second;
    if (item.entry.value("text", "") != other.value("text", "")) ++other_text;
    Json row = {{"id", item.id},
                {"type", other.value("type", item.entry.value("type", ""))},
                {"text", other.value("text", item.entry.value("text", ""))},
                {"a", item.entry},
                {"b", other}};
    if (scored) {
      double score_a = item.entry["score"].is_number() ? item.entry["score"].get<double>() : 0.0;
      double score_b = other["score"].is_number() ? other["score"].get<double>() : 0.0;
      row["change"] = score_b - score_a;
      if (score_b > score_a)
        better.push_back(std::move(row));
      else if (score_b < score_a)
        worse.push_back(std::move(row));
      continue;
    }
    bool ok_a = item.entry.value("ok", false), ok_b = other.value("ok", false);
    if (!ok_a && ok_b)
      better.push_back(std::move(row));
    else if (ok_a && !ok_b)
      worse.push_back(std::move(row));
    else if (!ok_a && !ok_b && item.entry.value("class", "") != other.value("class", ""))
      changed.push_back(std::move(row));
  }
  for (const auto& item : items_b) {
    if (in_a.contains(item.id)) continue;
    if (failures_only) {
      worse.push_back({{"id", item.id},
                       {"type", item.entry["type"]},
                       {"text", item.entry["text"]},
                       {"a", nullptr},
                       {"b", item.entry}});
    } else {
      only_b.push_back(item.entry);
    }
  }
  model["better"] = std::move(better);
  model["worse"] = std::move(worse);
  model["changed"] = std::move(changed);
  model["only_a"] = std::move(only_a);
  model["only_b"] = std::move(only_b);
  model["shared"] = shared;
  auto& notes = model["notes"];
  if (failures_only) {
    notes.push_back(
        std::string(to_string(kind)) +
        " files list only the commands that failed: a command failing in one run and "
        "not the other is counted as fixed or broken, which holds when both ran over the same corpus");
    auto total_a = a.value("totals", Json::object()).value("total", 0.0);
    auto total_b = b.value("totals", Json::object()).value("total", 0.0);
    if (total_a != total_b) {
      notes.push_back(
          "the runs counted different numbers of commands (" + Json(total_a).dump() + " and " +
          Json(total_b).dump() +
          "): they may not share a corpus, so fixed and broken can also be commands only one of them ran");
    }
  }
  if (!model["only_a"].empty() || !model["only_b"].empty()) {
    notes.push_back("the runs do not share all their commands: " + std::to_string(model["only_a"].size()) +
                    " only in A, " + std::to_string(model["only_b"].size()) +
                    " only in B (listed below), compared over the " + std::to_string(shared) + " they share");
  }
  if (other_text > 0) {
    notes.push_back(std::to_string(other_text) +
                    " commands share an id but not their text: they are compared by id");
  }
  if (kind == RunKind::eval_listen) {
    model["voices"] = {{"a", a["voices"]}, {"b", b["voices"]}};
  }
  if (kind == RunKind::eval_gpsr) {
    model["scores"] = {{"a", a["scores"]}, {"b", b["scores"]}};
  }
  return model;
}

}  // namespace errand::report
