#pragma once
// Writing files so that a crash never leaves a half-written one: the content goes to a temporary
// file in the same folder, is flushed to disk with fsync, and is renamed over the target (rename
// is atomic on POSIX file systems); the folder is then fsynced so the rename itself survives.

#include <filesystem>
#include <string_view>

namespace errand {

// Throws std::system_error with the path in its message when any step fails; the target is then
// left as it was.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

// Reads a whole file; throws LoadError naming the file when it cannot be read.
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

}  // namespace errand
