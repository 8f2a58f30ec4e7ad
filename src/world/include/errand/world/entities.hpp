#pragma once
// The semantic layers of errand's world model: rooms, doors between rooms, locations (furniture
// and the doors of the home), objects and people. Every entity has a stable id (unique across
// the whole world, compared exactly), a display name and optional synonyms (compared with
// errand::normalize_name). Categories are knowledge-base category names.
//
// These are plain structs so that importers and generators can build a world in code:
//   SemanticMap map;
//   map.rooms.push_back({.id = "kitchen", .name = "kitchen", .outline = {{0, 0}, {4, 0}, {4, 3}, {0, 3}}});
//   World world(std::move(map), std::move(grid), knowledge);

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/world/geometry.hpp"

namespace errand::world {

enum class EntityKind { room, door, location, object, person };

[[nodiscard]] const char* to_string(EntityKind kind);

// A reference to one entity of the world.
struct EntityRef {
  EntityKind kind = EntityKind::room;
  std::string id{};

  friend bool operator==(const EntityRef&, const EntityRef&) = default;
};

struct Room {
  std::string id{};
  std::string name{};
  std::vector<std::string> synonyms{};
  std::string category = "room";  // e.g. "room", "corridor"
  Polygon outline{};
  // Proposed from the map by the room segmentation (`world new --segment`) and not yet accepted
  // by a person. The robot uses it like any room; the studio marks it until it is accepted.
  bool proposed = false;

  friend bool operator==(const Room&, const Room&) = default;
};

// A doorway between two rooms. `passage` is one point or a segment (two points) on the shared
// boundary of the two rooms.
struct Door {
  std::string id{};
  std::string name{};
  std::vector<std::string> synonyms{};
  std::string category = "door";
  std::string room_a{};
  std::string room_b{};
  std::vector<Point2> passage{};
  bool open = true;

  [[nodiscard]] Point2 midpoint() const;
  friend bool operator==(const Door&, const Door&) = default;
};

// How an object or a location volume holds things.
enum class Relation { on, in };

[[nodiscard]] const char* to_string(Relation relation);
[[nodiscard]] std::optional<Relation> relation_from_string(std::string_view text);

// Furniture, appliances, and the doors of the home (entrance, exit). `room` is the room the
// location declares it stands in; it may be empty for the doors of the home, which stand on the
// outer wall.
struct Location {
  std::string id{};
  std::string name{};
  std::vector<std::string> synonyms{};
  std::string category{};
  std::string room{};
  Polygon footprint{};
  bool placeable = false;           // whether objects may be put on it (the "(p)" of RoboCup lists)
  std::vector<Relation> volumes{};    // which volumes hold objects: on top of it, inside it

  [[nodiscard]] bool has_volume(Relation relation) const;
  friend bool operator==(const Location&, const Location&) = default;
};

// Size of an object's bounding box in metres.
struct Size3 {
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;

  [[nodiscard]] double volume() const { return length * width * height; }
  // The smallest of the three: what "the thinnest" compares.
  [[nodiscard]] double thickness() const;
  friend bool operator==(const Size3&, const Size3&) = default;
};

// Where an object is: on or in a location (`location` set), or lying at a position of the map
// (`location` empty, `position` set). An object on a location may also carry its position.
struct ObjectPlacement {
  std::string location{};
  Relation relation = Relation::on;
  std::optional<Point2> position{};

  friend bool operator==(const ObjectPlacement&, const ObjectPlacement&) = default;
};

struct Object {
  std::string id{};
  std::string name{};
  std::vector<std::string> synonyms{};
  std::string category{};
  std::optional<Size3> size{};
  std::optional<double> weight{};  // kilograms
  ObjectPlacement placement{};

  friend bool operator==(const Object&, const Object&) = default;
};

struct Clothing {
  std::string color{};
  std::string garment{};

  friend bool operator==(const Clothing&, const Clothing&) = default;
};

struct Person {
  std::string id{};
  std::string name{};  // the person's name, e.g. "Jane"
  std::vector<std::string> synonyms{};
  std::string category = "person";
  std::string pose{};     // knowledge-base pose name, e.g. "sitting"; empty when unknown
  std::string gesture{};  // knowledge-base gesture name, e.g. "waving"; empty when none
  std::vector<Clothing> clothing{};
  Pose2D position{};
  std::string location{};  // the location they are at, e.g. "sofa"; empty when none
  // What they answer when asked: question or topic -> answer.
  std::map<std::string, std::string> answers{};

  friend bool operator==(const Person&, const Person&) = default;
};

// What the home is known to have but not yet where: an arena's rooms, furniture and objects
// imported onto a recorded map (`world import-robocup --map`), waiting to be placed in the
// studio. They take no part in commands until placed, but their ids are taken like any other.
struct Unplaced {
  std::vector<Room> rooms{};          // without outlines
  std::vector<Location> locations{};  // without footprints; `room` is the room the arena names
  std::vector<Object> objects{};      // `placement.location`: where it usually is, or empty

  [[nodiscard]] bool empty() const { return rooms.empty() && locations.empty() && objects.empty(); }
  [[nodiscard]] std::size_t size() const { return rooms.size() + locations.size() + objects.size(); }
  friend bool operator==(const Unplaced&, const Unplaced&) = default;
};

// All semantic layers of one world, as they are written in semantic.yaml.
struct SemanticMap {
  std::string name{};  // the world's display name, e.g. the arena's
  std::vector<Room> rooms{};
  std::vector<Door> doors{};
  std::vector<Location> locations{};
  std::vector<Object> objects{};
  std::vector<Person> people{};
  Unplaced unplaced{};

  friend bool operator==(const SemanticMap&, const SemanticMap&) = default;
};

}  // namespace errand::world
