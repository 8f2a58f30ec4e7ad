// World::validate: what is wrong with a world, as Diagnostics (codes in docs/world-format.md).

#include <algorithm>
#include <set>

#include "errand/common/text.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/world.hpp"
#include "world_index.hpp"
#include "world_rules.hpp"

namespace errand::world {

namespace bgi = boost::geometry::index;

namespace {

class Findings {
 public:
  void error(const std::string& entity, const char* code, std::string message) {
    list_.push_back({Severity::error, entity, code, std::move(message), {}});
  }
  void warning(const std::string& entity, const char* code, std::string message) {
    list_.push_back({Severity::warning, entity, code, std::move(message), {}});
  }
  std::vector<Diagnostic> sorted() && {
    std::stable_sort(list_.begin(), list_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.entity, a.code) < std::tie(b.entity, b.code);
    });
    return std::move(list_);
  }
  std::vector<Diagnostic>& list() { return list_; }

 private:
  std::vector<Diagnostic> list_;
};

void check_ids(const SemanticMap& map, Findings& findings) {
  std::set<std::string> seen;
  std::set<std::string> reported;
  auto check = [&](const auto& entities, EntityKind kind) {
    for (const auto& entity : entities) {
      if (entity.id.empty()) {
        findings.error("", "missing_id", std::string("a ") + to_string(kind) + " named '" + entity.name + "' has no id");
      } else if (!seen.insert(entity.id).second && reported.insert(entity.id).second) {
        findings.error(entity.id, "duplicate_id", "the id '" + entity.id + "' is used by more than one entity");
      }
    }
  };
  check(map.rooms, EntityKind::room);
  check(map.doors, EntityKind::door);
  check(map.locations, EntityKind::location);
  check(map.objects, EntityKind::object);
  check(map.people, EntityKind::person);
  check(map.unplaced.rooms, EntityKind::room);
  check(map.unplaced.locations, EntityKind::location);
  check(map.unplaced.objects, EntityKind::object);
}

// Unplaced entities are not wrong, only unfinished: one warning says how much is left to place.
void check_unplaced(const Unplaced& unplaced, Findings& findings) {
  if (unplaced.empty()) return;
  std::vector<std::string> parts;
  auto count = [&](std::size_t n, const char* one, const char* many) {
    if (n > 0) parts.push_back(std::to_string(n) + " " + (n == 1 ? one : many));
  };
  count(unplaced.rooms.size(), "room", "rooms");
  count(unplaced.locations.size(), "location", "locations");
  count(unplaced.objects.size(), "object", "objects");
  std::string list = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) list += (i + 1 == parts.size() ? " and " : ", ") + parts[i];
  findings.warning("", "not_placed",
                   list + (unplaced.size() == 1 ? " is" : " are") +
                       " not on the map yet; place them in the studio (errand serve) before commands use them");
}

void check_categories(const World& world, const knowledge::KnowledgeBase* knowledge, Findings& findings) {
  auto check = [&](const auto& entities, const char* what) {
    for (const auto& entity : entities) {
      if (entity.category.empty()) {
        findings.warning(entity.id, "missing_category", std::string("the ") + what + " '" + entity.id + "' has no category");
      } else if (knowledge != nullptr && !knowledge->find(entity.category)) {
        findings.error(entity.id, "unknown_category",
                       "category '" + entity.category + "' of '" + entity.id + "' is not in the knowledge base");
      }
    }
  };
  const SemanticMap& map = world.semantic();
  check(map.rooms, "room");
  check(map.doors, "door");
  check(map.locations, "location");
  check(map.objects, "object");
  check(map.people, "person");
  if (knowledge == nullptr) return;
  for (const Person& person : map.people) {
    auto attribute = [&](const std::string& value, const char* what) {
      if (!value.empty() && !knowledge->find(value)) {
        findings.warning(person.id, "unknown_attribute",
                         std::string(what) + " '" + value + "' of '" + person.id + "' is not in the knowledge base");
      }
    };
    attribute(person.pose, "pose");
    attribute(person.gesture, "gesture");
    for (const Clothing& piece : person.clothing) {
      attribute(piece.color, "colour");
      attribute(piece.garment, "garment");
    }
  }
}

