#include <set>

#include "errand/common/text.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/world/world_folder.hpp"

namespace errand::language {
namespace {

std::vector<AttributeEntry> attributes_under(const knowledge::KnowledgeBase& knowledge, std::string_view root) {
  std::vector<AttributeEntry> out;
  auto parent = knowledge.find_by_name(root);
  if (!parent) return out;
  for (auto id : knowledge.descendants(*parent)) {
    AttributeEntry entry;
    entry.id = knowledge.name(id);
    entry.phrases.push_back(knowledge.singular(id));
    entry.phrases.push_back(knowledge.plural(id));
    for (const auto& synonym : knowledge.synonyms(id)) entry.phrases.push_back(synonym);
    out.push_back(std::move(entry));
  }
  return out;
}

// A category as the parser knows it: the knowledge base's singular (what frames carry), plural
// and synonyms; a category the knowledge base lacks keeps the world's word.
CountableEntry countable(const knowledge::KnowledgeBase& knowledge, const std::string& word) {
  CountableEntry entry;
  if (auto id = knowledge.find(word)) {
    entry.singular = normalize_name(knowledge.singular(*id));
    entry.plurals.push_back(normalize_name(knowledge.plural(*id)));
    for (const auto& synonym : knowledge.synonyms(*id)) entry.synonyms.push_back(normalize_name(synonym));
  } else {
    entry.singular = normalize_name(word);
    entry.plurals.push_back(english_plural(entry.singular));
  }
  return entry;
}

}  // namespace

Vocabulary vocabulary_from_world(const world::World& world, const knowledge::KnowledgeBase& knowledge) {
  Vocabulary vocabulary;
  const auto& map = world.semantic();
  for (const auto& room : map.rooms) vocabulary.rooms.push_back({room.name.empty() ? room.id : room.name, room.synonyms});
  for (const auto& location : map.locations)
    vocabulary.locations.push_back({location.name.empty() ? location.id : location.name, location.placeable, location.synonyms});
  for (const auto& door : map.doors)
    if (!door.name.empty()) vocabulary.locations.push_back({door.name, false, door.synonyms});
  std::set<std::string> categories;
  for (const auto& object : map.objects) {
    auto category = countable(knowledge, object.category);
    vocabulary.objects.push_back({object.name.empty() ? object.id : object.name, category.singular, object.synonyms});
    if (categories.insert(category.singular).second) vocabulary.categories.push_back(std::move(category));
  }
  std::set<std::string> names;
  for (const auto& person : map.people)
    if (!person.name.empty() && names.insert(normalize_name(person.name)).second)
      vocabulary.people.push_back({person.name, person.synonyms});
  vocabulary.gestures = attributes_under(knowledge, "gesture");
  vocabulary.poses = attributes_under(knowledge, "pose");
  vocabulary.colors = attributes_under(knowledge, "color");
  vocabulary.topics = attributes_under(knowledge, "talk_topic");
  if (auto garment = knowledge.find_by_name("garment")) {
    for (auto id : knowledge.descendants(*garment)) vocabulary.garments.push_back(countable(knowledge, knowledge.name(id)));
  }
  return vocabulary;
}

Vocabulary vocabulary_from_world_folder(const std::filesystem::path& world_dir) {
  auto loaded = world::load_world(world_dir);
  return vocabulary_from_world(loaded.world, *loaded.knowledge);
}

}  // namespace errand::language
