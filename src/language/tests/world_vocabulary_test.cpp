// vocabulary_from_world: the parser's words come from a loaded world and the knowledge base.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/world.hpp"

namespace errand::language::testing {
namespace {

// A world with the names of a vocabulary file (no geometry: the parser needs none), linked to
// errand's default knowledge base.
world::World world_like(const Vocabulary& vocabulary) {
  world::SemanticMap map;
  int next = 0;
  auto id = [&](const std::string& name) { return name + "_" + std::to_string(next++); };
  for (const auto& room : vocabulary.rooms) map.rooms.push_back({.id = id(room.name), .name = room.name});
  for (const auto& location : vocabulary.locations) {
    world::Location entry;
    entry.id = id(location.name);
    entry.name = location.name;
    entry.placeable = location.placeable;
    map.locations.push_back(entry);
  }
  for (const auto& object : vocabulary.objects) {
    world::Object entry;
    entry.id = id(object.name);
    entry.name = object.name;
    entry.category = object.category;
    map.objects.push_back(entry);
  }
  for (const auto& person : vocabulary.people) {
    world::Person entry;
    entry.id = id(person.name);
    entry.name = person.name;
    map.people.push_back(entry);
  }
  return world::World(map);
}

const knowledge::KnowledgeBase& default_knowledge() {
  static const auto knowledge = knowledge::KnowledgeBase::load(
      {source_dir() / "data/knowledge/artifacts.yaml", source_dir() / "data/knowledge/colors.yaml",
       source_dir() / "data/knowledge/people.yaml", source_dir() / "data/knowledge/space.yaml",
       source_dir() / "data/knowledge/talk_topics.yaml"});
  return knowledge;
}

TEST(WorldVocabulary, AttributesComeFromTheKnowledgeBase) {
  auto vocabulary = vocabulary_from_world(world_like(load_vocabulary(corpora() / "vocabularies" / "incheon2026.yaml")),
                                          default_knowledge());
  auto has = [](const std::vector<AttributeEntry>& list, const std::string& id) {
    return std::any_of(list.begin(), list.end(), [&](const auto& entry) { return entry.id == id; });
  };
  EXPECT_TRUE(has(vocabulary.gestures, "raising_left_arm"));
  EXPECT_TRUE(has(vocabulary.poses, "lying"));
  EXPECT_TRUE(has(vocabulary.colors, "gray"));
  EXPECT_TRUE(has(vocabulary.topics, "day_of_month"));
  EXPECT_EQ(vocabulary.rooms.size(), 4u);
  EXPECT_EQ(vocabulary.people.size(), 10u);
}

// The dev corpus through a vocabulary made from a world and the knowledge base.
TEST(WorldVocabulary, DevCorpusParsesWithTheKnowledgeBasesPhrases) {
  auto vocabulary = vocabulary_from_world(world_like(load_vocabulary(corpora() / "vocabularies" / "incheon2026.yaml")),
                                          default_knowledge());
  Parser parser(vocabulary, load_language_file(source_dir() / "data" / "language" / "en.yaml"));
  for (const char* file : {"gpsr-incheon2026-dev.jsonl", "rewordings.jsonl"}) {
    std::ifstream in(corpora() / file);
    std::string line;
    std::size_t total = 0, passed = 0;
    while (std::getline(in, line)) {
      auto record = nlohmann::json::parse(line);
      ++total;
      auto result = parser.parse(record["text"].get<std::string>());
      std::string why;
      if (result.ok && json_matches(record["expected"], steps(result), &why)) ++passed;
      else ADD_FAILURE() << record["text"] << "\n  expected " << record["expected"].dump() << "\n  got " << steps(result).dump()
                         << "\n  " << (result.ok ? why : result.error);
    }
    EXPECT_EQ(passed, total) << file;
  }
}

}  // namespace
}  // namespace errand::language::testing
