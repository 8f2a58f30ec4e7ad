// libFuzzer target: errand's command parser over the Incheon vocabulary and the shipped language
// file, plus the frames' JSON. Any input must give a result, never a crash or a hang.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"

namespace {
const errand::language::Parser& parser() {
  static const auto instance = [] {
    std::string root = ERRAND_SOURCE_DIR;
    return std::make_unique<errand::language::Parser>(
        errand::language::load_vocabulary(root + "/data/corpora/vocabularies/incheon2026.yaml"),
        errand::language::load_language_file(root + "/data/language/en.yaml"));
  }();
  return *instance;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto result = parser().parse(text);
  auto json = errand::language::to_json(result).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (json.empty()) __builtin_trap();
  return 0;
}
