// libFuzzer target: a GPSR corpus of any bytes (JSON lines with text, expected frames and
// rephrasings). Any input must load or give a LoadError saying what and where.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "errand/common/error.hpp"
#include "errand/gpsr/gpsr_test.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto path =
      std::filesystem::temp_directory_path() / ("errand_fuzz_gpsr_" + std::to_string(::getpid()) + ".jsonl");
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    auto commands = errand::gpsr::load_gpsr_corpus(path);
    if (commands.size() < 3) __builtin_trap();
    for (const auto& command : commands)
      if (command.expected.empty()) __builtin_trap();
  } catch (const errand::LoadError& error) {
    if (error.reason().empty()) __builtin_trap();
  }
  return 0;
}
