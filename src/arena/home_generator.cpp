#include "errand/arena/home_generator.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/common/data_dir.hpp"
#include "errand/common/text.hpp"

namespace errand::arena {

namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& reason) {
  throw LoadError(yaml_line(file, node), reason);
}

std::string text(const YAML::Node& node, const std::string& file, const char* what) {
  if (!node.IsScalar() || node.Scalar().empty()) fail(file, node, std::string(what) + " must be a non-empty text");
  return node.Scalar();
}

std::vector<std::string> texts(const YAML::Node& node, const std::string& file, const char* what) {
  std::vector<std::string> values;
  if (!node.IsDefined()) return values;
  if (!node.IsSequence()) fail(file, node, std::string(what) + " must be a list");
  for (const auto& item : node) values.push_back(text(item, file, what));
  return values;
}

std::string known_category(const YAML::Node& node, const std::string& word, const std::string& file,
                           const knowledge::KnowledgeBase& knowledge) {
  auto id = knowledge.find(word);
  if (!id) fail(file, node, "'" + word + "' is no category of the knowledge base");
  return knowledge.name(*id);
}

// Numbers repeated names: the first "sink", then "sink 2", "sink 3".
class NameCounter {
 public:
  std::string next(const std::string& base) {
    std::size_t n = ++counts_[base];
    return n == 1 ? base : base + " " + std::to_string(n);
  }

 private:
  std::unordered_map<std::string, std::size_t> counts_;
};

std::size_t pick_weighted(const std::vector<RoomKind>& kinds, double total, Random& random) {
  double draw = random.uniform(0.0, total);
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    draw -= kinds[i].weight;
    if (draw < 0) return i;
  }
  return kinds.size() - 1;
}

double rounded(double value) { return std::round(value * 10) / 10; }

}  // namespace

namespace {
GeneratorVocabulary read_vocabulary(std::string_view yaml, const std::string& file,
                                    const knowledge::KnowledgeBase& knowledge) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& error) {
    throw LoadError(yaml_line(file, error.mark), error.msg);
  }
  if (!root.IsMap()) throw LoadError(SourceLocation{file, 1, 0}, "expected a mapping with rooms: and object_categories:");
  GeneratorVocabulary vocabulary;
  vocabulary.home_doors = texts(root["home_doors"], file, "home_doors");
  vocabulary.people = texts(root["people"], file, "people");
  const auto rooms = root["rooms"];
  if (!rooms.IsSequence() || rooms.size() == 0) fail(file, rooms.IsDefined() ? rooms : root, "rooms must be a non-empty list");
  for (const auto& node : rooms) {
    if (!node.IsMap()) fail(file, node, "each room kind needs name, category, weight and furniture");
    RoomKind kind;
    kind.name = text(node["name"], file, "name");
    kind.category = known_category(node["category"].IsDefined() ? node["category"] : node["name"],
                                   node["category"].IsDefined() ? text(node["category"], file, "category") : kind.name,
                                   file, knowledge);
    if (node["weight"].IsDefined()) {
      try {
        kind.weight = node["weight"].as<double>();
      } catch (const YAML::Exception&) {
        fail(file, node["weight"], "weight must be a number");
      }
      if (!(kind.weight > 0) || !std::isfinite(kind.weight)) fail(file, node["weight"], "weight must be above 0");
    }
    const auto furniture = node["furniture"];
    if (furniture.IsDefined() && !furniture.IsSequence()) fail(file, furniture, "furniture must be a list");
    for (const auto& piece : furniture) {
      if (!piece.IsMap()) fail(file, piece, "each piece of furniture needs a name");
      FurnitureKind item;
      item.name = text(piece["name"], file, "name");
      const YAML::Node category = piece["category"].IsDefined() ? piece["category"] : piece["name"];
      item.category = known_category(category, category.Scalar(), file, knowledge);
      if (piece["placeable"].IsDefined()) {
        try {
          item.placeable = piece["placeable"].as<bool>();
        } catch (const YAML::Exception&) {
          fail(file, piece["placeable"], "placeable must be true or false");
        }
      }
      kind.furniture.push_back(std::move(item));
    }
    vocabulary.rooms.push_back(std::move(kind));
  }
  const auto categories = root["object_categories"];
  if (categories.IsDefined() && !categories.IsSequence()) fail(file, categories, "object_categories must be a list");
  for (const auto& node : categories) {
    if (!node.IsMap()) fail(file, node, "each object category needs name, plural, places and objects");
    ObjectCategoryKind kind;
    kind.name = text(node["name"], file, "name");
    kind.plural = node["plural"].IsDefined() ? text(node["plural"], file, "plural") : "";
    kind.places = texts(node["places"], file, "places");
    kind.objects = texts(node["objects"], file, "objects");
    if (kind.objects.empty()) fail(file, node, "object category '" + kind.name + "' lists no objects");
    vocabulary.object_categories.push_back(std::move(kind));
  }
  return vocabulary;
}

}  // namespace

GeneratorVocabulary parse_generator_vocabulary(std::string_view yaml, const std::string& file,
                                               const knowledge::KnowledgeBase& knowledge) {
  try {
    return read_vocabulary(yaml, file, knowledge);
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_line(file, error.mark), error.msg);
  }
}

