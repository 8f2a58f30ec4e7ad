#include "errand/world/entities.hpp"

#include <algorithm>

#include "errand/common/text.hpp"

namespace errand::world {

const char* to_string(EntityKind kind) {
  switch (kind) {
    case EntityKind::room: return "room";
    case EntityKind::door: return "door";
    case EntityKind::location: return "location";
    case EntityKind::object: return "object";
    case EntityKind::person: return "person";
  }
  return "entity";
}

const char* to_string(Relation relation) { return relation == Relation::on ? "on" : "in"; }

std::optional<Relation> relation_from_string(std::string_view text) {
  if (same_name(text, "on") || same_name(text, "on top of") || same_name(text, "on_top_of")) return Relation::on;
  if (same_name(text, "in") || same_name(text, "inside")) return Relation::in;
  return std::nullopt;
}

Point2 Door::midpoint() const {
  if (passage.empty()) return {};
  if (passage.size() == 1) return passage.front();
  return {(passage.front().x + passage.back().x) / 2.0, (passage.front().y + passage.back().y) / 2.0};
}

bool Location::has_volume(Relation relation) const {
  return std::find(volumes.begin(), volumes.end(), relation) != volumes.end();
}

double Size3::thickness() const { return std::min({length, width, height}); }

}  // namespace errand::world
