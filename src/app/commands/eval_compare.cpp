// `errand eval compare A.jsonl B.jsonl`: two evaluation runs side by side, command by command
// (what got better, what got worse, the commands only one run has), as text or an HTML report;
// `errand eval report RUN.jsonl -o RUN.html`: the HTML report of a run written earlier.
// Both read any eval run / parse / listen / gpsr output, also one cut short or from another
// errand version: the report says what it cannot show (docs/evaluation.md).
//
//   errand eval compare baseline.jsonl new-config.jsonl --report compare.html
//   errand eval report run.jsonl -o run.html
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>

#include "command_errors.hpp"
#include "command_registry.hpp"
#include "errand/report/report.hpp"

namespace {

using errand::report::Json;

struct CompareOptions {
  std::string a, b;
  std::string report;
  bool json = false;
  std::size_t listed = 20;
};

std::string totals_line(const Json& side) {
  const auto& totals = side["totals"];
  if (!totals.is_object()) return side["source"].get<std::string>();
  char text[128];
  std::snprintf(text, sizeof text, " (%g of %g, %.1f%%)", totals.value("ok", 0.0), totals.value("total", 0.0),
                100.0 * totals.value("rate", 0.0));
  return side["source"].get<std::string>() + text;
}

std::string outcome_of(const Json& item) {
  if (!item.is_object()) return "not listed";
  if (item.contains("score") && item["score"].is_number()) return item["score"].dump();
  if (item.value("ok", false)) return "ok";
  auto reason = item.value("reason", "");
  return reason.empty() ? item.value("class", std::string("failed")) : reason;
}

void print_rows(const char* title, const Json& rows, std::size_t listed) {
  std::printf("\n%s (%zu)%s\n", title, rows.size(), rows.size() > listed ? ", the first listed:" : "");
  std::size_t shown = 0;
  for (const auto& row : rows) {
    if (shown++ == listed) break;
    std::string text = row.value("text", "");
    std::printf("  %s%s%s\n    A: %s\n    B: %s\n", row["id"].get<std::string>().c_str(),
                text.empty() ? "" : ": ", text.c_str(), outcome_of(row["a"]).c_str(),
                outcome_of(row["b"]).c_str());
  }
}

void print_only(const char* title, const Json& items, std::size_t listed) {
  if (items.empty()) return;
  std::printf("\n%s (%zu)\n", title, items.size());
  std::size_t shown = 0;
  for (const auto& item : items) {
    if (shown++ == listed) {
      std::printf("  ...\n");
      break;
    }
    std::printf("  %s %s\n", item["id"].get<std::string>().c_str(), item.value("text", "").c_str());
  }
}

int run_compare(const CompareOptions& o) {
  auto model = errand::report::compare(errand::report::read_run(o.a), errand::report::read_run(o.b));
  if (!o.report.empty()) {
    errand::report::write_report(o.report, model);
    spdlog::info("report: {}", o.report);
  }
  if (o.json) {
    std::printf("%s\n", model.dump(-1, ' ', false, Json::error_handler_t::replace).c_str());
    return 0;
  }
  std::printf("%s compared\n  A: %s\n  B: %s\n", model["of"].get<std::string>().c_str(),
              totals_line(model["a"]).c_str(), totals_line(model["b"]).c_str());
  for (const auto& note : model["notes"]) std::printf("  note: %s\n", note.get<std::string>().c_str());
  for (const char* side : {"a", "b"})
    for (const auto& note : model[side]["notes"])
      std::printf("  note (%s): %s\n", side, note.get<std::string>().c_str());
  if (!model["types"].empty()) {
    std::printf("\n%-32s %8s %8s %8s\n", "type", "A", "B", "change");
    for (const auto& row : model["types"]) {
      auto rate = [](const Json& side) { return side.is_object() ? side.value("rate", 0.0) * 100.0 : -1.0; };
      double a = rate(row["a"]), b = rate(row["b"]);
      auto cell = [](const char* format, double value) {
        char text[32];
        std::snprintf(text, sizeof text, format, value);
        return std::string(text);
      };
      std::printf("%-32s %8s %8s %8s\n", row["type"].get<std::string>().c_str(),
                  a < 0 ? "-" : cell("%.1f%%", a).c_str(), b < 0 ? "-" : cell("%.1f%%", b).c_str(),
                  a < 0 || b < 0 ? "" : cell("%+.1f", b - a).c_str());
    }
  }
  print_rows("got worse", model["worse"], o.listed);
  print_rows("got better", model["better"], o.listed);
  if (!model["changed"].empty())
    print_rows("failing in both, for another reason", model["changed"], o.listed);
  print_only("only in A", model["only_a"], o.listed);
  print_only("only in B", model["only_b"], o.listed);
  return 0;
}

void setup(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<CompareOptions>();
  auto& eval = errand::app::eval_group(root);
  auto* command = eval.add_subcommand(
      "compare", "Compare two evaluation runs command by command: what got better, what got worse");
  command->add_option("a", options->a, "The first run (JSON of eval run / parse / listen / gpsr --json)")
      ->required();
  command->add_option("b", options->b, "The second run, of the same kind")->required();
  command->add_option("--report", options->report,
                      "Also write the comparison as one self-contained HTML file");
  command->add_option("--list", options->listed, "How many commands each list shows (default 20)");
  command->add_flag("--json", options->json, "Print the comparison as JSON");
  command->callback(
      [options, &exit_code] { errand::app::guarded(exit_code, [&] { return run_compare(*options); }); });

  auto report_input = std::make_shared<std::string>();
  auto report_output = std::make_shared<std::string>();
  auto* report = eval.add_subcommand("report", "Write the HTML report of an evaluation run saved as JSON");
  report->add_option("run", *report_input, "The run (JSON of eval run / parse / listen / gpsr --json)")
      ->required();
  report->add_option("-o,--output", *report_output, "The HTML file to write")->required();
  report->callback([report_input, report_output, &exit_code] {
    errand::app::guarded(exit_code, [&] {
      auto model = errand::report::summarize(errand::report::read_run(*report_input));
      errand::report::write_report(*report_output, model);
      for (const auto& note : model["notes"]) spdlog::info("note: {}", note.get<std::string>());
      return model["kind"] == "unknown" ? 2 : 0;
    });
  });
}

}  // namespace

ERRAND_COMMAND(eval_compare, setup);
