// Feeds arbitrary bytes to the report as a run file: reading, summarizing and rendering must
// never throw, and a run of a known kind must compare with itself with nothing better or worse.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "errand/report/report.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto run = errand::report::parse_run(text, "fuzz.jsonl");
  auto model = errand::report::summarize(run);
  auto html = errand::report::render_html(model);
  if (html.find("errand-report-data") == std::string::npos) std::abort();
  if (errand::report::detect_kind(run) != errand::report::RunKind::unknown) {
    auto same = errand::report::compare(run, run);
    if (!same["worse"].empty() || !same["better"].empty()) std::abort();
  }
  return 0;
}