void check_rooms(const World& world, Findings& findings) {
  const auto& rooms = world.semantic().rooms;
  std::vector<bool> valid(rooms.size(), false);
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const Room& room = rooms[i];
    if (room.outline.size() < 3 || !(area(room.outline) > 0.0)) {
      findings.error(room.id, "room_invalid_polygon", "the outline of room '" + room.id + "' needs at least 3 corners enclosing an area");
    } else if (!is_simple(room.outline)) {
      findings.error(room.id, "room_self_intersection", "the outline of room '" + room.id + "' crosses itself");
    } else {
      valid[i] = true;
    }
  }
  // Pairs whose bounding boxes meet are the only candidates for overlapping.
  std::vector<std::pair<detail::BoostBox, std::size_t>> boxes;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (valid[i]) boxes.emplace_back(detail::to_boost(bounding_box(rooms[i].outline)), i);
  }
  bgi::rtree<std::pair<detail::BoostBox, std::size_t>, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  for (const auto& [box, i] : boxes) {
    for (auto it = tree.qbegin(bgi::intersects(box)); it != tree.qend(); ++it) {
      std::size_t j = it->second;
      if (j <= i) continue;
      const Room& a = rooms[i];
      const Room& b = rooms[j];
      if (interiors_overlap(a.outline, b.outline)) {
        const Room& first = a.id <= b.id ? a : b;
        const Room& second = a.id <= b.id ? b : a;
        findings.error(first.id, "room_overlap", "rooms '" + first.id + "' and '" + second.id + "' overlap");
      }
    }
  }
}

void check_doors(const World& world, Findings& findings) {
  for (const Door& door : world.semantic().doors) {
    if (door.passage.empty() || door.passage.size() > 2) {
      findings.error(door.id, "door_invalid_passage", "door '" + door.id + "' needs a point or a segment as its passage");
      continue;
    }
    if (door.room_a == door.room_b) {
      findings.error(door.id, "door_same_room", "door '" + door.id + "' must join two different rooms");
      continue;
    }
    bool known = true;
    for (const std::string& side : {door.room_a, door.room_b}) {
      if (world.room(side) == nullptr) {
        findings.error(door.id, "unknown_reference", "door '" + door.id + "' joins unknown room '" + side + "'");
        known = false;
      }
    }
    if (!known) continue;
    std::vector<Point2> probes = door.passage;
    if (probes.size() == 2) probes.push_back(door.midpoint());
    for (const std::string& side : {door.room_a, door.room_b}) {
      const Polygon& outline = world.room(side)->outline;
      bool on_wall = std::all_of(probes.begin(), probes.end(),
                                 [&](Point2 p) { return distance_to_boundary(outline, p) <= door_tolerance; });
      if (!on_wall) {
        findings.error(door.id, "door_not_on_boundary",
                       "the passage of door '" + door.id + "' is not on the wall of room '" + side + "'");
      }
    }
  }
}

void check_locations(const World& world, Findings& findings) {
  for (const Location& location : world.semantic().locations) {
    const Polygon& footprint = location.footprint;
    if (footprint.empty() || footprint.size() == 2 || (footprint.size() >= 3 && !is_simple(footprint))) {
      findings.error(location.id, "location_invalid_footprint",
                     "location '" + location.id + "' needs a point or a simple polygon as its footprint");
      continue;
    }
    if (!location.room.empty() && world.room(location.room) == nullptr) {
      findings.error(location.id, "unknown_reference", "location '" + location.id + "' is in unknown room '" + location.room + "'");
    }
    Point2 at = footprint.size() >= 3 ? interior_point(footprint) : centroid(footprint);
    std::vector<const Room*> under = world.rooms_at(at);
    if (under.empty()) {
      if (!is_door_of_home(world, location)) {
        findings.error(location.id, "location_outside_rooms", "location '" + location.id + "' is outside every room");
      }
    } else if (world.room(location.room) != nullptr &&
               std::none_of(under.begin(), under.end(), [&](const Room* r) { return r->id == location.room; })) {
      findings.warning(location.id, "location_room_mismatch",
                       "location '" + location.id + "' says it is in '" + location.room + "' but stands in '" + under.front()->id + "'");
    }
  }
}

