#include "errand/world/semantic_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "errand/common/yaml_text.hpp"
#include "yaml_util.hpp"

namespace errand::world {

namespace {

using detail::Fields;
using detail::fail;

// The default display name of an entity whose file gives none: its id, with '_' as spaces.
std::string name_from_id(const std::string& id) {
  std::string name = id;
  for (char& c : name) {
    if (c == '_') c = ' ';
  }
  return name;
}

Point2 read_point(const Fields& fields, const YAML::Node& node, const char* key) {
  if (!node.IsSequence() || node.size() != 2) fail(node, fields.file(), "a point of '" + std::string(key) + "' must be [x, y]");
  Point2 point{fields.number(node[0], key), fields.number(node[1], key)};
  if (std::abs(point.x) > max_coordinate || std::abs(point.y) > max_coordinate) {
    fail(node, fields.file(), "a point of '" + std::string(key) + "' lies more than 1000 km from the map's origin");
  }
  return point;
}

std::vector<Point2> read_points(const Fields& fields, const char* key) {
  std::vector<Point2> points;
  YAML::Node node = fields.get(key);
  if (!node || node.IsNull()) return points;
  if (!node.IsSequence()) fail(node, fields.file(), "'" + std::string(key) + "' must be a list of [x, y] points");
  for (const auto& item : node) points.push_back(read_point(fields, item, key));
  return points;
}

struct Common {
  std::string id;
  std::string name;
  std::vector<std::string> synonyms;
};

Common read_common(const Fields& fields) {
  Common common;
  common.id = fields.required_string("id");
  common.name = fields.string("name");
  if (common.name.empty()) common.name = name_from_id(common.id);
  common.synonyms = fields.strings("synonyms");
  return common;
}

Room read_room(const YAML::Node& node, const std::string& file) {
  Fields fields(node, file, "a room");
  fields.only({"id", "name", "synonyms", "category", "outline", "proposed"});
  auto [id, name, synonyms] = read_common(fields);
  Room room{.id = id, .name = name, .synonyms = synonyms};
  room.category = fields.string("category", "room");
  if (!fields.has("outline")) fail(node, file, "room '" + id + "' needs an 'outline' polygon");
  room.outline = read_points(fields, "outline");
  room.proposed = fields.boolean("proposed", false);
  return room;
}

// The entries of `unplaced:` are entities without geometry: a room without its outline, a
// location without its footprint, an object with at most where it usually is.
Room read_unplaced_room(const YAML::Node& node, const std::string& file) {
  Fields fields(node, file, "an unplaced room");
  fields.only({"id", "name", "synonyms", "category"});
  auto [id, name, synonyms] = read_common(fields);
  Room room{.id = id, .name = name, .synonyms = synonyms};
  room.category = fields.string("category", "room");
  return room;
}

Door read_door(const YAML::Node& node, const std::string& file) {
  Fields fields(node, file, "a door");
  fields.only({"id", "name", "synonyms", "category", "rooms", "passage", "open"});
  auto [id, name, synonyms] = read_common(fields);
  Door door{.id = id, .name = name, .synonyms = synonyms};
  door.category = fields.string("category", "door");
  std::vector<std::string> rooms = fields.strings("rooms");
  if (rooms.size() != 2) fail(fields.has("rooms") ? fields.get("rooms") : node, file, "door '" + id + "' needs 'rooms: [a, b]'");
  door.room_a = rooms[0];
  door.room_b = rooms[1];
  YAML::Node passage = fields.required("passage");
  // A single point [x, y] or a segment [[x, y], [x, y]].
  if (passage.IsSequence() && passage.size() == 2 && passage[0].IsScalar()) {
    door.passage.push_back(read_point(fields, passage, "passage"));
  } else {
    door.passage = read_points(fields, "passage");
    if (door.passage.empty() || door.passage.size() > 2) fail(passage, file, "'passage' must be a point or a segment of two points");
  }
  door.open = fields.boolean("open", true);
  return door;
}

std::vector<Relation> read_volumes(const Fields& fields) {
  std::vector<Relation> volumes;
  YAML::Node node = fields.get("volumes");
  for (const std::string& word : fields.strings("volumes")) {
    auto relation = relation_from_string(word);
    if (!relation) fail(node, fields.file(), "volume '" + word + "' must be 'on' or 'in'");
    if (std::find(volumes.begin(), volumes.end(), *relation) == volumes.end()) volumes.push_back(*relation);
  }
  return volumes;
}

Location read_location(const YAML::Node& node, const std::string& file, bool placed = true) {
  Fields fields(node, file, placed ? "a location" : "an unplaced location");
  if (placed) fields.only({"id", "name", "synonyms", "category", "room", "footprint", "placeable", "volumes"});
  else fields.only({"id", "name", "synonyms", "category", "room", "placeable", "volumes"});
  auto [id, name, synonyms] = read_common(fields);
  Location location{.id = id, .name = name, .synonyms = synonyms};
  location.category = fields.string("category");
  location.room = fields.string("room");
  location.footprint = read_points(fields, "footprint");
  location.placeable = fields.boolean("placeable", false);
  location.volumes = read_volumes(fields);
  return location;
}

Object read_object(const YAML::Node& node, const std::string& file, bool placed = true) {
  Fields fields(node, file, placed ? "an object" : "an unplaced object");
  if (placed) fields.only({"id", "name", "synonyms", "category", "size", "weight", "on", "in", "at", "position"});
  else fields.only({"id", "name", "synonyms", "category", "size", "weight", "on", "in"});
  auto [id, name, synonyms] = read_common(fields);
  Object object{.id = id, .name = name, .synonyms = synonyms};
  object.category = fields.string("category");
  if (YAML::Node size = fields.get("size"); size && !size.IsNull()) {
    if (!size.IsSequence() || size.size() != 3) fail(size, file, "'size' must be [length, width, height] in metres");
    object.size = Size3{fields.number(size[0], "size"), fields.number(size[1], "size"), fields.number(size[2], "size")};
  }
  object.weight = fields.optional_number("weight");
  int places = int{fields.has("on")} + int{fields.has("in")} + int{fields.has("at")};
  if (!placed && places > 1) fail(node, file, "unplaced object '" + id + "' may say one of 'on' or 'in', not both");
  if (placed && places != 1) fail(node, file, "object '" + id + "' needs exactly one of 'on', 'in' or 'at'");
  if (fields.has("on")) object.placement = {fields.required_string("on"), Relation::on, std::nullopt};
  if (fields.has("in")) object.placement = {fields.required_string("in"), Relation::in, std::nullopt};
  if (fields.has("at")) {
    if (fields.has("position")) fail(fields.get("position"), file, "object '" + id + "' has both 'at' and 'position'");
    object.placement.position = read_point(fields, fields.get("at"), "at");
  } else if (YAML::Node position = fields.get("position"); position && !position.IsNull()) {
    object.placement.position = read_point(fields, position, "position");
  }
  return object;
}

Person read_person(const YAML::Node& node, const std::string& file) {
  Fields fields(node, file, "a person");
  fields.only({"id", "name", "synonyms", "category", "pose", "gesture", "clothing", "position", "at", "answers"});
  auto [id, name, synonyms] = read_common(fields);
  Person person{.id = id, .name = name, .synonyms = synonyms};
  person.category = fields.string("category", "person");
  person.pose = fields.string("pose");
  person.gesture = fields.string("gesture");
  if (YAML::Node clothing = fields.get("clothing"); clothing && !clothing.IsNull()) {
    if (!clothing.IsSequence()) fail(clothing, file, "'clothing' must be a list of {color, garment}");
    for (const auto& item : clothing) {
      Fields piece(item, file, "a piece of clothing");
      piece.only({"color", "garment"});
      person.clothing.push_back({piece.string("color"), piece.required_string("garment")});
    }
  }
  YAML::Node position = fields.required("position");
  if (!position.IsSequence() || (position.size() != 2 && position.size() != 3)) {
    fail(position, file, "'position' of a person must be [x, y] or [x, y, yaw]");
  }
  person.position = {fields.number(position[0], "position"), fields.number(position[1], "position"),
                     position.size() == 3 ? fields.number(position[2], "position") : 0.0};
  person.location = fields.string("at");
  if (YAML::Node answers = fields.get("answers"); answers && !answers.IsNull()) {
    if (!answers.IsMap()) fail(answers, file, "'answers' must map questions to answers");
    for (const auto& entry : answers) {
      if (!entry.first.IsScalar() || !entry.second.IsScalar()) fail(entry.first, file, "an answer must be a question: answer pair");
      person.answers[fields.scalar(entry.first, "answers")] = fields.scalar(entry.second, "answers");
    }
  }
  return person;
}

template <typename Reader>
void read_list(const YAML::Node& document, const char* key, const std::string& file, Reader reader) {
  YAML::Node list = document[key];
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) fail(list, file, std::string("'") + key + "' must be a list");
  for (const auto& item : list) reader(item);
}

Unplaced read_unplaced(const YAML::Node& node, const std::string& file) {
  Unplaced unplaced;
  if (!node || node.IsNull()) return unplaced;
  Fields fields(node, file, "unplaced");
  fields.only({"rooms", "locations", "objects"});
  read_list(node, "rooms", file, [&](const YAML::Node& n) { unplaced.rooms.push_back(read_unplaced_room(n, file)); });
  read_list(node, "locations", file,
            [&](const YAML::Node& n) { unplaced.locations.push_back(read_location(n, file, false)); });
  read_list(node, "objects", file, [&](const YAML::Node& n) { unplaced.objects.push_back(read_object(n, file, false)); });
  return unplaced;
}

}  // namespace

