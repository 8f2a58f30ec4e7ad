// World::apply: one batch of changes, all or nothing, like ed's UpdateRequest.

#include <set>
#include <unordered_map>

#include "errand/world/world.hpp"
#include "world_index.hpp"
#include "world_rules.hpp"

namespace errand::world {

namespace {

EntityKind kind_of_entity(const std::variant<Room, Door, Location, Object, Person>& entity) {
  switch (entity.index()) {
    case 0: return EntityKind::room;
    case 1: return EntityKind::door;
    case 2: return EntityKind::location;
    case 3: return EntityKind::object;
    default: return EntityKind::person;
  }
}

const std::string& id_of(const std::variant<Room, Door, Location, Object, Person>& entity) {
  return std::visit([](const auto& e) -> const std::string& { return e.id; }, entity);
}

// The batch applied to a copy of the layers; entities removed are only marked until the end,
// so that indices stay valid while the batch runs.
class Draft {
 public:
  explicit Draft(const SemanticMap& map) : map_(map) {
    index(map_.rooms, EntityKind::room);
    index(map_.doors, EntityKind::door);
    index(map_.locations, EntityKind::location);
    index(map_.objects, EntityKind::object);
    index(map_.people, EntityKind::person);
    for (const auto& e : map_.unplaced.rooms) unplaced_ids_.insert(e.id);
    for (const auto& e : map_.unplaced.locations) unplaced_ids_.insert(e.id);
    for (const auto& e : map_.unplaced.objects) unplaced_ids_.insert(e.id);
  }

  void problem(const std::string& id, const char* code, std::string message) {
    problems_.push_back({Severity::error, id, code, std::move(message), {}});
  }

  void add(const UpdateRequest::Add& change) {
    const std::string& id = id_of(change.entity);
    EntityKind kind = kind_of_entity(change.entity);
    if (id.empty()) return problem(id, "missing_id", "an entity to add has no id");
    // An unplaced entity owns its id: placing it is the studio's edit, not a run-time update.
    if (unplaced_ids_.count(id) > 0) {
      return problem(id, "duplicate_id", "the id '" + id + "' belongs to an entity not placed on the map yet");
    }
    auto found = ids_.find(id);
    if (found != ids_.end()) {
      if (!change.replace) return problem(id, "duplicate_id", "the id '" + id + "' is already in the world");
      if (found->second.first != kind) {
        return problem(id, "kind_mismatch", "'" + id + "' is a " + to_string(found->second.first) + ", not a " + to_string(kind));
      }
      std::visit([&](const auto& e) { replace_at(found->second.second, e); }, change.entity);
    } else {
      std::visit([&](const auto& e) { append(e, kind); }, change.entity);
    }
    touched_.insert(id);
  }

  void remove(const std::string& id) {
    auto found = ids_.find(id);
    if (found == ids_.end()) return problem(id, "unknown_reference", "cannot remove '" + id + "': no such entity");
    removed_.insert(found->second);
    removed_ids_.insert(id);
    touched_.erase(id);
    ids_.erase(found);
  }

  template <typename Entity>
  Entity* find(const std::string& id, EntityKind kind, const char* action) {
    auto found = ids_.find(id);
    if (found == ids_.end() || found->second.first != kind) {
      problem(id, "unknown_reference", std::string("cannot ") + action + " '" + id + "': no such " + to_string(kind));
      return nullptr;
    }
    touched_.insert(id);
    return &vector_of<Entity>()[found->second.second];
  }

  // The layers without the removed entities.
  SemanticMap finish() && {
    compact(map_.rooms, EntityKind::room);
    compact(map_.doors, EntityKind::door);
    compact(map_.locations, EntityKind::location);
    compact(map_.objects, EntityKind::object);
    compact(map_.people, EntityKind::person);
    return std::move(map_);
  }

  std::vector<Diagnostic>& problems() { return problems_; }
  const std::set<std::string>& touched() const { return touched_; }
  const std::set<std::string>& removed_ids() const { return removed_ids_; }

 private:
  std::set<std::string> unplaced_ids_;
  template <typename Entity>
  std::vector<Entity>& vector_of() {
    if constexpr (std::is_same_v<Entity, Room>) return map_.rooms;
    else if constexpr (std::is_same_v<Entity, Door>) return map_.doors;
    else if constexpr (std::is_same_v<Entity, Location>) return map_.locations;
    else if constexpr (std::is_same_v<Entity, Object>) return map_.objects;
    else return map_.people;
  }

  template <typename Entity>
  void index(const std::vector<Entity>& entities, EntityKind kind) {
    for (std::size_t i = 0; i < entities.size(); ++i) ids_.emplace(entities[i].id, std::make_pair(kind, i));
  }

  template <typename Entity>
  void replace_at(std::size_t i, const Entity& entity) { vector_of<Entity>()[i] = entity; }

