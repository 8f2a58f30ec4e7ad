// Fuzzes the semantic.yaml reader. Whatever it accepts is built into a World and asked every
// kind of question, validated, and written back: the written text must read back identically.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "errand/common/error.hpp"
#include "errand/world/semantic_file.hpp"
#include "errand/world/world.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace errand::world;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  SemanticMap map;
  try {
    map = parse_semantic_yaml(text, "<fuzz semantic.yaml>");
  } catch (const errand::LoadError&) {
    return 0;
  }
  try {
    if (parse_semantic_yaml(to_semantic_yaml(map), "<fuzz again>") != map) std::abort();
  } catch (const errand::LoadError&) {
    std::abort();
  }
  World world(map);
  (void)world.validate();
  for (const Room& room : map.rooms) {
    for (const Point2& corner : room.outline) (void)world.room_at(corner);
    (void)world.position_of(room.id);
  }
  if (!map.rooms.empty()) {
    (void)world.room_path(map.rooms.front().id, map.rooms.back().id, {.through_closed_doors = true});
  }
  for (const Object& object : map.objects) {
    (void)world.room_of(object.id);
    (void)world.find(object.name);
  }
  (void)world.nearest({0, 0}, {});
  (void)world.select({.room = map.rooms.empty() ? "" : map.rooms.front().id});
  return 0;
}