SemanticMap parse_semantic_yaml(std::string_view text, const std::string& file) {
  YAML::Node document = detail::parse_document(text, file);
  try {
    SemanticMap map;
    if (document.IsNull()) return map;  // an empty file is an empty world
    Fields fields(document, file, "semantic.yaml");
    fields.only({"version", "name", "rooms", "doors", "locations", "objects", "people", "unplaced"});
    if (fields.has("version")) {
      std::string version = fields.string("version");
      if (version != "1") fail(fields.get("version"), file, "this errand reads semantic.yaml version 1, not " + version);
    }
    map.name = fields.string("name");
    read_list(document, "rooms", file, [&](const YAML::Node& n) { map.rooms.push_back(read_room(n, file)); });
    read_list(document, "doors", file, [&](const YAML::Node& n) { map.doors.push_back(read_door(n, file)); });
    read_list(document, "locations", file, [&](const YAML::Node& n) { map.locations.push_back(read_location(n, file)); });
    read_list(document, "objects", file, [&](const YAML::Node& n) { map.objects.push_back(read_object(n, file)); });
    read_list(document, "people", file, [&](const YAML::Node& n) { map.people.push_back(read_person(n, file)); });
    map.unplaced = read_unplaced(fields.get("unplaced"), file);
    return map;
  } catch (const YAML::Exception& error) {
    throw LoadError(detail::where(error.mark, file), error.msg);
  }
}