GeneratorVocabulary default_generator_vocabulary(const knowledge::KnowledgeBase& knowledge) {
  auto file = data_dir() / "arenas" / "generator.yaml";
  return parse_generator_vocabulary(read_file(file), file.string(), knowledge);
}

HomeWorld generate_home(const GenerateOptions& options, const knowledge::KnowledgeBase& default_knowledge,
                        const PropertyTable& properties, const GeneratorVocabulary& vocabulary) {
  if (options.rooms == 0 || options.rooms > max_generated_rooms) {
    throw std::invalid_argument("a generated home has 1 to " + std::to_string(max_generated_rooms) + " rooms");
  }
  const std::size_t object_count = options.objects.value_or(3 * options.rooms);
  const std::size_t people_count = options.people.value_or(std::max<std::size_t>(1, options.rooms / 4));
  if (object_count > max_generated_objects) {
    throw std::invalid_argument("a generated home has at most " + std::to_string(max_generated_objects) + " objects");
  }
  if (people_count > max_generated_people) {
    throw std::invalid_argument("a generated home has at most " + std::to_string(max_generated_people) + " people");
  }
  if (vocabulary.rooms.empty()) throw std::invalid_argument("the generator vocabulary has no room kinds");
  if (object_count > 0 && vocabulary.object_categories.empty()) {
    throw std::invalid_argument("the generator vocabulary has no object categories");
  }
  if (people_count > 0 && vocabulary.people.empty()) throw std::invalid_argument("the generator vocabulary has no names");

  HomeWorld home;
  Random random(options.seed);
  HomeRecipe recipe;
  recipe.name = "generated home " + std::to_string(options.rooms) + " rooms seed " + std::to_string(options.seed);
  recipe.home_doors = vocabulary.home_doors;

  // Object categories the default knowledge base lacks become the home's own.
  const auto grippable = default_knowledge.find("GrippableObject");
  std::vector<std::string> category_names;
  for (const auto& kind : vocabulary.object_categories) {
    auto existing = default_knowledge.find(kind.name);
    std::string name = existing ? default_knowledge.name(*existing) : id_from_name(kind.name);
    if (!existing) {
      knowledge::CategorySpec spec;
      spec.name = name;
      spec.singular = kind.name;
      spec.plural = kind.plural;
      if (grippable) spec.parents = {default_knowledge.name(*grippable)};
      if (!kind.places.empty()) spec.properties[std::string(knowledge::usual_places_key)] = kind.places;
      home.categories.push_back(std::move(spec));
    }
    category_names.push_back(name);
    recipe.category_places[name] = kind.places;
  }

  double total_weight = 0;
  for (const auto& kind : vocabulary.rooms) total_weight += kind.weight;
  NameCounter room_names;
  NameCounter furniture_names;
  for (std::size_t r = 0; r < options.rooms; ++r) {
    const RoomKind& kind = vocabulary.rooms[pick_weighted(vocabulary.rooms, total_weight, random)];
    RoomRecipe room{room_names.next(kind.name), kind.category, {}};
    for (const auto& piece : kind.furniture) {
      room.furniture.push_back({furniture_names.next(piece.name), piece.name, piece.category, piece.placeable});
    }
    recipe.rooms.push_back(std::move(room));
  }

  NameCounter object_names;
  for (std::size_t i = 0; i < object_count; ++i) {
    std::size_t c = random.below(vocabulary.object_categories.size());
    const auto& kind = vocabulary.object_categories[c];
    recipe.objects.push_back({object_names.next(kind.objects[random.below(kind.objects.size())]), category_names[c]});
  }
  NameCounter people_names;
  for (std::size_t i = 0; i < people_count; ++i) {
    recipe.people.push_back(people_names.next(vocabulary.people[i % vocabulary.people.size()]));
  }

  // About 1.4 cells per room (some rooms take two or three): a near-square grid with spare cells.
  const double cells = std::ceil(static_cast<double>(options.rooms) * 1.5) + 2;
  const auto columns = static_cast<std::size_t>(std::ceil(std::sqrt(cells)));
  const auto rows = static_cast<std::size_t>(std::ceil(cells / static_cast<double>(columns)));
  LayoutOptions layout;
  layout.seed = random.next();
  for (std::size_t c = 0; c < columns; ++c) layout.column_widths.push_back(rounded(random.uniform(3.0, 5.5)));
  for (std::size_t r = 0; r < rows; ++r) layout.row_heights.push_back(rounded(random.uniform(3.0, 5.0)));
  layout.shapes = {0.2, 0.1};
  layout.extra_door_chance = 0.25;

  const knowledge::KnowledgeBase knowledge = default_knowledge.extended(home.categories);
  BuiltHome built = build_home(recipe, knowledge, properties, layout);
  home.map = std::move(built.map);
  home.grid = std::move(built.grid);
  home.notes = std::move(built.notes);
  return home;
}

HomeWorld generate_home(const GenerateOptions& options) {
  auto knowledge = knowledge::KnowledgeBase::load_default();
  return generate_home(options, knowledge, default_property_table(), default_generator_vocabulary(knowledge));
}

}  // namespace errand::arena
