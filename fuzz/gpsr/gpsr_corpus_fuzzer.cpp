// libFuzzer target: a GPSR corpus of any bytes (JSON lines with text, expected frames and
// rephrasings). Any input must load or give a LoadError saying what and where.

#include <cstddef>
#include <cstdint>
#include <string>

#include "errand/common/error.hpp"
#include "errand/gpsr/gpsr_test.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const errand::fuzz::FuzzInputFile input("gpsr", ".jsonl");
  const auto& path = input.write(data, size);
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
