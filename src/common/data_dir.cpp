#include "errand/common/data_dir.hpp"

#include <unistd.h>

#include <cstdlib>

namespace errand {

namespace {
std::filesystem::path executable_folder() {
  std::error_code error;
  auto self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}
}  // namespace

std::filesystem::path data_dir() {
  if (const char* from_env = std::getenv("ERRAND_DATA"); from_env != nullptr && *from_env != '\0') {
    return from_env;
  }
  std::filesystem::path built_from = ERRAND_BUILT_DATA_DIR;
  if (std::filesystem::is_directory(built_from)) return built_from;
  return executable_folder() / ".." / "share" / "errand" / "data";
}

}  // namespace errand