void check_objects(const World& world, Findings& findings) {
  for (const Object& object : world.semantic().objects) {
    for (Diagnostic& d : object_placement_problems(world, object)) findings.list().push_back(std::move(d));
    if (object.placement.location.empty() && object.placement.position && world.room_at(*object.placement.position) == nullptr) {
      findings.warning(object.id, "object_outside_rooms", "object '" + object.id + "' lies outside every room");
    }
    if (!object.size) findings.warning(object.id, "object_without_size", "object '" + object.id + "' has no size");
    if (!object.weight) findings.warning(object.id, "object_without_weight", "object '" + object.id + "' has no weight");
  }
}

void check_people(const World& world, Findings& findings) {
  for (const Person& person : world.semantic().people) {
    if (!person.location.empty() && world.location(person.location) == nullptr) {
      findings.error(person.id, "unknown_reference", "person '" + person.id + "' is at unknown location '" + person.location + "'");
    }
    if (world.room_at(person.position.position()) == nullptr) {
      findings.warning(person.id, "person_outside_rooms", "person '" + person.id + "' stands outside every room");
    }
  }
}

// Places share names with nothing else: "the kitchen" must mean one thing.
void check_place_names(const SemanticMap& map, Findings& findings) {
  std::map<std::string, std::string> owner;
  auto check = [&](const auto& entities) {
    for (const auto& entity : entities) {
      std::set<std::string> words{normalize_name(entity.name)};
      for (const auto& synonym : entity.synonyms) words.insert(normalize_name(synonym));
      for (const std::string& word : words) {
        auto [it, inserted] = owner.emplace(word, entity.id);
        if (!inserted && it->second != entity.id) {
          findings.warning(entity.id, "duplicate_name",
                           "'" + word + "' names both '" + it->second + "' and '" + entity.id + "'");
        }
      }
    }
  };
  check(map.rooms);
  check(map.locations);
  check(map.doors);
}

}  // namespace

bool is_door_of_home(const World& world, const Location& location) {
  return world.category_matches(location.category, "door") || world.category_matches(location.category, "doorway");
}

std::vector<Diagnostic> object_placement_problems(const World& world, const Object& object) {
  std::vector<Diagnostic> problems;
  const ObjectPlacement& placement = object.placement;
  if (placement.location.empty()) {
    if (!placement.position) {
      problems.push_back({Severity::error, object.id, "object_without_place",
                          "object '" + object.id + "' is neither on or in a location nor at a position", {}});
    }
    return problems;
  }
  const Location* holder = world.location(placement.location);
  if (holder == nullptr) {
    problems.push_back({Severity::error, object.id, "unknown_reference",
                        "object '" + object.id + "' is " + to_string(placement.relation) + " unknown location '" +
                            placement.location + "'", {}});
    return problems;
  }
  bool takes = placement.relation == Relation::on ? (holder->placeable || holder->has_volume(Relation::on))
                                                  : holder->has_volume(Relation::in);
  if (!takes) {
    problems.push_back({Severity::error, object.id, "not_placeable",
                        "object '" + object.id + "' is " + to_string(placement.relation) + " '" + holder->id +
                            "', which takes no objects " + to_string(placement.relation) + " it", {}});
  }
  return problems;
}

std::vector<Diagnostic> World::validate() const {
  Findings findings;
  check_ids(map_, findings);
  check_unplaced(map_.unplaced, findings);
  check_categories(*this, knowledge_.get(), findings);
  check_rooms(*this, findings);
  check_doors(*this, findings);
  check_locations(*this, findings);
  check_objects(*this, findings);
  check_people(*this, findings);
  check_place_names(map_, findings);
  return std::move(findings).sorted();
}

std::vector<Diagnostic> validate(const SemanticMap& map, const knowledge::KnowledgeBase* knowledge) {
  // A non-owning pointer: the caller keeps the knowledge base alive for the call.
  std::shared_ptr<const knowledge::KnowledgeBase> borrowed(knowledge, [](const knowledge::KnowledgeBase*) {});
  return World(map, {}, borrowed).validate();
}

}  // namespace errand::world
