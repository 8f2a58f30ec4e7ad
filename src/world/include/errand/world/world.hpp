#pragma once
// errand's world model: the occupancy grid, the semantic layers, and the questions the language
// grounding, the planner and the simulator ask of them: which room is this point in, which
// drinks are on the cabinet, where is the nearest trash bin, how do I get from the bedroom to the
// kitchen, is this pose free. Changes come in batches (UpdateRequest, like ed's) that are applied
// atomically and bump the world's revision.
//
// Pointers and references returned by queries stay valid until the next apply().

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <variant>
#include <vector>

#include "errand/common/error.hpp"
#include "errand/world/entities.hpp"
#include "errand/world/geometry.hpp"
#include "errand/world/occupancy_grid.hpp"

namespace errand::knowledge {
class KnowledgeBase;
}

namespace errand::world {

// Which entities a query selects. Empty fields do not filter.
struct Selector {
  std::optional<EntityKind> kind{};
  // Category name; entities of any descendant category match too (with a knowledge base).
  std::string category{};
  // Room id: entities standing in that room (locations by footprint or declaration, objects
  // through their location or position, people by position, doors joining it).
  std::string room{};
  // Location id: objects on or in that location, people at it.
  std::string location{};
  std::optional<Relation> relation{};  // with `location`: only on, or only in
};

struct NearestResult {
  EntityRef entity{};
  double distance = 0.0;  // metres from the query point to the entity (0 inside a footprint)
};

struct RoomPathOptions {
  bool through_closed_doors = false;
};

// Rooms from start to goal through doors; doors[i] joins rooms[i] and rooms[i + 1]. length is
// the walk from the start room's interior point through each door's midpoint to the goal's.
struct RoomPath {
  std::vector<std::string> rooms{};
  std::vector<std::string> doors{};
  double length = 0.0;
};

struct RoomLink {
  std::string door{};
  std::string room{};  // the room on the other side
  bool open = true;
};

// One batch of changes, applied all or nothing by World::apply.
class UpdateRequest {
 public:
  struct Remove {
    std::string id{};
  };
  struct MoveObject {
    std::string id{};
    ObjectPlacement placement{};
  };
  struct MovePerson {
    std::string id{};
    Pose2D position{};
    std::string location{};
  };
  struct SetDoorOpen {
    std::string id{};
    bool open = true;
  };
  struct SetGrid {
    OccupancyGrid grid{};
  };
  // add: the id must be new. put: adds, or replaces the entity with that id (same kind).
  struct Add {
    std::variant<Room, Door, Location, Object, Person> entity{};
    bool replace = false;
  };
  using Change = std::variant<Add, Remove, MoveObject, MovePerson, SetDoorOpen, SetGrid>;

  UpdateRequest& add(Room room);
  UpdateRequest& add(Door door);
  UpdateRequest& add(Location location);
  UpdateRequest& add(Object object);
  UpdateRequest& add(Person person);
  UpdateRequest& put(Room room);
  UpdateRequest& put(Door door);
  UpdateRequest& put(Location location);
  UpdateRequest& put(Object object);
  UpdateRequest& put(Person person);
  UpdateRequest& remove(std::string id);
  UpdateRequest& move_object(std::string id, ObjectPlacement placement);
  UpdateRequest& move_person(std::string id, Pose2D position, std::string location = {});
  UpdateRequest& set_door_open(std::string id, bool open);
  UpdateRequest& set_grid(OccupancyGrid grid);

  [[nodiscard]] const std::vector<Change>& changes() const { return changes_; }
  [[nodiscard]] bool empty() const { return changes_.empty(); }

 private:
  std::vector<Change> changes_{};
};

struct UpdateResult {
  bool applied = false;
  std::uint64_t revision = 0;           // the world's revision after the call
  std::vector<Diagnostic> problems;     // why the batch was refused (codes as in validate())
};

class World {
 public:
  World();
  // Builds a world from its layers. The knowledge base, when given, resolves category
  // descendants in queries and is what validate() checks categories against.
  explicit World(SemanticMap map, OccupancyGrid grid = {},
                 std::shared_ptr<const knowledge::KnowledgeBase> knowledge = nullptr);
  ~World();
  World(const World& other);
  World& operator=(const World& other);
  World(World&& other) noexcept;
  World& operator=(World&& other) noexcept;

  [[nodiscard]] const SemanticMap& semantic() const { return map_; }
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }
  [[nodiscard]] const std::shared_ptr<const knowledge::KnowledgeBase>& knowledge() const { return knowledge_; }
  void set_knowledge(std::shared_ptr<const knowledge::KnowledgeBase> knowledge);

