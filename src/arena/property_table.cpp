#include "errand/arena/property_table.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "errand/common/random.hpp"
#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/text.hpp"

namespace errand::arena {

namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& reason) {
  throw LoadError(yaml_line(file, node), reason);
}

double number(const YAML::Node& node, const std::string& file, const std::string& what) {
  if (!node.IsScalar()) fail(file, node, what + " must be a number");
  try {
    double value = node.as<double>();
    if (!std::isfinite(value) || value < 0) fail(file, node, what + " must be a number of at least 0");
    return value;
  } catch (const YAML::Exception&) {
    fail(file, node, what + " must be a number, found '" + node.Scalar() + "'");
  }
}

Range range(const YAML::Node& entry, const char* key, const std::string& file, const std::string& category) {
  const YAML::Node node = entry[key];
  if (!node.IsSequence() || node.size() != 2) {
    fail(file, node.IsDefined() ? node : entry, "'" + category + "' needs " + key + ": [min, max]");
  }
  Range value{number(node[0], file, key), number(node[1], file, key)};
  if (value.min > value.max) fail(file, node, std::string(key) + " of '" + category + "': min is above max");
  return value;
}

template <typename Table>
const typename Table::mapped_type* lookup(const Table& table, std::string_view category,
                                          const knowledge::KnowledgeBase& knowledge) {
  if (auto it = table.find(normalize_name(category)); it != table.end()) return &it->second;
  auto id = knowledge.find(category);
  if (!id) return nullptr;
  std::vector<knowledge::CategoryId> chain{*id};
  for (auto ancestor : knowledge.ancestors(*id)) chain.push_back(ancestor);
  for (auto candidate : chain) {
    for (const auto& word : {knowledge.name(candidate), knowledge.singular(candidate)}) {
      if (auto it = table.find(normalize_name(word)); it != table.end()) return &it->second;
    }
  }
  return nullptr;
}

// A fraction in [0, 1) that depends only on the name and the property.
double fraction(std::string_view name, std::string_view property) {
  std::string key = normalize_name(name);
  key += '/';
  key += property;
  return static_cast<double>(stable_hash(key) >> 11) * 0x1.0p-53;
}

double pick(std::string_view name, std::string_view property, const Range& range, double unit) {
  double value = range.min + (range.max - range.min) * fraction(name, property);
  return std::max(unit, std::round(value / unit) * unit);
}

}  // namespace

namespace {
PropertyTable read_property_table(std::string_view yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& error) {
    throw LoadError(yaml_line(file, error.mark), error.msg);
  }
  if (!root.IsMap()) throw LoadError(SourceLocation{file, 1, 0}, "expected a mapping with objects: and furniture:");
  PropertyTable table;
  if (const auto names = root["home_door_names"]; names.IsDefined()) {
    if (!names.IsSequence()) fail(file, names, "home_door_names must be a list of names");
    for (const auto& name : names) {
      if (!name.IsScalar()) fail(file, name, "home_door_names must be a list of names");
      table.home_door_names.push_back(name.Scalar());
    }
  }
  if (const auto people = root["people"]; people.IsDefined()) {
    if (!people.IsMap()) fail(file, people, "people must map poses, gestures, garments and colors to lists");
    auto list = [&](const char* key, std::vector<std::string>& out) {
      const auto node = people[key];
      if (!node.IsDefined()) return;
      if (!node.IsSequence()) fail(file, node, std::string("people.") + key + " must be a list of names");
      for (const auto& item : node) {
        if (!item.IsScalar()) fail(file, item, std::string("people.") + key + " must be a list of names");
        out.push_back(item.Scalar());
      }
    };
    list("poses", table.people.poses);
    list("gestures", table.people.gestures);
    list("garments", table.people.garments);
    list("colors", table.people.colors);
  }
  if (const auto objects = root["objects"]; objects.IsDefined()) {
    if (!objects.IsMap()) fail(file, objects, "objects must map categories to sizes and weights");
    for (const auto& entry : objects) {
      std::string category = entry.first.as<std::string>();
      if (!entry.second.IsMap()) fail(file, entry.second, "'" + category + "' needs length, width, height and weight");
      table.objects[normalize_name(category)] = {range(entry.second, "length", file, category),
                                                 range(entry.second, "width", file, category),
                                                 range(entry.second, "height", file, category),
                                                 range(entry.second, "weight", file, category)};
    }
  }
  if (const auto furniture = root["furniture"]; furniture.IsDefined()) {
    if (!furniture.IsMap()) fail(file, furniture, "furniture must map categories to footprints");
    for (const auto& entry : furniture) {
      std::string category = entry.first.as<std::string>();
      if (!entry.second.IsMap()) fail(file, entry.second, "'" + category + "' needs length and depth");
      FurnitureFootprint footprint{number(entry.second["length"], file, "length"),
                                   number(entry.second["depth"], file, "depth")};
      if (footprint.length < 0.1 || footprint.depth < 0.1) {
        fail(file, entry.second, "the footprint of '" + category + "' must be at least 0.1 m on each side");
      }
      table.furniture[normalize_name(category)] = footprint;
    }
  }
  return table;
}

}  // namespace

PropertyTable parse_property_table(std::string_view yaml, const std::string& file) {
  try {
    return read_property_table(yaml, file);
  } catch (const YAML::Exception& error) {
    // A value of the wrong shape deep inside (a list where a name belongs).
    throw LoadError(yaml_line(file, error.mark), error.msg);
  }
}

PropertyTable load_property_table(const std::filesystem::path& file) {
  return parse_property_table(read_file(file), file.string());
}

PropertyTable default_property_table() { return load_property_table(data_dir() / "arenas" / "properties.yaml"); }

std::optional<ObjectProperties> PropertyTable::object_properties(std::string_view category,
                                                                 const knowledge::KnowledgeBase& knowledge) const {
  if (const auto* found = lookup(objects, category, knowledge)) return *found;
  return std::nullopt;
}

FurnitureFootprint PropertyTable::furniture_footprint(std::string_view category,
                                                      const knowledge::KnowledgeBase& knowledge) const {
  if (const auto* found = lookup(furniture, category, knowledge)) return *found;
  return {};
}

bool PropertyTable::is_home_door_name(std::string_view name) const {
  for (const auto& door : home_door_names) {
    if (same_name(door, name)) return true;
  }
  return false;
}

SizeAndWeight size_and_weight_for(std::string_view object_name, const ObjectProperties& properties) {
  SizeAndWeight result;
  double length = pick(object_name, "length", properties.length, 0.001);
  double width = pick(object_name, "width", properties.width, 0.001);
  result.size = {std::max(length, width), std::min(length, width), pick(object_name, "height", properties.height, 0.001)};
  result.weight = pick(object_name, "weight", properties.weight, 0.001);
  return result;
}

}  // namespace errand::arena
