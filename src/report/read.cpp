// Reading run files: JSON lines, or one JSON document, whatever state they are in.
#include <fstream>
#include <sstream>

#include "errand/common/error.hpp"
#include "errand/report/report.hpp"

namespace errand::report {

namespace {

constexpr std::size_t problems_listed = 20;

void note(RunFile& run, std::size_t& skipped, std::string problem) {
  if (run.problems.size() < problems_listed) {
    run.problems.push_back(std::move(problem));
  } else {
    ++skipped;
  }
}

bool has(const Json& record, const char* key) { return record.is_object() && record.contains(key); }

}  // namespace

std::string_view to_string(RunKind kind) {
  switch (kind) {
    case RunKind::eval_run:
      return "eval run";
    case RunKind::eval_parse:
      return "eval parse";
    case RunKind::eval_listen:
      return "eval listen";
    case RunKind::eval_gpsr:
      return "eval gpsr";
    case RunKind::unknown:
      break;
  }
  return "unknown";
}

RunFile parse_run(std::string_view text, std::string source) {
  RunFile run;
  run.source = std::move(source);
  auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) {
    run.problems.push_back("the file is empty");
    return run;
  }
  // One document (eval parse --json, eval listen --json): the whole text parses as one value.
  auto whole = Json::parse(text, nullptr, false);
  if (!whole.is_discarded() && (whole.is_object() || whole.is_array())) {
    if (whole.is_array()) {
      std::size_t others = 0;
      for (auto& value : whole) {
        if (value.is_object())
          run.records.push_back(std::move(value));
        else
          ++others;
      }
      if (others > 0)
        run.problems.push_back(std::to_string(others) +
                               " items of the file's list are not objects, left out");
    } else {
      run.records.push_back(std::move(whole));
    }
    return run;
  }
  std::size_t skipped = 0;
  std::size_t number = 0;
  std::size_t start = 0;
  std::size_t bad = 0;
  std::size_t lines = 0;
  std::size_t last_bad = 0;
  while (start <= text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    auto line = text.substr(start, end - start);
    ++number;
    start = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) {
      if (end == text.size()) break;
      continue;
    }
    ++lines;
    auto record = Json::parse(line, nullptr, false);
    if (record.is_discarded()) {
      ++bad;
      last_bad = number;
      note(run, skipped,
           "line " + std::to_string(number) + ": not JSON (" + std::to_string(line.size()) +
               " characters), left out");
    } else if (!record.is_object()) {
      note(run, skipped,
           "line " + std::to_string(number) + ": a JSON " + std::string(record.type_name()) +
               ", not an object, left out");
    } else {
      run.records.push_back(std::move(record));
    }
    if (end == text.size()) break;
  }
  if (skipped > 0)
    run.problems.push_back("and " + std::to_string(skipped) + " more lines that could not be read");
  if (bad > 0 && last_bad == number && text.back() != '\n') {
    run.problems.push_back("the last line is cut short: the run was stopped or the file is truncated");
  }
  if (run.records.empty() && text[first] == '{' && lines > 1) {
    // A document over many lines that does not parse: say where it broke.
    try {
      auto ignored = Json::parse(text);
      (void)ignored;
    } catch (const Json::parse_error& error) {
      run.problems.push_back("the file is one JSON document that cannot be read past byte " +
                             std::to_string(error.byte) + " (cut short or damaged)");
    } catch (const Json::exception& error) {
      run.problems.push_back(std::string("the file is one JSON document that cannot be read: ") + error.what());
    }
  }
  return run;
}

RunFile read_run(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LoadError({path.string(), 0, 0}, "cannot read the run file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_run(text.str(), path.string());
}

RunKind detect_kind(const RunFile& run) {
  std::size_t run_lines = 0, gpsr_lines = 0;
  for (const auto& record : run.records) {
    if (has(record, "voices") || (has(record, "all") && has(record["all"], "word_error_rate")))
      return RunKind::eval_listen;
    if (has(record, "accuracy") && (has(record, "types") || has(record, "failures")))
      return RunKind::eval_parse;
    if (has(record, "test") && (has(record, "score") || has(record, "items"))) ++gpsr_lines;
    if (has(record, "summary") && (has(record, "max_possible") || has(record, "p10"))) ++gpsr_lines;
    if (has(record, "id") && has(record, "ok")) ++run_lines;
    if (has(record, "summary") && has(record, "by_type")) ++run_lines;
  }
  if (gpsr_lines > 0 && gpsr_lines >= run_lines) return RunKind::eval_gpsr;
  if (run_lines > 0) return RunKind::eval_run;
  return RunKind::unknown;
}

}  // namespace errand::report
