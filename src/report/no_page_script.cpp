// Built when web/node_modules is missing (no `npm ci` in web/): reports then say how to get
// their charts instead of showing a blank page.
#include "page_script.hpp"

namespace errand::report::detail {
std::string_view page_script() { return {}; }
}  // namespace errand::report::detail
