// libFuzzer target: a templates file of any bytes (data/voice/said.yaml's format), loaded and
// sampled into language-model sentences with the Incheon vocabulary and errand's language file:
// templates that reference each other or themselves, clash with the language file's spoken rules
// or name no rule. Any input must give sentences or a clear error, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <string>

#include "errand/common/error.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"
#include "errand/voice/language_model.hpp"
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
  static const errand::fuzz::FuzzInputFile input("templates", ".yaml");
  const auto& path = input.write(data, size);
  errand::voice::LanguageModelSources sources;
  sources.templates = path;
  sources.shape_sentences = 2;
  sources.clause_sentences = 2;
  sources.template_sentences = 20;
  try {
    auto sentences = errand::voice::language_model_sentences(vocabulary(), language(), sources);
    for (const auto& sentence : sentences)
      if (sentence.empty()) __builtin_trap();
    if (errand::voice::language_model_key(vocabulary(), language(), sources).size() != 16) __builtin_trap();
  } catch (const errand::LoadError& error) {
    if (error.reason().empty()) __builtin_trap();
  } catch (const errand::voice::GrammarError& error) {
    if (std::string(error.what()).empty()) __builtin_trap();
  }
  return 0;
}
