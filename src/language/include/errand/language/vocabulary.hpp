#pragma once
// What the parser knows about one world, as plain lists: the names of rooms, locations, objects,
// categories, people and person attributes, each with the synonyms people use for it. The
// lexicon is built from a Vocabulary plus a language file, so nothing about an arena is in code:
// another world gives another Vocabulary. vocabulary_from_world (world_vocabulary.hpp) fills it
// from a loaded world and knowledge base; load_vocabulary reads one from a YAML file (tests,
// small hand-made worlds such as the thesis's).

#include <filesystem>
#include <string>
#include <vector>

namespace errand::language {

// A thing known by one canonical name (what frames carry) and other words for it.
struct NamedEntry {
  std::string name;
  std::vector<std::string> synonyms;
};

struct LocationEntry {
  std::string name;
  bool placeable = false;  // objects can be put on it
  std::vector<std::string> synonyms;
};

struct ObjectEntry {
  std::string name;
  std::string category;  // singular category name
  std::vector<std::string> synonyms;
};

// A word with a singular and plural forms: object categories ("cleaning supply" / "cleaning
// supplies") and garments ("t shirt" / "t shirts").
struct CountableEntry {
  std::string singular;
  std::vector<std::string> plurals;
  std::vector<std::string> synonyms;  // more singular words for it
};

// A person attribute or talk topic: an id the frames carry ("raising_left_arm", "team_name")
// and the phrases people say for it ("raising their left arm", "your team's name").
struct AttributeEntry {
  std::string id;
  std::vector<std::string> phrases;
};

struct Vocabulary {
  std::vector<NamedEntry> rooms;
  std::vector<LocationEntry> locations;
  std::vector<ObjectEntry> objects;
  std::vector<CountableEntry> categories;
  std::vector<NamedEntry> people;  // person names
  std::vector<AttributeEntry> gestures;
  std::vector<AttributeEntry> poses;
  std::vector<AttributeEntry> colors;
  std::vector<CountableEntry> garments;
  std::vector<AttributeEntry> topics;
};

// Reads a vocabulary YAML file (format in docs/language.md). Throws errand::LoadError naming the
// file and line of what is wrong.
[[nodiscard]] Vocabulary load_vocabulary(const std::filesystem::path& file);

// English plural of a noun phrase's last word ("cleaning supply" -> "cleaning supplies"), used
// when a vocabulary gives no plural.
[[nodiscard]] std::string english_plural(const std::string& singular);

}  // namespace errand::language
