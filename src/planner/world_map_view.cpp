#include "errand/planner/world_map_view.hpp"

#include <algorithm>
#include <limits>

#include "errand/common/text.hpp"

namespace errand::planner {

WorldMapView::WorldMapView(const world::World& world, std::shared_ptr<const knowledge::KnowledgeBase> knowledge)
    : world_(world), knowledge_(knowledge ? std::move(knowledge) : world.knowledge()) {}

std::string WorldMapView::room_name_of_id(const std::string& room_id) const {
  const auto* room = world_.room(room_id);
  return room == nullptr ? std::string{} : room->name;
}

std::optional<PlaceInfo> WorldMapView::place(std::string_view name) const {
  for (const auto& ref : world_.find_all(name)) {
    switch (ref.kind) {
      case world::EntityKind::room:
        return PlaceInfo{world_.name_of(ref.id), PlaceKind::room, world_.name_of(ref.id)};
      case world::EntityKind::location: {
        const auto* room = world_.room_of(ref.id);
        return PlaceInfo{world_.name_of(ref.id), PlaceKind::location, room ? room->name : std::string{}};
      }
      case world::EntityKind::door: {
        const auto* door = world_.door(ref.id);
        std::string room;
        if (door != nullptr && !door->room_a.empty() && !door->room_b.empty() && door->room_a == door->room_b) {
          room = room_name_of_id(door->room_a);
        }
        return PlaceInfo{world_.name_of(ref.id), PlaceKind::door, room};
      }
      default:
        break;
    }
  }
  return std::nullopt;
}

std::optional<std::string> WorldMapView::room_at(double x, double y) const {
  const auto* room = world_.room_at({x, y});
  if (room == nullptr) return std::nullopt;
  return room->name;
}

std::vector<std::string> WorldMapView::rooms_nearest_first(std::string_view from_room) const {
  auto from = world_.find(from_room, world::EntityKind::room);
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& room : world_.semantic().rooms) {
    double length = std::numeric_limits<double>::infinity();
    if (from) {
      if (room.id == from->id) length = -1.0;
      else if (auto path = world_.room_path(from->id, room.id)) length = path->length;
    }
    ranked.emplace_back(length, room.name);
  }
  // stable: rooms equally far (or all unreachable) keep the map's order, so plans are deterministic.
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> names;
  names.reserve(ranked.size());
  for (auto& entry : ranked) names.push_back(std::move(entry.second));
  return names;
}

const world::Object* WorldMapView::first_object_named(std::string_view name) const {
  for (const auto& ref : world_.find_all(name)) {
    if (ref.kind == world::EntityKind::object) return world_.object(ref.id);
  }
  return nullptr;
}

bool WorldMapView::is_object(std::string_view name) const { return first_object_named(name) != nullptr; }

bool WorldMapView::is_category(std::string_view name) const {
  return knowledge_ != nullptr && knowledge_->find(name).has_value();
}

bool MapView::category_is_a(std::string_view category, std::string_view ancestor) const {
  return same_name(category, ancestor);
}

std::vector<std::string> MapView::surfaces_in(std::string_view /*room*/) const { return {}; }

std::vector<DoorInfo> MapView::doors() const { return {}; }

std::vector<DoorInfo> WorldMapView::doors() const {
  std::vector<DoorInfo> doors;
  for (const auto& door : world_.semantic().doors) {
    doors.push_back({world_.name_of(door.id), room_name_of_id(door.room_a), room_name_of_id(door.room_b)});
  }
  return doors;
}

std::vector<std::string> WorldMapView::surfaces_in(std::string_view room_name) const {
  std::vector<std::string> surfaces;
  for (const auto& location : world_.semantic().locations) {
    const auto* room = world_.room_of(location.id);
    if (location.placeable && room != nullptr && same_name(room->name, room_name)) surfaces.push_back(location.name);
  }
  return surfaces;
}

bool WorldMapView::category_is_a(std::string_view category, std::string_view ancestor) const {
  return same_name(category, ancestor) || world_.category_matches(category, ancestor);
}

std::string WorldMapView::category_of(std::string_view object) const {
  const auto* found = first_object_named(object);
  return found == nullptr ? std::string{} : found->category;
}

