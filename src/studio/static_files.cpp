#include "errand/studio/static_files.hpp"

#include <algorithm>
#include <map>
#include <system_error>

namespace errand::studio {

namespace {

// True when `inner` is `outer` or lies below it; both must be canonical.
bool lies_within(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  auto [outer_end, inner_end] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  (void)inner_end;
  return outer_end == outer.end();
}

}  // namespace

std::optional<std::filesystem::path> resolve_static_file(const std::filesystem::path& root,
                                                         std::string_view url_path) {
  if (url_path.empty() || url_path.front() != '/') return std::nullopt;
  if (url_path.find('\0') != std::string_view::npos || url_path.find('\\') != std::string_view::npos) {
    return std::nullopt;
  }
  std::filesystem::path relative;
  std::size_t start = 1;
  while (start <= url_path.size()) {
    std::size_t end = url_path.find('/', start);
    if (end == std::string_view::npos) end = url_path.size();
    std::string_view segment = url_path.substr(start, end - start);
    if (segment == "." || segment == "..") return std::nullopt;
    if (!segment.empty()) relative /= std::string(segment);
    start = end + 1;
  }
  std::error_code error;
  auto canonical_root = std::filesystem::canonical(root, error);
  if (error) return std::nullopt;
  auto candidate = canonical_root / relative;
  if (std::filesystem::is_directory(candidate, error)) candidate /= "index.html";
  auto resolved = std::filesystem::canonical(candidate, error);
  if (error || !lies_within(resolved, canonical_root)) return std::nullopt;
  if (!std::filesystem::is_regular_file(resolved, error)) return std::nullopt;
  return resolved;
}

std::string content_type_for(const std::filesystem::path& file) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},   {".map", "application/json"},
      {".json", "application/json"},         {".svg", "image/svg+xml"},
      {".png", "image/png"},                 {".ico", "image/x-icon"},
      {".txt", "text/plain; charset=utf-8"}, {".woff2", "font/woff2"}};
  auto found = types.find(file.extension().string());
  return found == types.end() ? "application/octet-stream" : found->second;
}

}  // namespace errand::studio
