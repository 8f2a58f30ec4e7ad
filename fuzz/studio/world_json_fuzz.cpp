// Feeds arbitrary bytes to the studio's world JSON decoder: it must return a map or throw
// JsonShapeError (or nlohmann's parse error for bytes that are not JSON), and a decoded map must
// encode and decode to itself.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string_view>

#include "errand/studio/world_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto body = nlohmann::json::parse(text, nullptr, false);
  if (body.is_discarded()) return 0;
  try {
    auto map = errand::studio::semantic_map_from_json(body, {"revision", "diagnostics"});
    if (errand::studio::semantic_map_from_json(errand::studio::to_json(map)) != map) std::abort();
  } catch (const errand::studio::JsonShapeError&) {
  }
  return 0;
}