bool WorldMapView::location_is_near(const std::string& location_id, const std::optional<PlaceInfo>& near) const {
  if (!near) return true;
  const auto* location = world_.location(location_id);
  if (location == nullptr) return false;
  if (near->kind == PlaceKind::room) {
    const auto* room = world_.room_of(location_id);
    return room != nullptr && same_name(room->name, near->name);
  }
  return same_name(location->name, near->name);
}

std::vector<ObjectCandidate> WorldMapView::object_candidates(std::string_view object_or_category,
                                                             std::string_view near_name) const {
  std::optional<PlaceInfo> near;
  if (!near_name.empty()) near = place(near_name);
  std::vector<ObjectCandidate> near_candidates;
  std::vector<ObjectCandidate> far_candidates;
  auto add_unique = [](std::vector<ObjectCandidate>& list, ObjectCandidate candidate) {
    for (const auto& existing : list) {
      if (same_name(existing.object, candidate.object) && same_name(existing.location, candidate.location)) return;
    }
    list.push_back(std::move(candidate));
  };

  std::vector<const world::Object*> matches;
  const bool named_object = is_object(object_or_category);
  for (const auto& object : world_.semantic().objects) {
    bool match = named_object ? same_name(object.name, object_or_category) ||
                                    std::any_of(object.synonyms.begin(), object.synonyms.end(),
                                                [&](const auto& s) { return same_name(s, object_or_category); })
                              : world_.category_matches(object.category, object_or_category);
    if (match) matches.push_back(&object);
  }
  for (const auto* object : matches) {
    if (object->placement.location.empty()) continue;
    const auto* location = world_.location(object->placement.location);
    if (location == nullptr) continue;
    ObjectCandidate candidate{object->name, location->name, "seen on the " + location->name + " in the map"};
    add_unique(location_is_near(location->id, near) ? near_candidates : far_candidates, std::move(candidate));
  }
  // A location the person named is where they expect it: look there even when the map has not
  // seen it there.
  if (near && near->kind != PlaceKind::room && near_candidates.empty()) {
    add_unique(near_candidates, {named_object ? std::string(object_or_category) : std::string{}, near->name,
                                 "you said it is on the " + near->name});
  }
  // Where such things are usually kept (the knowledge base's usual places).
  auto category = named_object ? category_of(object_or_category) : std::string(object_or_category);
  for (const auto& usual : usual_places(category)) {
    auto usual_place = place(usual);
    if (!usual_place || usual_place->kind == PlaceKind::room) continue;
    auto location = world_.find(usual_place->name, world::EntityKind::location);
    if (!location) continue;
    ObjectCandidate candidate{named_object ? std::string(object_or_category) : std::string{}, usual_place->name,
                              (category.empty() ? std::string("it") : category) + " is usually kept on the " +
                                  usual_place->name};
    add_unique(location_is_near(location->id, near) ? near_candidates : far_candidates, std::move(candidate));
  }
  near_candidates.insert(near_candidates.end(), far_candidates.begin(), far_candidates.end());
  return near_candidates;
}

std::vector<std::string> WorldMapView::usual_places(std::string_view object_or_category) const {
  if (knowledge_ == nullptr || object_or_category.empty()) return {};
  std::string category(object_or_category);
  if (!knowledge_->find(category)) category = category_of(object_or_category);
  auto id = knowledge_->find(category);
  if (!id) return {};
  return knowledge_->usual_places(*id);
}

std::optional<std::string> WorldMapView::person_place(std::string_view name) const {
  for (const auto& person : world_.semantic().people) {
    if (!same_name(person.name, name)) continue;
    if (!person.location.empty()) {
      auto location_name = world_.name_of(person.location);
      if (!location_name.empty()) return location_name;
    }
    if (const auto* room = world_.room_at(person.position.position())) return room->name;
  }
  return std::nullopt;
}

PlaceDistance straight_line_distances(const world::World& map, world::Point2 operator_at) {
  return [&map, operator_at](const std::string& from, const std::string& to) -> std::optional<double> {
    auto where = [&](const std::string& place) -> std::optional<world::Point2> {
      if (place == "me") return operator_at;
      auto found = map.find(place);
      return found ? map.position_of(found->id) : std::nullopt;
    };
    auto a = where(from), b = where(to);
    if (!a || !b) return std::nullopt;
    return world::distance(*a, *b);
  };
}

}  // namespace errand::planner
