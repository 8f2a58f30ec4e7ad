// libFuzzer target: a corpus of any bytes read with a command corpus's shape (text, id, ok,
// expected) and a check of the reader's own. Any input must give lines that are JSON objects
// of that shape, or a LoadError naming a line of the input; never a crash, a hang or another
// exception.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "errand/common/corpus.hpp"

namespace {

errand::CorpusShape command_shape() {
  errand::CorpusShape shape{.fields = {{"id", errand::FieldKind::string},
                                       {"text", errand::FieldKind::text, true},
                                       {"ok", errand::FieldKind::boolean},
                                       {"expected", errand::FieldKind::array}}};
  shape.check = [](const nlohmann::ordered_json& entry) {
    if (!entry.contains("expected") && entry.value("ok", true))
      throw std::invalid_argument("no expected frames");
  };
  return shape;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto shape = command_shape();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    auto corpus = errand::read_corpus_text("fuzz.jsonl", text, shape);
    for (const auto& line : corpus.lines) {
      // What the reader promises its users.
      if (!line.entry.is_object() || !line.entry["text"].is_string() || line.number == 0) std::abort();
      (void)line.entry.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
    }
  } catch (const errand::LoadError& error) {
    if (error.where().file != "fuzz.jsonl" || error.where().line == 0 || error.reason().empty()) std::abort();
  }
  return 0;
}
