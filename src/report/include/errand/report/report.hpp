#pragma once
// Evaluation reports people can read: the JSON an `errand eval ...` run writes (eval run, eval
// parse, eval listen, eval gpsr) turned into one self-contained HTML file (charts, ranked failure
// reasons, each failing command with its text, parse, plan and event log), and two runs compared
// command by command (`errand eval compare`).
//
// Reading is forgiving on purpose: a run file may be cut short (the run was stopped), come from
// another version of errand, or carry fields this one does not know. Whatever can be read is
// shown; what cannot is said in the report's notes, never dropped silently.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace errand::report {

using Json = nlohmann::ordered_json;

enum class RunKind { eval_run, eval_parse, eval_listen, eval_gpsr, unknown };
[[nodiscard]] std::string_view to_string(RunKind kind);

// Every JSON value of a run file, in order, and what could not be read.
struct RunFile {
  std::string source;  // the path (or a label) the records came from
  std::vector<Json> records;
  std::vector<std::string> problems;  // "line 38: not JSON (...)": shown in the report's notes
};

// JSON lines (eval run, eval gpsr) or one JSON document over many lines (eval parse --json and
// eval listen --json print one indented object). Never throws on content; throws
// errand::LoadError when the file cannot be opened.
[[nodiscard]] RunFile read_run(const std::filesystem::path& path);
[[nodiscard]] RunFile parse_run(std::string_view text, std::string source);

// Which command wrote the records, told from their fields.
[[nodiscard]] RunKind detect_kind(const RunFile& run);

// The class a failure reason is ranked under: the referee's cause code when the record has one,
// else the reason with the names of things taken out ("not understood", "reported done, but
// did not say what was asked", "not carried out: failed"...).
[[nodiscard]] std::string reason_class(std::string_view reason, std::string_view cause = {});

// What the report page shows for one run, computed here: {"kind", "source", "notes": [...],
// and per kind "types", "reasons", "failures", "tests", "voices", ...}. See docs/evaluation.md.
[[nodiscard]] Json summarize(const RunFile& run);

// Two runs side by side: per type, and command by command what got better and what got worse,
// and the commands only one of them has.
[[nodiscard]] Json compare(const RunFile& a, const RunFile& b);

// The report as one HTML file with its data, styles and scripts (Chart.js) inline: it opens from
// disk with no network.
[[nodiscard]] std::string render_html(const Json& model);

// True when this errand was built with the report page's script (web/node_modules present);
// without it a report only says how to get it.
[[nodiscard]] bool has_page_script();

// Collects the records a run prints and writes its report at the end; a recorder with an empty
// path does nothing, so a command can hold one unconditionally:
//
//   errand::report::RunRecorder report(options.report);
//   report.add(line);            // every record, the summary too
//   report.write();              // throws std::system_error naming the file when it cannot
class RunRecorder {
 public:
  explicit RunRecorder(std::filesystem::path path, std::string source = {});
  [[nodiscard]] bool enabled() const { return !path_.empty(); }
  void add(const Json& record);
  void add(const nlohmann::json& record);
  void write() const;

 private:
  std::filesystem::path path_;
  RunFile run_;
};

// Writes the HTML of `model` to `path` (atomically).
void write_report(const std::filesystem::path& path, const Json& model);

}  // namespace errand::report