  template <typename Entity>
  void append(const Entity& entity, EntityKind kind) {
    auto& entities = vector_of<Entity>();
    ids_.emplace(entity.id, std::make_pair(kind, entities.size()));
    entities.push_back(entity);
  }

  template <typename Entity>
  void compact(std::vector<Entity>& entities, EntityKind kind) {
    std::vector<Entity> kept;
    kept.reserve(entities.size());
    for (std::size_t i = 0; i < entities.size(); ++i) {
      if (removed_.count({kind, i}) == 0) kept.push_back(std::move(entities[i]));
    }
    entities = std::move(kept);
  }

  SemanticMap map_;
  std::unordered_map<std::string, std::pair<EntityKind, std::size_t>> ids_;
  std::set<std::pair<EntityKind, std::size_t>> removed_;
  std::set<std::string> removed_ids_;
  std::set<std::string> touched_;
  std::vector<Diagnostic> problems_;
};

// References out of the changed entities, and references left pointing at removed ones.
void check_references(const World& candidate, const std::set<std::string>& touched,
                      const std::set<std::string>& removed, std::vector<Diagnostic>& problems) {
  auto refused = [&](const std::string& id, std::string message) {
    problems.push_back({Severity::error, id, "unknown_reference", std::move(message), {}});
  };
  const SemanticMap& map = candidate.semantic();
  for (const Object& object : map.objects) {
    if (touched.count(object.id) > 0) {
      for (Diagnostic& d : object_placement_problems(candidate, object)) problems.push_back(std::move(d));
    } else if (removed.count(object.placement.location) > 0 && candidate.location(object.placement.location) == nullptr) {
      refused(object.id, "object '" + object.id + "' is still " + to_string(object.placement.relation) + " removed '" +
                             object.placement.location + "'");
    }
  }
  for (const Location& location : map.locations) {
    bool check = touched.count(location.id) > 0 || removed.count(location.room) > 0;
    if (check && !location.room.empty() && candidate.room(location.room) == nullptr) {
      refused(location.id, "location '" + location.id + "' is in unknown room '" + location.room + "'");
    }
  }
  for (const Door& door : map.doors) {
    bool check = touched.count(door.id) > 0 || removed.count(door.room_a) > 0 || removed.count(door.room_b) > 0;
    for (const std::string& side : {door.room_a, door.room_b}) {
      if (check && candidate.room(side) == nullptr) refused(door.id, "door '" + door.id + "' joins unknown room '" + side + "'");
    }
  }
  for (const Person& person : map.people) {
    bool check = touched.count(person.id) > 0 || removed.count(person.location) > 0;
    if (check && !person.location.empty() && candidate.location(person.location) == nullptr) {
      refused(person.id, "person '" + person.id + "' is at unknown location '" + person.location + "'");
    }
  }
}

}  // namespace

UpdateResult World::apply(const UpdateRequest& request) {
  Draft draft(map_);
  std::optional<OccupancyGrid> new_grid;
  for (const UpdateRequest::Change& change : request.changes()) {
    if (const auto* add = std::get_if<UpdateRequest::Add>(&change)) {
      draft.add(*add);
    } else if (const auto* remove = std::get_if<UpdateRequest::Remove>(&change)) {
      draft.remove(remove->id);
    } else if (const auto* move = std::get_if<UpdateRequest::MoveObject>(&change)) {
      if (Object* object = draft.find<Object>(move->id, EntityKind::object, "move")) object->placement = move->placement;
    } else if (const auto* walk = std::get_if<UpdateRequest::MovePerson>(&change)) {
      if (Person* person = draft.find<Person>(walk->id, EntityKind::person, "move")) {
        person->position = walk->position;
        person->location = walk->location;
      }
    } else if (const auto* door = std::get_if<UpdateRequest::SetDoorOpen>(&change)) {
      if (Door* found = draft.find<Door>(door->id, EntityKind::door, "open or close")) found->open = door->open;
    } else if (const auto* grid = std::get_if<UpdateRequest::SetGrid>(&change)) {
      new_grid = grid->grid;
    }
  }
  UpdateResult result;
  result.revision = revision_;
  if (!draft.problems().empty()) {
    result.problems = std::move(draft.problems());
    return result;
  }
  std::set<std::string> touched = draft.touched();
  std::set<std::string> removed = draft.removed_ids();
  World candidate(std::move(draft).finish(), {}, knowledge_);
  check_references(candidate, touched, removed, result.problems);
  if (!result.problems.empty()) return result;

  map_ = std::move(candidate.map_);
  index_ = std::move(candidate.index_);
  ++revision_;
  if (new_grid) {
    grid_ = std::move(*new_grid);
    grid_revision_ = revision_;
  }
  for (const std::string& id : removed) entity_revisions_.erase(id);
  for (const std::string& id : touched) entity_revisions_[id] = revision_;
  result.applied = true;
  result.revision = revision_;
  return result;
}

}  // namespace errand::world
