#pragma once
// What the planner asks of the robot's map and knowledge base while it verifies and completes
// frames (thesis 3.2.7). The planner reads the world only through this view, so that it plans
// on the robot's *belief* (its semantic map), never on the simulator's ground truth; WorldMapView
// (world_map_view.hpp) implements it over errand::world::World and the knowledge base.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace errand::planner {

enum class PlaceKind { room, location, door };

struct PlaceInfo {
  std::string name;  // the world's display name ("bedside table")
  PlaceKind kind = PlaceKind::location;
  std::string room;  // the room it stands in (itself for a room); empty for the doors of the home
};

// A door of the home as the map knows it: its display name and the rooms on its two sides
// (display names; one empty for a door of the home on the outer wall).
struct DoorInfo {
  std::string name;
  std::string room_a;
  std::string room_b;
};

// An object the robot may find: which one, where, and why the planner thinks so.
struct ObjectCandidate {
  std::string object;    // the world's object name ("plate")
  std::string location;  // where to look ("tv stand")
  std::string reason;    // "seen there in the map", "drinks are usually kept there"
};

class MapView {
 public:
  virtual ~MapView() = default;

  // A room, location or door by its name or synonym; nullopt when the map has no such place.
  [[nodiscard]] virtual std::optional<PlaceInfo> place(std::string_view name) const = 0;
  // The room that contains the point (point in room polygon), nullopt outside every room.
  [[nodiscard]] virtual std::optional<std::string> room_at(double x, double y) const = 0;
  // Every room, nearest first from `from_room` along the room graph (through open doors); the
  // start room first. Unreachable rooms come last.
  [[nodiscard]] virtual std::vector<std::string> rooms_nearest_first(std::string_view from_room) const = 0;

  [[nodiscard]] virtual bool is_object(std::string_view name) const = 0;
  [[nodiscard]] virtual bool is_category(std::string_view name) const = 0;
  // The knowledge-base category of a world object ("drink" for "cola"); empty when unknown.
  [[nodiscard]] virtual std::string category_of(std::string_view object) const = 0;
  // Is `category` the category `ancestor` or one below it ("cola" is a drink, a drink is food)?
  // Maps without a hierarchy compare the names.
  [[nodiscard]] virtual bool category_is_a(std::string_view category, std::string_view ancestor) const;

  // Candidate objects for an object name or a category, ranked: objects the map has seen first
  // (at `near` when it is given: a room or location), then the usual places of the category.
  [[nodiscard]] virtual std::vector<ObjectCandidate> object_candidates(std::string_view object_or_category,
                                                                       std::string_view near) const = 0;
  // Where things of this category (or this object's category) are usually kept, best first.
  [[nodiscard]] virtual std::vector<std::string> usual_places(std::string_view object_or_category) const = 0;
  // The locations of a room that objects can be put on, in the map's order; maps that do not
  // know return none.
  [[nodiscard]] virtual std::vector<std::string> surfaces_in(std::string_view room) const;
  // The doors of the map, in its order; maps that do not know doors return none.
  [[nodiscard]] virtual std::vector<DoorInfo> doors() const;
  // Where the map last saw the person of that name: a location or room; nullopt when unknown.
  [[nodiscard]] virtual std::optional<std::string> person_place(std::string_view name) const = 0;
};

}  // namespace errand::planner
