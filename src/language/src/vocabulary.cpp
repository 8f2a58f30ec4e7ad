#include "errand/language/vocabulary.hpp"

#include <yaml-cpp/yaml.h>

#include "errand/common/error.hpp"
#include "errand/common/text.hpp"
#include "errand/common/yaml_location.hpp"

namespace errand::language {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const YAML::Node& node, const std::string& why) {
  throw LoadError(yaml_location(file.string(), node), why);
}

std::string scalar(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  if (!node.IsDefined()) throw LoadError({file.string(), 0, 0}, what + " is missing");
  if (!node.IsScalar() || normalize_name(node.Scalar()).empty()) fail(file, node, what + " must be a non-empty text");
  return normalize_name(node.Scalar());
}

std::vector<std::string> strings(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  std::vector<std::string> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (node.IsScalar()) return {scalar(file, node, what)};
  if (!node.IsSequence()) fail(file, node, what + " must be a list of texts");
  for (const auto& item : node) out.push_back(scalar(file, item, what));
  return out;
}

// A required key of a map entry; a missing one is reported at the entry's line.
std::string field(const std::filesystem::path& file, const YAML::Node& map, const char* key, const std::string& what) {
  if (!map[key].IsDefined()) fail(file, map, what + " needs '" + key + "'");
  return scalar(file, map[key], what + " " + key);
}

// `- name` or `- {name: ..., synonyms: [...]}`
NamedEntry named(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  if (node.IsScalar()) return {scalar(file, node, what), {}};
  if (!node.IsMap()) fail(file, node, what + " must be a name or a map with 'name'");
  return {field(file, node, "name", what), strings(file, node["synonyms"], what + " synonyms")};
}

std::vector<AttributeEntry> attributes(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  std::vector<AttributeEntry> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsMap()) fail(file, node, what + " must map each id to its phrases");
  for (const auto& item : node) {
    AttributeEntry entry{scalar(file, item.first, what + " id"), strings(file, item.second, what + " phrases")};
    // Ids keep their underscores ("raising_left_arm"): frames carry them as the knowledge base spells them.
    entry.id = item.first.Scalar();
    out.push_back(std::move(entry));
  }
  return out;
}

std::vector<CountableEntry> countables(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  std::vector<CountableEntry> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsSequence()) fail(file, node, what + " must be a list");
  for (const auto& item : node) {
    if (!item.IsMap()) fail(file, item, what + " must be maps with 'singular'");
    CountableEntry entry{field(file, item, "singular", what), strings(file, item["plurals"], what + " plurals"),
                         strings(file, item["synonyms"], what + " synonyms")};
    if (entry.plurals.empty()) entry.plurals.push_back(english_plural(entry.singular));
    out.push_back(std::move(entry));
  }
  return out;
}

const YAML::Node sequence_or_empty(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  if (node.IsDefined() && !node.IsNull() && !node.IsSequence()) fail(file, node, what + " must be a list");
  return node;
}

}  // namespace

std::string english_plural(const std::string& singular) {
  if (singular.empty()) return singular;
  auto ends = [&](std::string_view suffix) {
    return singular.size() >= suffix.size() && singular.compare(singular.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return singular + "es";
  if (ends("y") && singular.size() >= 2 && std::string_view("aeiou").find(singular[singular.size() - 2]) == std::string_view::npos)
    return singular.substr(0, singular.size() - 1) + "ies";
  return singular + "s";
}

Vocabulary load_vocabulary(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw LoadError({file.string(), 0, 0}, "cannot read the vocabulary file");
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_location(file.string(), error.mark),
                    error.msg);
  }
  if (!root.IsMap()) fail(file, root, "a vocabulary file must be a map");
  Vocabulary vocabulary;
  for (const auto& node : sequence_or_empty(file, root["rooms"], "rooms")) vocabulary.rooms.push_back(named(file, node, "room"));
  for (const auto& node : sequence_or_empty(file, root["people"], "people")) vocabulary.people.push_back(named(file, node, "person"));
  for (const auto& node : sequence_or_empty(file, root["locations"], "locations")) {
    auto entry = named(file, node, "location");
    bool placeable = node.IsMap() && node["placeable"].IsDefined() && node["placeable"].as<bool>(false);
    vocabulary.locations.push_back({entry.name, placeable, entry.synonyms});
  }
  for (const auto& node : sequence_or_empty(file, root["objects"], "objects")) {
    if (!node.IsMap()) fail(file, node, "an object must be a map with 'name' and 'category'");
    vocabulary.objects.push_back({field(file, node, "name", "an object"), field(file, node, "category", "an object"),
                                  strings(file, node["synonyms"], "object synonyms")});
  }
  vocabulary.categories = countables(file, root["categories"], "categories");
  vocabulary.garments = countables(file, root["garments"], "garments");
  vocabulary.gestures = attributes(file, root["gestures"], "gestures");
  vocabulary.poses = attributes(file, root["poses"], "poses");
  vocabulary.colors = attributes(file, root["colors"], "colors");
  vocabulary.topics = attributes(file, root["topics"], "topics");
  for (const auto& item : root) {
    static const std::vector<std::string> known{"rooms", "people", "locations", "objects", "categories", "garments",
                                                "gestures", "poses", "colors", "topics"};
    if (std::find(known.begin(), known.end(), item.first.Scalar()) == known.end())
      fail(file, item.first, "unknown section '" + item.first.Scalar() + "'");
  }
  return vocabulary;
}

}  // namespace errand::language
