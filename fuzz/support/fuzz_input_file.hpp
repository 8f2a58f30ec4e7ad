#pragma once
// The file a fuzz target writes each input to when the loader under test reads files, not bytes.
// One per fuzzer process (its pid in the name, so parallel fuzzers never share one), rewritten for
// every input and removed when the fuzzer exits, so that the test suite leaves nothing in the
// temporary folder. After a crash the file stays: it holds the input that crashed.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace errand::fuzz {

class FuzzInputFile {
 public:
  // stem and extension name the file: errand_fuzz_<stem>_<pid><extension>.
  FuzzInputFile(const std::string& stem, const std::string& extension)
      : path_(std::filesystem::temp_directory_path() /
              ("errand_fuzz_" + stem + "_" + std::to_string(::getpid()) + extension)) {}
  ~FuzzInputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  FuzzInputFile(const FuzzInputFile&) = delete;
  FuzzInputFile& operator=(const FuzzInputFile&) = delete;

  // Replaces the file's content with the input and returns its path.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace errand::fuzz
