// Any bytes given to the knowledge YAML loader either load or throw errand::LoadError; the
// loaded knowledge base then answers queries and writes YAML that loads back to the same specs.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "errand/knowledge/knowledge_base.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace errand::knowledge;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  KnowledgeBase kb;
  try {
    kb = KnowledgeBase::load_from_string(text, "fuzz.yaml");
  } catch (const errand::LoadError&) {
    return 0;
  }
  for (CategoryId id = 0; id < kb.size(); ++id) {
    (void)kb.ancestors(id);
    (void)kb.properties(id);
    (void)kb.usual_places(id);
    (void)kb.find(kb.plural(id));
    for (CategoryId other = 0; other < kb.size() && other < 16; ++other) {
      bool up = kb.is_a(id, other);
      if (up && kb.lowest_common_ancestors(id, other).front() != other) std::abort();
    }
  }
  auto again = KnowledgeBase::load_from_string(to_yaml(kb.specs()), "again.yaml");
  if (!(again.specs() == kb.specs())) std::abort();
  return 0;
}
