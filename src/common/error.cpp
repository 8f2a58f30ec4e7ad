#include "errand/common/error.hpp"

#include <algorithm>

namespace errand {

std::string SourceLocation::to_string() const {
  std::string text = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    text += ':' + std::to_string(line);
    if (column > 0) text += ':' + std::to_string(column);
  }
  return text;
}

namespace {
std::string describe(const SourceLocation& where, const std::string& reason) {
  return where.to_string() + ": " + reason;
}
}  // namespace

LoadError::LoadError(SourceLocation where, std::string reason)
    : std::runtime_error(describe(where, reason)), where_(std::move(where)), reason_(std::move(reason)) {}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

std::string to_string(Severity severity) { return severity == Severity::error ? "error" : "warning"; }

}  // namespace errand