// --- Writing ------------------------------------------------------------------------------

namespace {

// The shortest text that reads back as the same double.
std::string number_text(double value) {
  char buffer[32];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

YAML::Emitter& text(YAML::Emitter& out, const std::string& value) { return emit_yaml_text(out, value); }

void point(YAML::Emitter& out, Point2 p) {
  out << YAML::Flow << YAML::BeginSeq << number_text(p.x) << number_text(p.y) << YAML::EndSeq;
}

void points(YAML::Emitter& out, const std::vector<Point2>& list) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Point2 p : list) point(out, p);
  out << YAML::EndSeq;
}

void key_text(YAML::Emitter& out, const char* key, const std::string& value) {
  out << YAML::Key << key << YAML::Value;
  text(out, value);
}

void common(YAML::Emitter& out, const std::string& id, const std::string& name, const std::vector<std::string>& synonyms) {
  key_text(out, "id", id);
  key_text(out, "name", name);
  if (!synonyms.empty()) {
    out << YAML::Key << "synonyms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& synonym : synonyms) text(out, synonym);
    out << YAML::EndSeq;
  }
}

void location_yaml(YAML::Emitter& out, const Location& location, bool placed) {
  out << YAML::BeginMap;
  common(out, location.id, location.name, location.synonyms);
  key_text(out, "category", location.category);
  if (!location.room.empty()) key_text(out, "room", location.room);
  if (placed) {
    out << YAML::Key << "footprint" << YAML::Value;
    points(out, location.footprint);
  }
  out << YAML::Key << "placeable" << YAML::Value << location.placeable;
  out << YAML::Key << "volumes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Relation volume : location.volumes) out << to_string(volume);
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

// An unplaced object writes where it usually is, when it knows, and never a position.
void object_yaml(YAML::Emitter& out, const Object& object, bool placed) {
  out << YAML::BeginMap;
  common(out, object.id, object.name, object.synonyms);
  key_text(out, "category", object.category);
  if (object.size) {
    out << YAML::Key << "size" << YAML::Value << YAML::Flow << YAML::BeginSeq << number_text(object.size->length)
        << number_text(object.size->width) << number_text(object.size->height) << YAML::EndSeq;
  }
  if (object.weight) out << YAML::Key << "weight" << YAML::Value << number_text(*object.weight);
  if (!object.placement.location.empty()) {
    key_text(out, to_string(object.placement.relation), object.placement.location);
    if (placed && object.placement.position) {
      out << YAML::Key << "position" << YAML::Value;
      point(out, *object.placement.position);
    }
  } else if (placed) {
    out << YAML::Key << "at" << YAML::Value;
    point(out, object.placement.position.value_or(Point2{}));
  }
  out << YAML::EndMap;
}

void unplaced_yaml(YAML::Emitter& out, const Unplaced& unplaced) {
  out << YAML::Key << "unplaced" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const Room& room : unplaced.rooms) {
    out << YAML::BeginMap;
    common(out, room.id, room.name, room.synonyms);
    key_text(out, "category", room.category);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "locations" << YAML::Value << YAML::BeginSeq;
  for (const Location& location : unplaced.locations) location_yaml(out, location, false);
  out << YAML::EndSeq;
  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const Object& object : unplaced.objects) object_yaml(out, object, false);
  out << YAML::EndSeq;
  out << YAML::EndMap;
}

}  // namespace

