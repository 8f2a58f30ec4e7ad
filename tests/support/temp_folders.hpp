#pragma once
// Test support shared by errand's test programs: folders and files a test makes in the system's
// temporary folder are removed when the test program ends, so that the suite leaves nothing behind.

#include <filesystem>
#include <system_error>
#include <vector>

namespace errand::testing {

// A folder with all it holds, or a file.
inline void remove_at_exit(const std::filesystem::path& path) {
  static struct Folders {
    std::vector<std::filesystem::path> all;
    ~Folders() {
      std::error_code ignored;
      for (const auto& f : all) std::filesystem::remove_all(f, ignored);
    }
  } made;
  made.all.push_back(path);
}

}  // namespace errand::testing
