#include "errand/studio/world_json.hpp"

#include <cmath>
#include <set>
#include <utility>

namespace errand::studio {

JsonShapeError::JsonShapeError(std::string path, std::string reason)
    : std::runtime_error(path.empty() ? reason : path + ": " + reason),
      path_(std::move(path)),
      reason_(std::move(reason)) {}

namespace {

using nlohmann::json;

// ---- Encoding -------------------------------------------------------------------------------

json point_json(world::Point2 point) { return {{"x", point.x}, {"y", point.y}}; }

json points_json(const std::vector<world::Point2>& points) {
  json list = json::array();
  for (const auto& point : points) list.push_back(point_json(point));
  return list;
}

json relations_json(const std::vector<world::Relation>& relations) {
  json list = json::array();
  for (auto relation : relations) list.push_back(world::to_string(relation));
  return list;
}

json room_json(const world::Room& room) {
  return {{"id", room.id},           {"name", room.name}, {"synonyms", room.synonyms},
          {"category", room.category}, {"outline", points_json(room.outline)}, {"proposed", room.proposed}};
}

json door_json(const world::Door& door) {
  return {{"id", door.id},         {"name", door.name},     {"synonyms", door.synonyms},
          {"category", door.category}, {"room_a", door.room_a}, {"room_b", door.room_b},
          {"passage", points_json(door.passage)}, {"open", door.open}};
}

json location_json(const world::Location& location) {
  return {{"id", location.id},
          {"name", location.name},
          {"synonyms", location.synonyms},
          {"category", location.category},
          {"room", location.room},
          {"footprint", points_json(location.footprint)},
          {"placeable", location.placeable},
          {"volumes", relations_json(location.volumes)}};
}

json object_json(const world::Object& object) {
  json placement = {{"location", object.placement.location},
                    {"relation", world::to_string(object.placement.relation)},
                    {"position", nullptr}};
  if (object.placement.position) placement["position"] = point_json(*object.placement.position);
  json size = nullptr;
  if (object.size) {
    size = {{"length", object.size->length}, {"width", object.size->width}, {"height", object.size->height}};
  }
  return {{"id", object.id},
          {"name", object.name},
          {"synonyms", object.synonyms},
          {"category", object.category},
          {"size", size},
          {"weight", object.weight ? json(*object.weight) : json(nullptr)},
          {"placement", placement}};
}

json person_json(const world::Person& person) {
  json clothing = json::array();
  for (const auto& item : person.clothing) clothing.push_back({{"color", item.color}, {"garment", item.garment}});
  return {{"id", person.id},
          {"name", person.name},
          {"synonyms", person.synonyms},
          {"category", person.category},
          {"pose", person.pose},
          {"gesture", person.gesture},
          {"clothing", clothing},
          {"position", {{"x", person.position.x}, {"y", person.position.y}, {"yaw", person.position.yaw}}},
          {"location", person.location},
          {"answers", person.answers}};
}

template <typename T, typename Encode>
json list_json(const std::vector<T>& items, Encode encode) {
  json list = json::array();
  for (const auto& item : items) list.push_back(encode(item));
  return list;
}

// ---- Decoding -------------------------------------------------------------------------------

// A view of one JSON value with the path that leads to it, so that every error says where.
class Reader {
 public:
  Reader(const json& value, std::string path) : value_(value), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& reason) const { throw JsonShapeError(path_, reason); }

