// The report as one HTML file: data, styles and script inline.
#include <string>

#include "errand/common/atomic_file.hpp"
#include "errand/report/report.hpp"
#include "page_script.hpp"

namespace errand::report {

namespace {

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// JSON inside <script type="application/json">: "<" only ever appears inside strings, where
// \u003c means the same, so no "</script>" in the data can end the element.
// Every command's outcome ("commands") is for comparisons, not drawn: it stays out of the page.
std::string embeddable_json(const Json& model) {
  std::string text;
  if (model.is_object()) {
    text = "{";
    for (const auto& [key, value] : model.items()) {
      if (key == "commands") continue;
      if (text.size() > 1) text += ',';
      text += Json(key).dump(-1, ' ', false, Json::error_handler_t::replace) + ":" +
              value.dump(-1, ' ', false, Json::error_handler_t::replace);
    }
    text += "}";
  } else {
    text = model.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
  std::string out;
  out.reserve(text.size() + text.size() / 64);
  for (char c : text) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

constexpr std::string_view styles = R"css(
:root { --ok: #2e7d32; --bad: #c62828; --muted: #666; --line: #ddd; --accent: #1565c0; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0; color: #222; background: #fafafa; }
header { background: #263238; color: #fff; padding: 16px 24px; }
header h1 { margin: 0 0 4px; font-size: 20px; }
header .meta { color: #cfd8dc; font-size: 13px; }
main { padding: 16px 24px; max-width: 1400px; }
section { background: #fff; border: 1px solid var(--line); border-radius: 6px; padding: 12px 16px; margin: 0 0 16px; }
h2 { font-size: 16px; margin: 0 0 8px; }
.notes { border-color: #f9a825; background: #fffde7; }
.notes li { margin: 2px 0; }
.figures { display: flex; gap: 24px; flex-wrap: wrap; }
.figure b { display: block; font-size: 22px; }
.chart { position: relative; height: 320px; }
table { border-collapse: collapse; width: 100%; font-size: 13px; }
th, td { text-align: left; padding: 3px 8px; border-bottom: 1px solid var(--line); vertical-align: top; }
th { background: #f5f5f5; position: sticky; top: 0; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; }
.ok { color: var(--ok); } .bad { color: var(--bad); }
a { color: var(--accent); cursor: pointer; }
.failure { border-top: 1px solid var(--line); padding: 6px 0; }
.failure > summary { cursor: pointer; }
.failure pre { background: #f5f5f5; padding: 6px 8px; overflow-x: auto; max-height: 360px; font-size: 12px; margin: 4px 0; }
.failure .label { color: var(--muted); font-size: 12px; margin-top: 4px; }
.reason-list li { margin: 3px 0; }
.hidden { display: none; }
.columns { display: grid; grid-template-columns: 1fr 1fr; gap: 16px; }
@media (max-width: 900px) { .columns { grid-template-columns: 1fr; } }
)css";

}  // namespace

bool has_page_script() { return !detail::page_script().empty(); }

std::string render_html(const Json& model) {
  std::string kind = model.value("kind", "report");
  std::string title = kind == "compare" ? "errand: " + model.value("of", std::string()) + " compared"
                                        : "errand " + kind + " report";
  std::string html;
  html.reserve(detail::page_script().size() + 4096);
  html += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  // No network: the page may load nothing but what it carries.
  html +=
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src "
      "'unsafe-inline'; "
      "style-src 'unsafe-inline'; img-src data:\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
          escape_html(title) + "</title>\n";
  html += "<style>";
  html += styles;
  html += "</style>\n</head>\n<body data-kind=\"" + escape_html(kind) + "\">\n";
  html += "<div id=\"report\"><header><h1>" + escape_html(title) +
          "</h1></header><main><section id=\"no-script\">";
  if (has_page_script()) {
    html += "This report draws itself with JavaScript: allow scripts for this file to see it.";
  } else {
    html +=
        "This errand was built without the report page's script (web/node_modules was missing: run "
        "<code>npm ci --prefix web</code> and build errand again). The report's data is in this file "
        "(the element errand-report-data) but cannot be drawn.";
  }
  html += "</section></main></div>\n";
  html += "<script type=\"application/json\" id=\"errand-report-data\">";
  html += embeddable_json(model);
  html += "</script>\n";
  if (has_page_script()) {
    html += "<script>";
    html += detail::page_script();
    html += "</script>\n";
  }
  html += "</body>\n</html>\n";
  return html;
}

void write_report(const std::filesystem::path& path, const Json& model) {
  write_file_atomically(path, render_html(model));
}

RunRecorder::RunRecorder(std::filesystem::path path, std::string source) : path_(std::move(path)) {
  run_.source = source.empty() ? path_.string() : std::move(source);
}

void RunRecorder::add(const Json& record) {
  if (enabled()) run_.records.push_back(record);
}

void RunRecorder::add(const nlohmann::json& record) {
  // Text that is not UTF-8 (a misheard byte) becomes U+FFFD rather than losing the record.
  if (enabled())
    run_.records.push_back(
        Json::parse(record.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
}

void RunRecorder::write() const {
  if (enabled()) write_report(path_, summarize(run_));
}

}  // namespace errand::report