std::string to_semantic_yaml(const SemanticMap& map) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << 1;
  if (!map.name.empty()) key_text(out, "name", map.name);

  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const Room& room : map.rooms) {
    out << YAML::BeginMap;
    common(out, room.id, room.name, room.synonyms);
    key_text(out, "category", room.category);
    out << YAML::Key << "outline" << YAML::Value;
    points(out, room.outline);
    if (room.proposed) out << YAML::Key << "proposed" << YAML::Value << true;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "doors" << YAML::Value << YAML::BeginSeq;
  for (const Door& door : map.doors) {
    out << YAML::BeginMap;
    common(out, door.id, door.name, door.synonyms);
    key_text(out, "category", door.category);
    out << YAML::Key << "rooms" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    text(out, door.room_a);
    text(out, door.room_b);
    out << YAML::EndSeq;
    out << YAML::Key << "passage" << YAML::Value;
    if (door.passage.size() == 1) point(out, door.passage.front());
    else points(out, door.passage);
    out << YAML::Key << "open" << YAML::Value << door.open;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "locations" << YAML::Value << YAML::BeginSeq;
  for (const Location& location : map.locations) location_yaml(out, location, true);
  out << YAML::EndSeq;

  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const Object& object : map.objects) object_yaml(out, object, true);
  out << YAML::EndSeq;

  out << YAML::Key << "people" << YAML::Value << YAML::BeginSeq;
  for (const Person& person : map.people) {
    out << YAML::BeginMap;
    common(out, person.id, person.name, person.synonyms);
    key_text(out, "category", person.category);
    if (!person.pose.empty()) key_text(out, "pose", person.pose);
    if (!person.gesture.empty()) key_text(out, "gesture", person.gesture);
    if (!person.clothing.empty()) {
      out << YAML::Key << "clothing" << YAML::Value << YAML::BeginSeq;
      for (const Clothing& piece : person.clothing) {
        out << YAML::Flow << YAML::BeginMap;
        key_text(out, "color", piece.color);
        key_text(out, "garment", piece.garment);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
    out << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginSeq << number_text(person.position.x)
        << number_text(person.position.y) << number_text(person.position.yaw) << YAML::EndSeq;
    if (!person.location.empty()) key_text(out, "at", person.location);
    if (!person.answers.empty()) {
      out << YAML::Key << "answers" << YAML::Value << YAML::BeginMap;
      for (const auto& [question, answer] : person.answers) {
        out << YAML::Key;
        text(out, question);
        out << YAML::Value;
        text(out, answer);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  if (!map.unplaced.empty()) unplaced_yaml(out, map.unplaced);
  out << YAML::EndMap;
  return "# errand world: semantic layers (docs/world-format.md)\n" + std::string(out.c_str()) + "\n";
}

}  // namespace errand::world