  [[nodiscard]] const json& value() const { return value_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  // An object whose keys must all be among `allowed`.
  void expect_object(std::initializer_list<const char*> allowed,
                     const std::vector<std::string>& also_allowed = {}) const {
    if (!value_.is_object()) fail("expected an object, got " + type_name());
    std::set<std::string> known(allowed.begin(), allowed.end());
    known.insert(also_allowed.begin(), also_allowed.end());
    for (const auto& item : value_.items()) {
      if (known.count(item.key()) == 0) Reader(item.value(), child_path(item.key())).fail("unknown field");
    }
  }

  [[nodiscard]] bool has(const char* key) const { return value_.contains(key) && !value_.at(key).is_null(); }

  [[nodiscard]] Reader field(const char* key) const { return {value_.at(key), child_path(key)}; }

  [[nodiscard]] std::string string_field(const char* key, std::string fallback = {}) const {
    if (!has(key)) return fallback;
    return field(key).as_string();
  }
  [[nodiscard]] std::string required_string(const char* key) const {
    if (!has(key)) Reader(value_, child_path(key)).fail("missing");
    std::string text = field(key).as_string();
    if (text.empty()) field(key).fail("must not be empty");
    return text;
  }
  [[nodiscard]] bool bool_field(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    Reader item = field(key);
    if (!item.value_.is_boolean()) item.fail("expected true or false, got " + item.type_name());
    return item.value_.get<bool>();
  }
  [[nodiscard]] double number_field(const char* key, double fallback) const {
    if (!has(key)) return fallback;
    return field(key).as_number();
  }
  [[nodiscard]] std::vector<std::string> strings_field(const char* key) const {
    std::vector<std::string> result;
    if (!has(key)) return result;
    Reader list = field(key);
    list.expect_array();
    for (std::size_t i = 0; i < list.value_.size(); ++i) result.push_back(list.at(i).as_string());
    return result;
  }

  void expect_array() const {
    if (!value_.is_array()) fail("expected a list, got " + type_name());
  }
  [[nodiscard]] std::size_t size() const { return value_.size(); }
  [[nodiscard]] Reader at(std::size_t index) const {
    return {value_.at(index), path_ + "[" + std::to_string(index) + "]"};
  }

  [[nodiscard]] std::string as_string() const {
    if (!value_.is_string()) fail("expected a string, got " + type_name());
    return value_.get<std::string>();
  }
  [[nodiscard]] double as_number() const {
    if (!value_.is_number()) fail("expected a number, got " + type_name());
    double number = value_.get<double>();
    if (!std::isfinite(number)) fail("expected a finite number");
    return number;
  }

  [[nodiscard]] world::Point2 as_point() const {
    expect_object({"x", "y"});
    if (!has("x") || !has("y")) fail("a point needs both x and y");
    world::Point2 point{field("x").as_number(), field("y").as_number()};
    if (std::abs(point.x) > world::max_coordinate || std::abs(point.y) > world::max_coordinate) {
      fail("expected metres within 1000 km of the map's origin");
    }
    return point;
  }

  [[nodiscard]] std::vector<world::Point2> points_field(const char* key) const {
    std::vector<world::Point2> points;
    if (!has(key)) return points;
    Reader list = field(key);
    list.expect_array();
    for (std::size_t i = 0; i < list.size(); ++i) points.push_back(list.at(i).as_point());
    return points;
  }

  [[nodiscard]] world::Relation as_relation() const {
    auto relation = world::relation_from_string(as_string());
    if (!relation) fail("expected \"on\" or \"in\", got \"" + value_.get<std::string>() + "\"");
    return *relation;
  }

 private:
  [[nodiscard]] std::string child_path(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[nodiscard]] std::string type_name() const {
    if (value_.is_number()) return "a number";
    if (value_.is_string()) return "a string";
    if (value_.is_boolean()) return "a boolean";
    if (value_.is_null()) return "null";
    if (value_.is_array()) return "a list";
    return "an object";
  }

  const json& value_;
  std::string path_;
};

world::Room read_room(const Reader& in) {
  in.expect_object({"id", "name", "synonyms", "category", "outline", "proposed"});
  world::Room room;
  room.id = in.required_string("id");
  room.name = in.string_field("name");
  room.synonyms = in.strings_field("synonyms");
  room.category = in.string_field("category", room.category);
  room.outline = in.points_field("outline");
  room.proposed = in.bool_field("proposed", room.proposed);
  return room;
}

world::Door read_door(const Reader& in) {
  in.expect_object({"id", "name", "synonyms", "category", "room_a", "room_b", "passage", "open"});
  world::Door door;
  door.id = in.required_string("id");
  door.name = in.string_field("name");
  door.synonyms = in.strings_field("synonyms");
  door.category = in.string_field("category", door.category);
  door.room_a = in.string_field("room_a");
  door.room_b = in.string_field("room_b");
  door.passage = in.points_field("passage");
  door.open = in.bool_field("open", door.open);
  return door;
}

world::Location read_location(const Reader& in) {
  in.expect_object({"id", "name", "synonyms", "category", "room", "footprint", "placeable", "volumes"});
  world::Location location;
  location.id = in.required_string("id");
  location.name = in.string_field("name");
  location.synonyms = in.strings_field("synonyms");
  location.category = in.string_field("category");
  location.room = in.string_field("room");
  location.footprint = in.points_field("footprint");
  location.placeable = in.bool_field("placeable", location.placeable);
  if (in.has("volumes")) {
    Reader list = in.field("volumes");
    list.expect_array();
    for (std::size_t i = 0; i < list.size(); ++i) location.volumes.push_back(list.at(i).as_relation());
  }
  return location;
}

world::Object read_object(const Reader& in) {
  in.expect_object({"id", "name", "synonyms", "category", "size", "weight", "placement"});
  world::Object object;
  object.id = in.required_string("id");
  object.name = in.string_field("name");
  object.synonyms = in.strings_field("synonyms");
  object.category = in.string_field("category");
  if (in.has("size")) {
    Reader size = in.field("size");
    size.expect_object({"length", "width", "height"});
    object.size = world::Size3{size.number_field("length", 0.0), size.number_field("width", 0.0),
                               size.number_field("height", 0.0)};
  }
  if (in.has("weight")) object.weight = in.field("weight").as_number();
  if (in.has("placement")) {
    Reader placement = in.field("placement");
    placement.expect_object({"location", "relation", "position"});
    object.placement.location = placement.string_field("location");
    if (placement.has("relation")) object.placement.relation = placement.field("relation").as_relation();
    if (placement.has("position")) object.placement.position = placement.field("position").as_point();
  }
  return object;
}

world::Person read_person(const Reader& in) {
  in.expect_object({"id", "name", "synonyms", "category", "pose", "gesture", "clothing", "position", "location",
                    "answers"});
  world::Person person;
  person.id = in.required_string("id");
  person.name = in.string_field("name");
  person.synonyms = in.strings_field("synonyms");
  person.category = in.string_field("category", person.category);
  person.pose = in.string_field("pose");
  person.gesture = in.string_field("gesture");
  if (in.has("clothing")) {
    Reader list = in.field("clothing");
    list.expect_array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      Reader item = list.at(i);
      item.expect_object({"color", "garment"});
      person.clothing.push_back({item.string_field("color"), item.string_field("garment")});
    }
  }
  if (in.has("position")) {
    Reader position = in.field("position");
    position.expect_object({"x", "y", "yaw"});
    if (!position.has("x") || !position.has("y")) position.fail("a position needs both x and y");
    person.position = {position.field("x").as_number(), position.field("y").as_number(),
                       position.number_field("yaw", 0.0)};
  }
  person.location = in.string_field("location");
  if (in.has("answers")) {
    Reader answers = in.field("answers");
    if (!answers.value().is_object()) answers.fail("expected an object of question: answer");
    for (const auto& item : answers.value().items()) {
      person.answers[item.key()] = Reader(item.value(), answers.path() + "." + item.key()).as_string();
    }
  }
  return person;
}

template <typename T, typename Read>
std::vector<T> read_list(const Reader& in, const char* key, Read read) {
  std::vector<T> items;
  if (!in.has(key)) return items;
  Reader list = in.field(key);
  list.expect_array();
  for (std::size_t i = 0; i < list.size(); ++i) items.push_back(read(list.at(i)));
  return items;
}

// `unplaced` holds entities without geometry: their outline, footprint and position are empty.
world::Unplaced read_unplaced(const Reader& in) {
  in.expect_object({"rooms", "locations", "objects"});
  world::Unplaced unplaced;
  unplaced.rooms = read_list<world::Room>(in, "rooms", read_room);
  unplaced.locations = read_list<world::Location>(in, "locations", read_location);
  unplaced.objects = read_list<world::Object>(in, "objects", read_object);
  auto refuse = [&](const char* layer, std::size_t index, const char* field) {
    in.field(layer).at(index).field(field).fail("an unplaced entity has no place on the map yet; place it in its layer");
  };
  for (std::size_t i = 0; i < unplaced.rooms.size(); ++i) {
    if (!unplaced.rooms[i].outline.empty()) refuse("rooms", i, "outline");
  }
  for (std::size_t i = 0; i < unplaced.locations.size(); ++i) {
    if (!unplaced.locations[i].footprint.empty()) refuse("locations", i, "footprint");
  }
  for (std::size_t i = 0; i < unplaced.objects.size(); ++i) {
    if (unplaced.objects[i].placement.position) in.field("objects").at(i).field("placement").field("position").fail(
        "an unplaced entity has no place on the map yet; place it in its layer");
  }
  return unplaced;
}

}  // namespace

