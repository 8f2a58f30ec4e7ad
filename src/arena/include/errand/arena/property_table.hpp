#pragma once
// data/arenas/properties.yaml: the plausible sizes and weights errand gives imported and
// generated objects and furniture, by knowledge-base category, and the names that mean a door of
// the home. Arena facts stay data: a team edits the table, not the code.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/entities.hpp"

namespace errand::arena {

struct Range {
  double min = 0.0;
  double max = 0.0;
};

struct ObjectProperties {
  Range length;
  Range width;
  Range height;
  Range weight;  // kilograms
};

struct FurnitureFootprint {
  double length = 1.0;  // along the wall
  double depth = 0.5;   // away from the wall
};

// What people in imported and generated homes look like: each list is drawn from in order of a
// hash of the person's name. Knowledge-base names; empty lists mean every leaf category under
// pose, gesture, garment and color in the knowledge base.
struct PersonLooks {
  std::vector<std::string> poses;
  std::vector<std::string> gestures;
  std::vector<std::string> garments;
  std::vector<std::string> colors;
};

struct PropertyTable {
  std::vector<std::string> home_door_names;
  PersonLooks people;
  std::map<std::string, ObjectProperties> objects;     // by normalized category key
  std::map<std::string, FurnitureFootprint> furniture;  // by normalized category key

  // The entry of the category or of its nearest ancestor that has one; nullopt when none has.
  [[nodiscard]] std::optional<ObjectProperties> object_properties(std::string_view category,
                                                                  const knowledge::KnowledgeBase& knowledge) const;
  [[nodiscard]] FurnitureFootprint furniture_footprint(std::string_view category,
                                                       const knowledge::KnowledgeBase& knowledge) const;
  [[nodiscard]] bool is_home_door_name(std::string_view name) const;
};

// Throws LoadError with file and line.
[[nodiscard]] PropertyTable parse_property_table(std::string_view yaml, const std::string& file);
[[nodiscard]] PropertyTable load_property_table(const std::filesystem::path& file);
// data_dir()/arenas/properties.yaml
[[nodiscard]] PropertyTable default_property_table();

// A size and weight inside the ranges, chosen from a hash of the object's name (sizes rounded to
// millimetres, weights to grams; length >= width).
struct SizeAndWeight {
  world::Size3 size;
  double weight = 0.0;
};
[[nodiscard]] SizeAndWeight size_and_weight_for(std::string_view object_name, const ObjectProperties& properties);

}  // namespace errand::arena