  // Bumped by every applied UpdateRequest.
  [[nodiscard]] std::uint64_t revision() const { return revision_; }
  // The world revision at which the entity was last added or changed; 0 for unknown ids.
  [[nodiscard]] std::uint64_t entity_revision(std::string_view id) const;
  // The world revision at which the grid was last replaced (0: as built or loaded).
  [[nodiscard]] std::uint64_t grid_revision() const { return grid_revision_; }

  // --- Look-up by id --------------------------------------------------------------------
  [[nodiscard]] const Room* room(std::string_view id) const;
  [[nodiscard]] const Door* door(std::string_view id) const;
  [[nodiscard]] const Location* location(std::string_view id) const;
  [[nodiscard]] const Object* object(std::string_view id) const;
  [[nodiscard]] const Person* person(std::string_view id) const;
  [[nodiscard]] std::optional<EntityKind> kind_of(std::string_view id) const;
  [[nodiscard]] std::string name_of(std::string_view id) const;      // display name; empty if unknown
  [[nodiscard]] std::string category_of(std::string_view id) const;  // empty if unknown

  // --- Look-up by name ------------------------------------------------------------------
  // Every entity whose id, name or a synonym equals the word (normalized), ids first, then in
  // the order rooms, locations, doors, objects, people, each in file order.
  [[nodiscard]] std::vector<EntityRef> find_all(std::string_view word) const;
  // The first of find_all, optionally of one kind.
  [[nodiscard]] std::optional<EntityRef> find(std::string_view word,
                                              std::optional<EntityKind> kind = std::nullopt) const;

  // --- Space ----------------------------------------------------------------------------
  // The room whose outline covers the point (edges and vertices count as inside). On a wall
  // shared by several rooms the room with the lowest id (byte order) wins; nullptr outside.
  [[nodiscard]] const Room* room_at(Point2 point) const;
  // Every room that covers the point, lowest id first.
  [[nodiscard]] std::vector<const Room*> rooms_at(Point2 point) const;
  // Where an entity is: a room's and a location's interior point, a door's midpoint, an
  // object's position (or its location's), a person's position.
  [[nodiscard]] std::optional<Point2> position_of(std::string_view id) const;
  // The room an entity is in: a location's declared room (else the room under its
  // footprint), an object's location's room (else the room at its position), a person's room.
  [[nodiscard]] const Room* room_of(std::string_view id) const;

  // --- Selection ------------------------------------------------------------------------
  [[nodiscard]] std::vector<EntityRef> select(const Selector& selector) const;
  [[nodiscard]] std::vector<const Location*> locations(const Selector& selector = {}) const;
  [[nodiscard]] std::vector<const Object*> objects(const Selector& selector = {}) const;
  [[nodiscard]] std::vector<const Person*> people(const Selector& selector = {}) const;
  // True when `category` is `ancestor` or one of its descendants (exact name match without a
  // knowledge base).
  [[nodiscard]] bool category_matches(std::string_view category, std::string_view ancestor) const;
  // The entity selected by the selector nearest to the point; ties go to the lowest id.
  [[nodiscard]] std::optional<NearestResult> nearest(Point2 point, const Selector& selector) const;

  // --- Topology -------------------------------------------------------------------------
  // Doors out of a room and the rooms behind them, in door id order.
  [[nodiscard]] std::vector<RoomLink> room_links(std::string_view room_id) const;
  // Shortest walk between two rooms through doors (Dijkstra); nullopt when unreachable or
  // either room is unknown. A path from a room to itself is that one room.
  [[nodiscard]] std::optional<RoomPath> room_path(std::string_view from_room, std::string_view to_room,
                                                  const RoomPathOptions& options = {}) const;

  // --- Metric layer ---------------------------------------------------------------------
  // True when the grid cell under the point is free (false outside the grid or without one).
  [[nodiscard]] bool is_free(Point2 point) const;
  // True when every cell within `radius` metres of the pose's position is free.
  [[nodiscard]] bool is_free(const Pose2D& pose, double radius = 0.0) const;

  // --- Checking and changing ------------------------------------------------------------
  // Every problem of the world (see docs/world-format.md for the codes), errors and warnings,
  // sorted by entity id then code.
  [[nodiscard]] std::vector<Diagnostic> validate() const;
  // Applies the whole batch or nothing; on success bumps revision() once.
  UpdateResult apply(const UpdateRequest& request);

 private:
  struct Index;
  void rebuild_index();

  SemanticMap map_{};
  OccupancyGrid grid_{};
  std::shared_ptr<const knowledge::KnowledgeBase> knowledge_{};
  std::uint64_t revision_ = 0;
  std::uint64_t grid_revision_ = 0;
  std::unordered_map<std::string, std::uint64_t> entity_revisions_{};
  std::unique_ptr<Index> index_{};
};

// Validation of layers without building a World (the knowledge base may be null: categories
// are then not checked).
[[nodiscard]] std::vector<Diagnostic> validate(const SemanticMap& map, const knowledge::KnowledgeBase* knowledge);

}  // namespace errand::world
