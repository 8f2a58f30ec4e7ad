#include "errand/world/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

#include <boost/iterator/function_output_iterator.hpp>

#include "errand/common/text.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "world_index.hpp"

namespace errand::world {

namespace bgi = boost::geometry::index;

// --- UpdateRequest ------------------------------------------------------------------------

UpdateRequest& UpdateRequest::add(Room room) { changes_.emplace_back(Add{std::move(room), false}); return *this; }
UpdateRequest& UpdateRequest::add(Door door) { changes_.emplace_back(Add{std::move(door), false}); return *this; }
UpdateRequest& UpdateRequest::add(Location location) { changes_.emplace_back(Add{std::move(location), false}); return *this; }
UpdateRequest& UpdateRequest::add(Object object) { changes_.emplace_back(Add{std::move(object), false}); return *this; }
UpdateRequest& UpdateRequest::add(Person person) { changes_.emplace_back(Add{std::move(person), false}); return *this; }
UpdateRequest& UpdateRequest::put(Room room) { changes_.emplace_back(Add{std::move(room), true}); return *this; }
UpdateRequest& UpdateRequest::put(Door door) { changes_.emplace_back(Add{std::move(door), true}); return *this; }
UpdateRequest& UpdateRequest::put(Location location) { changes_.emplace_back(Add{std::move(location), true}); return *this; }
UpdateRequest& UpdateRequest::put(Object object) { changes_.emplace_back(Add{std::move(object), true}); return *this; }
UpdateRequest& UpdateRequest::put(Person person) { changes_.emplace_back(Add{std::move(person), true}); return *this; }

UpdateRequest& UpdateRequest::remove(std::string id) {
  changes_.emplace_back(Remove{std::move(id)});
  return *this;
}
UpdateRequest& UpdateRequest::move_object(std::string id, ObjectPlacement placement) {
  changes_.emplace_back(MoveObject{std::move(id), std::move(placement)});
  return *this;
}
UpdateRequest& UpdateRequest::move_person(std::string id, Pose2D position, std::string location) {
  changes_.emplace_back(MovePerson{std::move(id), position, std::move(location)});
  return *this;
}
UpdateRequest& UpdateRequest::set_door_open(std::string id, bool open) {
  changes_.emplace_back(SetDoorOpen{std::move(id), open});
  return *this;
}
UpdateRequest& UpdateRequest::set_grid(OccupancyGrid grid) {
  changes_.emplace_back(SetGrid{std::move(grid)});
  return *this;
}

// --- Construction -------------------------------------------------------------------------

World::World() : index_(std::make_unique<Index>()) {}

World::World(SemanticMap map, OccupancyGrid grid, std::shared_ptr<const knowledge::KnowledgeBase> knowledge)
    : map_(std::move(map)), grid_(std::move(grid)), knowledge_(std::move(knowledge)), index_(std::make_unique<Index>()) {
  rebuild_index();
}

World::~World() = default;

World::World(const World& other)
    : map_(other.map_),
      grid_(other.grid_),
      knowledge_(other.knowledge_),
      revision_(other.revision_),
      grid_revision_(other.grid_revision_),
      entity_revisions_(other.entity_revisions_),
      index_(std::make_unique<Index>(*other.index_)) {}

World& World::operator=(const World& other) {
  if (this != &other) {
    World copy(other);
    *this = std::move(copy);
  }
  return *this;
}

World::World(World&& other) noexcept = default;
World& World::operator=(World&& other) noexcept = default;

void World::set_knowledge(std::shared_ptr<const knowledge::KnowledgeBase> knowledge) { knowledge_ = std::move(knowledge); }

std::uint64_t World::entity_revision(std::string_view id) const {
  auto found = entity_revisions_.find(std::string(id));
  return found == entity_revisions_.end() ? 0 : found->second;
}

namespace {

Point2 place_of(const Polygon& outline) {
  if (outline.size() >= 3) return interior_point(outline);
  return centroid(outline);
}

template <typename Entity>
void index_names(std::unordered_map<std::string, std::vector<EntityRef>>& by_name, const Entity& entity, EntityKind kind) {
  EntityRef ref{kind, entity.id};
  auto add = [&](const std::string& word) {
    auto& refs = by_name[normalize_name(word)];
    if (std::find(refs.begin(), refs.end(), ref) == refs.end()) refs.push_back(ref);
  };
  add(entity.name);
  for (const auto& synonym : entity.synonyms) add(synonym);
}

}  // namespace

void World::rebuild_index() {
  auto index = std::make_unique<Index>();
  std::vector<Index::RoomEntry> boxes;
  boxes.reserve(map_.rooms.size());
  index->room_interior.reserve(map_.rooms.size());
  for (std::size_t i = 0; i < map_.rooms.size(); ++i) {
    const Polygon& outline = map_.rooms[i].outline;
    if (outline.size() >= 3) boxes.emplace_back(detail::to_boost(bounding_box(outline)), i);
    index->room_shapes.push_back(detail::to_boost(outline));
    index->room_interior.push_back(place_of(outline));
  }
  index->room_tree = decltype(index->room_tree)(boxes.begin(), boxes.end());  // packed build
  for (const Location& location : map_.locations) index->location_interior.push_back(place_of(location.footprint));

  auto add_ids = [&](const auto& entities, EntityKind kind) {
    for (std::size_t i = 0; i < entities.size(); ++i) {
      index->by_id.emplace(entities[i].id, std::make_pair(kind, i));  // the first of duplicates wins
      auto& refs = index->by_normalized_id[normalize_name(entities[i].id)];
      EntityRef ref{kind, entities[i].id};
      if (std::find(refs.begin(), refs.end(), ref) == refs.end()) refs.push_back(ref);
    }
  };
  add_ids(map_.rooms, EntityKind::room);
  add_ids(map_.locations, EntityKind::location);
  add_ids(map_.doors, EntityKind::door);
  add_ids(map_.objects, EntityKind::object);
  add_ids(map_.people, EntityKind::person);
  for (const Room& room : map_.rooms) index_names(index->by_name, room, EntityKind::room);
  for (const Location& location : map_.locations) index_names(index->by_name, location, EntityKind::location);
  for (const Door& door : map_.doors) index_names(index->by_name, door, EntityKind::door);
  for (const Object& object : map_.objects) index_names(index->by_name, object, EntityKind::object);
  for (const Person& person : map_.people) index_names(index->by_name, person, EntityKind::person);
  index_ = std::move(index);
}

// --- Look-up by id ------------------------------------------------------------------------

namespace {

template <typename Entity>
const Entity* lookup(const std::unordered_map<std::string, std::pair<EntityKind, std::size_t>>& by_id,
                     const std::vector<Entity>& entities, std::string_view id, EntityKind kind) {
  auto found = by_id.find(std::string(id));
  if (found == by_id.end() || found->second.first != kind) return nullptr;
  return &entities[found->second.second];
}

}  // namespace

const Room* World::room(std::string_view id) const { return lookup(index_->by_id, map_.rooms, id, EntityKind::room); }
const Door* World::door(std::string_view id) const { return lookup(index_->by_id, map_.doors, id, EntityKind::door); }
const Location* World::location(std::string_view id) const {
  return lookup(index_->by_id, map_.locations, id, EntityKind::location);
}
const Object* World::object(std::string_view id) const { return lookup(index_->by_id, map_.objects, id, EntityKind::object); }
const Person* World::person(std::string_view id) const { return lookup(index_->by_id, map_.people, id, EntityKind::person); }

std::optional<EntityKind> World::kind_of(std::string_view id) const {
  auto found = index_->by_id.find(std::string(id));
  if (found == index_->by_id.end()) return std::nullopt;
  return found->second.first;
}

namespace {

template <typename Visitor>
auto visit_entity(const SemanticMap& map, EntityKind kind, std::size_t i, Visitor visitor) {
  switch (kind) {
    case EntityKind::room: return visitor(map.rooms[i]);
    case EntityKind::door: return visitor(map.doors[i]);
    case EntityKind::location: return visitor(map.locations[i]);
    case EntityKind::object: return visitor(map.objects[i]);
    case EntityKind::person: break;
  }
  return visitor(map.people[i]);
}

}  // namespace

std::string World::name_of(std::string_view id) const {
  auto found = index_->by_id.find(std::string(id));
  if (found == index_->by_id.end()) return {};
  return visit_entity(map_, found->second.first, found->second.second, [](const auto& e) { return e.name; });
}

std::string World::category_of(std::string_view id) const {
  auto found = index_->by_id.find(std::string(id));
  if (found == index_->by_id.end()) return {};
  return visit_entity(map_, found->second.first, found->second.second, [](const auto& e) { return e.category; });
}

// --- Look-up by name ----------------------------------------------------------------------

std::vector<EntityRef> World::find_all(std::string_view word) const {
  std::string key = normalize_name(word);
  std::vector<EntityRef> result;
  if (auto ids = index_->by_normalized_id.find(key); ids != index_->by_normalized_id.end()) result = ids->second;
  if (auto names = index_->by_name.find(key); names != index_->by_name.end()) {
    for (const EntityRef& ref : names->second) {
      if (std::find(result.begin(), result.end(), ref) == result.end()) result.push_back(ref);
    }
  }
  return result;
}

std::optional<EntityRef> World::find(std::string_view word, std::optional<EntityKind> kind) const {
  // An exact id first, so that ids stay unambiguous whatever the names say.
  if (auto found = index_->by_id.find(std::string(word)); found != index_->by_id.end()) {
    if (!kind || found->second.first == *kind) return EntityRef{found->second.first, std::string(word)};
  }
  for (EntityRef& ref : find_all(word)) {
    if (!kind || ref.kind == *kind) return std::move(ref);
  }
  return std::nullopt;
}

// --- Space --------------------------------------------------------------------------------

namespace {

// Calls visit(index of room) for every room whose bounding box holds the point. query() with an
// output iterator avoids the type-erased qbegin() iterators, several times slower here.
template <typename Tree, typename Visit>
void for_room_boxes_at(const Tree& tree, Point2 point, Visit visit) {
  tree.query(boost::geometry::index::intersects(detail::to_boost(point)),
             boost::make_function_output_iterator([&](const auto& entry) { visit(entry.second); }));
}

}  // namespace

std::vector<const Room*> World::rooms_at(Point2 point) const {
  std::vector<const Room*> result;
  if (!std::isfinite(point.x) || !std::isfinite(point.y)) return result;
  for_room_boxes_at(index_->room_tree, point, [&](std::size_t i) {
    if (boost::geometry::covered_by(detail::to_boost(point), index_->room_shapes[i])) result.push_back(&map_.rooms[i]);
  });
  std::sort(result.begin(), result.end(), [](const Room* a, const Room* b) { return a->id < b->id; });
  return result;
}

const Room* World::room_at(Point2 point) const {
  const Room* best = nullptr;
  if (!std::isfinite(point.x) || !std::isfinite(point.y)) return best;
  for_room_boxes_at(index_->room_tree, point, [&](std::size_t i) {
    const Room& candidate = map_.rooms[i];
    if ((best == nullptr || candidate.id < best->id) &&
        boost::geometry::covered_by(detail::to_boost(point), index_->room_shapes[i])) {
      best = &candidate;
    }
  });
  return best;
}

std::optional<Point2> World::position_of(std::string_view id) const {
  auto found = index_->by_id.find(std::string(id));
  if (found == index_->by_id.end()) return std::nullopt;
  std::size_t i = found->second.second;
  switch (found->second.first) {
    case EntityKind::room: return index_->room_interior[i];
    case EntityKind::door: return map_.doors[i].midpoint();
    case EntityKind::location: return index_->location_interior[i];
    case EntityKind::object: {
      const Object& object = map_.objects[i];
      if (object.placement.position) return object.placement.position;
      if (object.placement.location.empty() || object.placement.location == object.id) return std::nullopt;
      if (const Location* holder = location(object.placement.location)) return position_of(holder->id);
      return std::nullopt;
    }
    case EntityKind::person: return map_.people[i].position.position();
  }
  return std::nullopt;
}

const Room* World::room_of(std::string_view id) const {
  auto found = index_->by_id.find(std::string(id));
  if (found == index_->by_id.end()) return nullptr;
  std::size_t i = found->second.second;
  switch (found->second.first) {
    case EntityKind::room: return &map_.rooms[i];
    case EntityKind::door: return room(map_.doors[i].room_a);
    case EntityKind::location: {
      const Location& place = map_.locations[i];
      if (const Room* declared = room(place.room)) return declared;
      return room_at(index_->location_interior[i]);
    }
    case EntityKind::object: {
      const Object& object = map_.objects[i];
      if (const Location* holder = location(object.placement.location)) return room_of(holder->id);
      if (object.placement.position) return room_at(*object.placement.position);
      return nullptr;
    }
    case EntityKind::person: {
      const Person& person = map_.people[i];
      if (const Room* here = room_at(person.position.position())) return here;
      if (const Location* at = location(person.location)) return room_of(at->id);
      return nullptr;
    }
  }
  return nullptr;
}

// --- Selection ----------------------------------------------------------------------------

bool World::category_matches(std::string_view category, std::string_view ancestor) const {
  if (ancestor.empty()) return true;
  if (same_name(category, ancestor)) return true;
  if (knowledge_ == nullptr || category.empty()) return false;
  return knowledge_->is_a(category, ancestor);
}

namespace {

// A selector's room or location may be given by id or by name.
std::string resolve(const World& world, const std::string& word, EntityKind kind) {
  if (word.empty()) return word;
  auto ref = world.find(word, kind);
  return ref ? ref->id : word;
}

}  // namespace

std::vector<EntityRef> World::select(const Selector& selector) const {
  std::vector<EntityRef> result;
  const std::string room_id = resolve(*this, selector.room, EntityKind::room);
  const std::string location_id = resolve(*this, selector.location, EntityKind::location);
  auto wanted = [&](EntityKind kind) { return !selector.kind || *selector.kind == kind; };
  auto in_room = [&](std::string_view id) {
    if (room_id.empty()) return true;
    const Room* here = room_of(id);
    return here != nullptr && here->id == room_id;
  };
  auto category_ok = [&](const std::string& category) { return category_matches(category, selector.category); };

  if (wanted(EntityKind::room) && location_id.empty()) {
    for (const Room& r : map_.rooms) {
      if (category_ok(r.category) && (room_id.empty() || r.id == room_id)) result.push_back({EntityKind::room, r.id});
    }
  }
  if (wanted(EntityKind::location) && location_id.empty()) {
    for (const Location& l : map_.locations) {
      if (category_ok(l.category) && in_room(l.id)) result.push_back({EntityKind::location, l.id});
    }
  }
  if (wanted(EntityKind::door) && location_id.empty()) {
    for (const Door& d : map_.doors) {
      bool joins = room_id.empty() || d.room_a == room_id || d.room_b == room_id;
      if (category_ok(d.category) && joins) result.push_back({EntityKind::door, d.id});
    }
  }
  if (wanted(EntityKind::object)) {
    for (const Object& o : map_.objects) {
      if (!category_ok(o.category) || !in_room(o.id)) continue;
      if (!location_id.empty()) {
        if (o.placement.location != location_id) continue;
        if (selector.relation && o.placement.relation != *selector.relation) continue;
      }
      result.push_back({EntityKind::object, o.id});
    }
  }
  if (wanted(EntityKind::person)) {
    for (const Person& p : map_.people) {
      if (!category_ok(p.category) || !in_room(p.id)) continue;
      if (!location_id.empty() && p.location != location_id) continue;
      result.push_back({EntityKind::person, p.id});
    }
  }
  return result;
}

std::vector<const Location*> World::locations(const Selector& selector) const {
  Selector only = selector;
  only.kind = EntityKind::location;
  std::vector<const Location*> result;
  for (const EntityRef& ref : select(only)) {
    if (const auto* found = location(ref.id)) result.push_back(found);  // duplicate ids resolve to the first
  }
  return result;
}

std::vector<const Object*> World::objects(const Selector& selector) const {
  Selector only = selector;
  only.kind = EntityKind::object;
  std::vector<const Object*> result;
  for (const EntityRef& ref : select(only)) {
    if (const auto* found = object(ref.id)) result.push_back(found);  // duplicate ids resolve to the first
  }
  return result;
}

std::vector<const Person*> World::people(const Selector& selector) const {
  Selector only = selector;
  only.kind = EntityKind::person;
  std::vector<const Person*> result;
  for (const EntityRef& ref : select(only)) {
    if (const auto* found = person(ref.id)) result.push_back(found);  // duplicate ids resolve to the first
  }
  return result;
}

namespace {

double distance_to_segment(Point2 p, Point2 a, Point2 b) {
  return distance_to_boundary(Polygon{a, b}, p);
}

}  // namespace

std::optional<NearestResult> World::nearest(Point2 point, const Selector& selector) const {
  std::optional<NearestResult> best;
  for (EntityRef& ref : select(selector)) {
    double d = std::numeric_limits<double>::infinity();
    if (kind_of(ref.id) != ref.kind) continue;  // a duplicate id: only the first entity is reachable
    switch (ref.kind) {
      case EntityKind::room: d = distance_to_area(room(ref.id)->outline, point); break;
      case EntityKind::location: {
        const Polygon& footprint = location(ref.id)->footprint;
        d = footprint.size() >= 3 ? distance_to_area(footprint, point) : distance(point, *position_of(ref.id));
        break;
      }
      case EntityKind::door: {
        const Door* doorway = door(ref.id);
        if (doorway->passage.size() == 2) d = distance_to_segment(point, doorway->passage[0], doorway->passage[1]);
        else if (!doorway->passage.empty()) d = distance(point, doorway->passage[0]);
        break;
      }
      case EntityKind::object:
      case EntityKind::person:
        if (auto at = position_of(ref.id)) d = distance(point, *at);
        break;
    }
    if (!std::isfinite(d)) continue;
    if (!best || d < best->distance || (d == best->distance && ref.id < best->entity.id)) {
      best = NearestResult{std::move(ref), d};
    }
  }
  return best;
}

// --- Topology -----------------------------------------------------------------------------

namespace {

// Doors joining the room to another, in id order.
std::vector<const Door*> doors_of(const SemanticMap& map, std::string_view room_id) {
  std::vector<const Door*> doors;
  for (const Door& d : map.doors) {
    if (d.room_a != d.room_b && (d.room_a == room_id || d.room_b == room_id)) doors.push_back(&d);
  }
  std::sort(doors.begin(), doors.end(), [](const Door* a, const Door* b) { return a->id < b->id; });
  return doors;
}

}  // namespace

std::vector<RoomLink> World::room_links(std::string_view room_id) const {
  std::vector<RoomLink> links;
  for (const Door* d : doors_of(map_, room_id)) links.push_back({d->id, d->room_a == room_id ? d->room_b : d->room_a, d->open});
  return links;
}

std::optional<RoomPath> World::room_path(std::string_view from_room, std::string_view to_room,
                                         const RoomPathOptions& options) const {
  const Room* start = room(resolve(*this, std::string(from_room), EntityKind::room));
  const Room* goal = room(resolve(*this, std::string(to_room), EntityKind::room));
  if (start == nullptr || goal == nullptr) return std::nullopt;
  auto interior = [&](const std::string& id) { return *position_of(id); };

  // Dijkstra over rooms; the walk goes from a room's interior point to each door's midpoint.
  struct Reached {
    double cost = std::numeric_limits<double>::infinity();
    Point2 at{};
    std::string previous_room{};
    std::string door{};
  };
  std::map<std::string, Reached> reached;
  using Entry = std::pair<double, std::string>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> frontier;
  reached[start->id] = {0.0, interior(start->id), {}, {}};
  frontier.push({0.0, start->id});
  std::set<std::string> done;
  while (!frontier.empty()) {
    auto [cost, here] = frontier.top();
    frontier.pop();
    if (!done.insert(here).second) continue;
    if (here == goal->id) break;
    Point2 from = reached[here].at;
    for (const Door* link : doors_of(map_, here)) {
      const std::string& other = link->room_a == here ? link->room_b : link->room_a;
      if (!link->open && !options.through_closed_doors) continue;
      if (room(other) == nullptr || done.count(other) > 0) continue;
      Point2 through = link->midpoint();
      double next_cost = cost + distance(from, through);
      Reached& next = reached[other];
      if (next_cost < next.cost) {
        next = {next_cost, through, here, link->id};
        frontier.push({next_cost, other});
      }
    }
  }
  if (done.count(goal->id) == 0) return std::nullopt;
  RoomPath path;
  path.length = reached[goal->id].cost + distance(reached[goal->id].at, interior(goal->id));
  if (start == goal) path.length = 0.0;
  for (std::string at = goal->id; !at.empty(); at = reached[at].previous_room) {
    path.rooms.push_back(at);
    if (!reached[at].door.empty()) path.doors.push_back(reached[at].door);
  }
  std::reverse(path.rooms.begin(), path.rooms.end());
  std::reverse(path.doors.begin(), path.doors.end());
  return path;
}

// --- Metric layer -------------------------------------------------------------------------

bool World::is_free(Point2 point) const { return grid_.state_at(point) == CellState::free; }

bool World::is_free(const Pose2D& pose, double radius) const {
  Point2 center = pose.position();
  if (!is_free(center)) return false;
  if (!(radius > 0.0)) return true;
  double step = grid_.resolution();
  auto steps = static_cast<long>(std::ceil(radius / step));
  if (steps > 10000) return false;  // a footprint larger than any home: refuse rather than loop
  for (long i = -steps; i <= steps; ++i) {
    for (long j = -steps; j <= steps; ++j) {
      Point2 p{center.x + static_cast<double>(i) * step, center.y + static_cast<double>(j) * step};
      if (distance(p, center) <= radius && !is_free(p)) return false;
    }
  }
  return true;
}

}  // namespace errand::world
