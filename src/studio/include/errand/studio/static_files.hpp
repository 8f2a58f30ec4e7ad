#pragma once
// The studio serves its built front end from one folder. A request path never resolves to a
// file outside that folder: ".." and "." segments are refused (httplib has already decoded
// "%2e%2e" into ".."), and the resolved file, symlinks followed, must still lie inside the
// folder, so a symlink planted in it cannot expose the rest of the disk.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace errand::studio {

// The regular file under `root` that the decoded URL path names ("/" and folders mean their
// index.html); nullopt when there is none or the path would leave `root`.
[[nodiscard]] std::optional<std::filesystem::path> resolve_static_file(const std::filesystem::path& root,
                                                                       std::string_view url_path);

// The Content-Type for a file by its extension ("application/octet-stream" when unknown).
[[nodiscard]] std::string content_type_for(const std::filesystem::path& file);

}  // namespace errand::studio
