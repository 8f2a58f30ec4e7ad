// `errand parse` and `errand eval parse`: commands to task frames, and the parser's accuracy on
// a corpus of commands with expected frames (docs/language.md).
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command_errors.hpp"
#include "command_registry.hpp"
#include "errand/common/corpus.hpp"
#include "errand/common/progress.hpp"
#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/report/report.hpp"

namespace {

using errand::language::Parser;

struct ParseOptions {
  std::string world;
  std::string language;
  std::string text;
  bool json = false;
  std::vector<std::string> jsonl;
  std::string corpus;
  bool quiet = false;
  std::string report;  // HTML report file (eval parse)
};

std::unique_ptr<Parser> make_parser(const ParseOptions& options) {
  auto world = options.world.empty() ? errand::language::default_world_dir() : std::filesystem::path(options.world);
  auto language = options.language.empty() ? errand::language::default_language_file() : std::filesystem::path(options.language);
  return std::make_unique<Parser>(errand::language::vocabulary_for_world(world), errand::language::load_language_file(language));
}

void add_world_options(CLI::App* command, ParseOptions& options) {
  command->add_option("--world", options.world, "World folder (default: data/worlds/incheon2026) or a vocabulary YAML file");
  command->add_option("--language", options.language, "Language file (default: data/language/en.yaml)");
}

// Reads JSON lines with a "text" field, writes one result per line in order; other fields of the
// input (such as "id") are copied. A line without a "text" is refused, with its place, before
// any line is parsed (errand/common/corpus.hpp).
int parse_jsonl(const Parser& parser, const std::string& in_path, const std::string& out_path, bool quiet) {
  const auto corpus = errand::read_corpus(in_path, {.fields = {{"text", errand::FieldKind::string, true}}});
  std::FILE* out = out_path == "-" ? stdout : std::fopen(out_path.c_str(), "wb");
  if (out == nullptr) {
    spdlog::error("error: cannot write {}", out_path);
    return 2;
  }
  bool all_ok = true;
  std::string buffer;
  errand::Progress progress("parse", corpus.lines.size(), quiet);
  for (const auto& line : corpus.lines) {
    nlohmann::ordered_json record;
    auto result = parser.parse(line.entry["text"].get<std::string>());
    all_ok = all_ok && result.ok;
    auto parsed = errand::language::to_json(result);
    for (auto& [key, value] : line.entry.items())
      if (key != "text" && !parsed.contains(key)) record[key] = value;
    for (auto& [key, value] : parsed.items()) record[key] = value;
    progress.step(record.value("ok", false));
    buffer += record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    buffer += '\n';
    if (buffer.size() > (1 << 16)) {
      std::fwrite(buffer.data(), 1, buffer.size(), out);
      buffer.clear();
    }
  }
  std::fwrite(buffer.data(), 1, buffer.size(), out);
  if (out != stdout) std::fclose(out);
  return all_ok ? 0 : 1;
}

int evaluate(const Parser& parser, const std::string& corpus_path, bool json, const ParseOptions& options) {
  const auto corpus = errand::read_corpus(corpus_path, {.fields = {{"id", errand::FieldKind::string},
                                                                   {"type", errand::FieldKind::string},
                                                                   {"phenomenon", errand::FieldKind::string},
                                                                   {"text", errand::FieldKind::string, true},
                                                                   {"ok", errand::FieldKind::boolean},
                                                                   {"expected", errand::FieldKind::any, true}}});
  // "acted on a wrong understanding": the parser said ok but its steps are not the expected
  // ones, or it said ok where the robot should have asked back. Worse than a refusal, which
  // at least asks; counted apart from plain misses.
  struct Tally {
    std::size_t total = 0, passed = 0, acted_wrong = 0;
  };
  std::map<std::string, Tally> by_type;
  nlohmann::ordered_json failures = nlohmann::ordered_json::array();
  errand::Progress progress("eval parse", corpus.lines.size(), options.quiet);
  for (const auto& line : corpus.lines) {
    // In the key order its failures have always been printed with.
    const nlohmann::json input = line.entry;
    const std::size_t number = line.number;
    // GPSR corpora say "type", everyday-request corpora "phenomenon".
    std::string type = line.string("type", line.string("phenomenon", "(none)"));
    auto result = parser.parse(input["text"].get<std::string>());
    auto got = errand::language::to_json(result);
    std::string why;
    bool expect_ok = input.value("ok", true);
    bool pass = expect_ok ? (result.ok && errand::language::json_matches(input["expected"], got["steps"], &why))
                          : !result.ok;
    if (!pass && why.empty()) why = expect_ok ? "not understood: " + result.error : "expected not to be understood";
    bool acted_wrong = !pass && result.ok;
    auto& tally = by_type[type];
    ++tally.total;
    if (acted_wrong) ++tally.acted_wrong;
    progress.step(pass);
    if (pass) {
      ++tally.passed;
    } else {
      failures.push_back({{"id", input.value("id", std::to_string(number))}, {"type", type}, {"text", input["text"]},
                          {"expected", input["expected"]}, {"got", got["steps"]}, {"why", why},
                          {"acted_on_wrong", acted_wrong}});
    }
  }
  std::size_t total = 0, passed = 0, acted_wrong = 0;
  for (const auto& [type, tally] : by_type) {
    total += tally.total;
    passed += tally.passed;
    acted_wrong += tally.acted_wrong;
  }
  auto share = [](std::size_t part, std::size_t whole) {
    return whole == 0 ? 0.0 : static_cast<double>(part) / static_cast<double>(whole);
  };
  progress.finish();
  errand::report::RunRecorder recorder(options.report, corpus_path);
  if (json || recorder.enabled()) {
    nlohmann::ordered_json report;
    report["corpus"] = corpus_path;
    report["total"] = total;
    report["passed"] = passed;
    report["accuracy"] = share(passed, total);
    report["acted_on_wrong"] = acted_wrong;
    report["acted_on_wrong_rate"] = share(acted_wrong, total);
    auto& types = report["types"] = nlohmann::ordered_json::object();
    for (const auto& [type, tally] : by_type)
      types[type] = {{"total", tally.total}, {"passed", tally.passed}, {"accuracy", share(tally.passed, tally.total)},
                     {"acted_on_wrong", tally.acted_wrong}};
    report["failures"] = failures;
    recorder.add(report);
    recorder.write();
    if (json) std::printf("%s\n", report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  }
  if (!json) {
    std::printf("%-32s %7s %7s %9s %11s\n", "type", "passed", "total", "accuracy", "acted wrong");
    for (const auto& [type, tally] : by_type)
      std::printf("%-32s %7zu %7zu %8.1f%% %11zu\n", type.c_str(), tally.passed, tally.total,
                  100.0 * share(tally.passed, tally.total), tally.acted_wrong);
    std::printf("%-32s %7zu %7zu %8.1f%% %11zu\n", "all", passed, total, 100.0 * share(passed, total), acted_wrong);
    std::printf("acted on a wrong understanding: %zu of %zu (%.1f%%)\n", acted_wrong, total,
                100.0 * share(acted_wrong, total));
    for (const auto& failure : failures) {
      std::printf("\n%s %s [%s] %s\n  expected: %s\n  got:      %s\n  why:      %s\n",
                  failure["acted_on_wrong"].get<bool>() ? "WRONG" : "FAIL", failure["id"].get<std::string>().c_str(), failure["type"].get<std::string>().c_str(),
                  failure["text"].get<std::string>().c_str(), failure["expected"].dump().c_str(),
                  failure["got"].dump().c_str(), failure["why"].get<std::string>().c_str());
    }
  }
  return passed == total ? 0 : 1;
}

void setup(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<ParseOptions>();
  auto* parse = root.add_subcommand("parse", "Parse a command into task frames");
  add_world_options(parse, *options);
  parse->add_option("text", options->text, "The command");
  parse->add_flag("--json", options->json, "Print the frames as the command-frames spec's JSON");
  parse->add_option("--jsonl", options->jsonl, "IN OUT: parse every JSON line of IN (field \"text\"), write results to OUT ('-': standard output)")
      ->expected(2);
  parse->add_flag("--quiet", options->quiet, "No progress on standard error (--jsonl)");
  parse->callback([options, &exit_code] {
    errand::app::guarded(exit_code, [&] {
      if (options->jsonl.empty() && options->text.empty()) {
        spdlog::error("error: give a command, or --jsonl IN OUT");
        return 2;
      }
      auto parser = make_parser(*options);
      if (!options->jsonl.empty()) return parse_jsonl(*parser, options->jsonl[0], options->jsonl[1], options->quiet);
      auto result = parser->parse(options->text);
      if (options->json) {
        std::printf("%s\n", errand::language::to_json(result).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
      } else {
        std::printf("%s", errand::language::to_text(result).c_str());
      }
      return result.ok ? 0 : 1;
    });
  });

  auto& eval = errand::app::eval_group(root);
  auto* eval_parse = eval.add_subcommand("parse", "Parse a corpus (JSON lines with text and expected) and report accuracy per type");
  add_world_options(eval_parse, *options);
  eval_parse->add_option("--corpus", options->corpus, "Corpus file (JSON lines)")->required();
  eval_parse->add_flag("--json", options->json, "Print the report as JSON");
  eval_parse->add_flag("--quiet", options->quiet, "No progress on standard error");
  eval_parse->add_option("--report", options->report, "Also write an HTML report (one self-contained file)");
  eval_parse->callback([options, &exit_code] {
    errand::app::guarded(exit_code, [&] { return evaluate(*make_parser(*options), options->corpus, options->json, *options); });
  });
}

}  // namespace

ERRAND_COMMAND(parse, setup);
