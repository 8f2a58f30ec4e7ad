#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "errand/common/atomic_file.hpp"
#include "errand/report/report.hpp"

namespace {

using errand::report::Json;
using errand::report::parse_run;
using errand::report::render_html;
using errand::report::summarize;

const char* run =
    R"({"id":"1","type":"bring","text":"bring </script><script>alert(1)</script>","ok":false,"reason":"not understood"}
{"summary":true,"total":1,"ok":0,"by_type":{}}
)";

TEST(Html, CarriesItsDataAndScriptAndLoadsNothing) {
  auto html = render_html(summarize(parse_run(run, "r.jsonl")));
  EXPECT_NE(html.find("id=\"errand-report-data\""), std::string::npos);
  // No external resource: no src= or href= to another file, nothing over the network.
  EXPECT_FALSE(std::regex_search(html, std::regex(R"(<(script|link|img)[^>]+(src|href)=)")));
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  if (errand::report::has_page_script()) {
    EXPECT_NE(html.find("errand-report-data"), html.rfind("errand-report-data"));  // the script reads it
    EXPECT_GT(html.size(), 50000U);                                                // Chart.js is inline
  } else {
    EXPECT_NE(html.find("npm ci"), std::string::npos);
  }
}

TEST(Html, DataCannotEndItsScriptElement) {
  auto html = render_html(summarize(parse_run(run, "r.jsonl")));
  auto data_start = html.find("id=\"errand-report-data\">");
  auto data_end = html.find("</script>", data_start);
  auto data = html.substr(data_start + 24, data_end - data_start - 24);
  EXPECT_EQ(data.find('<'), std::string::npos);
  auto model = Json::parse(data);
  EXPECT_EQ(model["failures"][0]["text"], "bring </script><script>alert(1)</script>");
}

TEST(Html, RecorderWritesTheReportOfWhatItWasGiven) {
  auto path = std::filesystem::temp_directory_path() / "errand_report_recorder_test.html";
  std::filesystem::remove(path);
  errand::report::RunRecorder recorder(path, "eval run --corpus c.jsonl");
  recorder.add(Json{{"id", "1"}, {"ok", true}, {"reason", ""}});
  recorder.add(nlohmann::json{{"id", "2"}, {"ok", false}, {"reason", "not understood: x"}});
  recorder.write();
  auto html = errand::read_file(path);
  EXPECT_NE(html.find("eval run --corpus c.jsonl"), std::string::npos);
  EXPECT_NE(html.find("\"total\":2"), std::string::npos);
  std::filesystem::remove(path);
}

TEST(Html, RecorderWithoutAPathWritesNothing) {
  errand::report::RunRecorder recorder("");
  EXPECT_FALSE(recorder.enabled());
  recorder.add(Json{{"id", "1"}, {"ok", true}});
  EXPECT_NO_THROW(recorder.write());
}

}  // namespace
