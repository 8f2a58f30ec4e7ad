// libFuzzer target for the arena readers. Input: one selector byte, then the file's text.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "errand/arena/home_generator.hpp"
#include "errand/arena/property_table.hpp"
#include "errand/arena/robocup_files.hpp"
#include "errand/common/error.hpp"

namespace {

// Classes a locations file may name, as an objects.md would declare them.
const std::vector<errand::arena::ObjectClass>& known_classes() {
  static const auto classes = errand::arena::parse_objects(
      "# Class drinks (drink)\n\n| Objectname | Image |\n:---:|:---:\n| coke | x |\n\n"
      "# Class cleaning_supplies (cleaning_supply)\n\n| Objectname | Image |\n:---:|:---:\n| sponge | x |\n"
      "# Class food (food)\n\n| Objectname | Image |\n:---:|:---:\n| cornflakes | x |\n",
      "<classes>");
  return classes;
}

const errand::knowledge::KnowledgeBase& knowledge() {
  static const auto kb = errand::knowledge::KnowledgeBase::load_from_string(
      "version: 1\ncategories:\n  - name: room\n  - name: kitchen\n    parents: [room]\n  - name: sink\n", "<kb>");
  return kb;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    switch (data[0] % 7) {
      case 0: (void)errand::arena::parse_names(text, "names.md"); break;
      case 1: (void)errand::arena::parse_room_names(text, "room_names.md"); break;
      case 2: (void)errand::arena::parse_objects(text, "objects.md"); break;
      case 3: (void)errand::arena::parse_locations(text, "location_names.md", known_classes()); break;
      case 4: (void)errand::arena::parse_location_rooms(text, "location_rooms.json"); break;
      case 5: (void)errand::arena::parse_property_table(text, "properties.yaml"); break;
      default: (void)errand::arena::parse_generator_vocabulary(text, "generator.yaml", knowledge()); break;
    }
  } catch (const errand::LoadError&) {
    // Bad input must end here, with a reason.
  }
  return 0;
}
