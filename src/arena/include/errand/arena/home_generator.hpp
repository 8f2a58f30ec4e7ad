#pragma once
// `errand world generate`: procedural homes of any size, for tests and benchmarks. Rooms of
// varied sizes, rectangles and Ls, doors between neighbours, furniture along the walls, objects
// on furniture where their category usually is, and people; the same options always give the
// same home. The vocabulary (room kinds, their furniture, object categories, names) is data:
// data/arenas/generator.yaml.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "errand/arena/home_builder.hpp"
#include "errand/arena/property_table.hpp"
#include "errand/arena/robocup_import.hpp"
#include "errand/knowledge/knowledge_base.hpp"

namespace errand::arena {

struct FurnitureKind {
  std::string name;
  std::string category;  // knowledge-base category; the name's category when not given
  bool placeable = false;
};

struct RoomKind {
  std::string name;
  std::string category = "room";
  double weight = 1.0;
  std::vector<FurnitureKind> furniture;
};

struct ObjectCategoryKind {
  std::string name;      // singular
  std::string plural;
  std::vector<std::string> places;  // furniture kinds its objects go on
  std::vector<std::string> objects;
};

struct GeneratorVocabulary {
  std::vector<std::string> home_doors;
  std::vector<RoomKind> rooms;
  std::vector<ObjectCategoryKind> object_categories;
  std::vector<std::string> people;
};

// Throws LoadError with file and line; categories are checked against `knowledge`.
[[nodiscard]] GeneratorVocabulary parse_generator_vocabulary(std::string_view yaml, const std::string& file,
                                                             const knowledge::KnowledgeBase& knowledge);
// data_dir()/arenas/generator.yaml
[[nodiscard]] GeneratorVocabulary default_generator_vocabulary(const knowledge::KnowledgeBase& knowledge);

inline constexpr std::size_t max_generated_rooms = 10000;
inline constexpr std::size_t max_generated_objects = 100000;
inline constexpr std::size_t max_generated_people = 10000;

struct GenerateOptions {
  std::size_t rooms = 8;
  std::uint64_t seed = 1;
  std::optional<std::size_t> objects;  // default: 3 per room
  std::optional<std::size_t> people;   // default: one per 4 rooms, at least 1
};

// Throws std::invalid_argument when a count is out of range (0 rooms, more than the maxima).
[[nodiscard]] HomeWorld generate_home(const GenerateOptions& options, const knowledge::KnowledgeBase& default_knowledge,
                                      const PropertyTable& properties, const GeneratorVocabulary& vocabulary);

// With errand's default knowledge base, properties and vocabulary.
[[nodiscard]] HomeWorld generate_home(const GenerateOptions& options);

}  // namespace errand::arena