nlohmann::json to_json(const world::SemanticMap& map) {
  return {{"name", map.name},
          {"rooms", list_json(map.rooms, room_json)},
          {"doors", list_json(map.doors, door_json)},
          {"locations", list_json(map.locations, location_json)},
          {"objects", list_json(map.objects, object_json)},
          {"people", list_json(map.people, person_json)},
          {"unplaced",
           {{"rooms", list_json(map.unplaced.rooms, room_json)},
            {"locations", list_json(map.unplaced.locations, location_json)},
            {"objects", list_json(map.unplaced.objects, object_json)}}}};
}

world::SemanticMap semantic_map_from_json(const nlohmann::json& body, const std::vector<std::string>& ignored_keys) {
  Reader in(body, "");
  in.expect_object({"name", "rooms", "doors", "locations", "objects", "people", "unplaced"}, ignored_keys);
  world::SemanticMap map;
  map.name = in.string_field("name");
  map.rooms = read_list<world::Room>(in, "rooms", read_room);
  map.doors = read_list<world::Door>(in, "doors", read_door);
  map.locations = read_list<world::Location>(in, "locations", read_location);
  map.objects = read_list<world::Object>(in, "objects", read_object);
  map.people = read_list<world::Person>(in, "people", read_person);
  if (in.has("unplaced")) map.unplaced = read_unplaced(in.field("unplaced"));
  return map;
}

nlohmann::json to_json(const std::vector<world::Point2>& points) { return points_json(points); }

std::vector<world::Point2> points_from_json(const nlohmann::json& list, const std::string& path) {
  Reader in(list, path);
  in.expect_array();
  std::vector<world::Point2> points;
  for (std::size_t i = 0; i < in.size(); ++i) points.push_back(in.at(i).as_point());
  return points;
}

world::Point2 point_from_json(const nlohmann::json& point, const std::string& path) { return Reader(point, path).as_point(); }

nlohmann::json to_json(const std::vector<Diagnostic>& diagnostics) {
  json list = json::array();
  for (const auto& diagnostic : diagnostics) {
    list.push_back({{"severity", errand::to_string(diagnostic.severity)},
                    {"entity", diagnostic.entity},
                    {"code", diagnostic.code},
                    {"message", diagnostic.message}});
  }
  return list;
}

}  // namespace errand::studio
