// libFuzzer target: a language file of any bytes, loaded and, when it has spoken shapes, made into
// the speech grammar of the Incheon vocabulary (shapes that reference each other, reference
// themselves, nest optional parts or name no rule). Any input must give a grammar or a clear
// error, never a crash or a hang.

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "errand/common/error.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"
#include "errand/voice/speech_grammar.hpp"
#include "fuzz_input_file.hpp"

namespace {
const errand::language::Vocabulary& vocabulary() {
  static const auto instance = errand::language::load_vocabulary(
      std::string(ERRAND_SOURCE_DIR) + "/data/corpora/vocabularies/incheon2026.yaml");
  return instance;
}

// The words of a shape without its brackets and references: something to ask the grammar about.
std::vector<std::string> plain_words(const std::string& shape) {
  std::vector<std::string> words;
  std::istringstream in(shape);
  for (std::string w; in >> w;)
    if (w.find_first_of("{}[]") == std::string::npos) words.push_back(w);
  return words;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const errand::fuzz::FuzzInputFile input("spoken", ".yaml");
  const auto& path = input.write(data, size);
  errand::language::LanguageFile language;
  try {
    language = errand::language::load_language_file(path);
  } catch (const errand::LoadError& error) {
    if (error.reason().empty()) __builtin_trap();
    return 0;
  }
  try {
    auto grammar = errand::voice::make_speech_grammar(vocabulary(), language);
    auto jsgf = grammar.to_jsgf(grammar.shaped_rule.empty() ? grammar.top_rule : grammar.shaped_rule);
    if (jsgf.rfind("#JSGF", 0) != 0) __builtin_trap();
    for (const auto& [_, shapes] : language.spoken)
      for (const auto& shape : shapes) (void)grammar.accepts(plain_words(shape), grammar.shaped_rule);
    (void)grammar.sample(5, 1);
  } catch (const errand::voice::GrammarError& error) {
    if (std::string(error.what()).empty()) __builtin_trap();
  }
  return 0;
}
