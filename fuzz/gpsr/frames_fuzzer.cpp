// libFuzzer target: a frames file of any bytes, loaded and, when it loads, checked against the
// shipped spoken shapes and used to generate commands on the Incheon vocabulary. Any input must
// give commands or a clear error (errand::LoadError with a reason, std::invalid_argument),
// never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "errand/common/error.hpp"
#include "errand/language/generator.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"
#include "fuzz_input_file.hpp"

namespace {
const errand::language::Vocabulary& vocabulary() {
  static const auto instance = errand::language::load_vocabulary(
      std::string(ERRAND_SOURCE_DIR) + "/data/corpora/vocabularies/incheon2026.yaml");
  return instance;
}
const errand::language::LanguageFile& language() {
  static const auto instance =
      errand::language::load_language_file(std::string(ERRAND_SOURCE_DIR) + "/data/language/en.yaml");
  return instance;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const errand::fuzz::FuzzInputFile input("frames", ".yaml");
  const auto& path = input.write(data, size);
  try {
    auto meanings = errand::language::load_shape_meanings(path);
    errand::language::CommandGenerator generator(vocabulary(), language(), meanings);
    for (std::size_t i = 0; i < 5; ++i) {
      auto command = generator.generate(1, i);
      if (command.text.empty()) __builtin_trap();
    }
  } catch (const errand::LoadError& error) {
    if (error.reason().empty()) __builtin_trap();
  } catch (const std::invalid_argument& error) {
    if (std::string(error.what()).empty()) __builtin_trap();
  }
  return 0;
}
