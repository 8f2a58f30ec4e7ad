#pragma once
// The report page's script (web/src/report/, Chart.js bundled by esbuild), compiled into errand
// so a report needs nothing beside it. Defined by the generated report_page_script.cpp, or by
// no_page_script.cpp when the web build was not available.
#include <string_view>

namespace errand::report::detail {
std::string_view page_script();
}
