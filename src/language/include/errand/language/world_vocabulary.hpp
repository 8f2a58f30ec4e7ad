#pragma once
// The vocabulary of a world folder (data/worlds/<name>/): what `errand parse --world DIR` and the
// planner's parser use. Built from the loaded world and the knowledge base when errand has the
// world and knowledge modules (vocabulary_from_world); a YAML vocabulary file given instead of a
// folder is read with load_vocabulary.

#include <filesystem>

#include "errand/language/vocabulary.hpp"

namespace errand::language {

// world_dir may be a world folder or a vocabulary YAML file. Throws errand::LoadError saying
// what is missing or wrong.
[[nodiscard]] Vocabulary vocabulary_for_world(const std::filesystem::path& world_dir);

// data_dir()/worlds/incheon2026
[[nodiscard]] std::filesystem::path default_world_dir();

}  // namespace errand::language

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/world/world.hpp"

namespace errand::language {

// The vocabulary of a loaded world: its rooms, locations (doors too), objects and people with
// their names and synonyms; the categories of its objects with the knowledge base's singular,
// plural and synonyms; and the knowledge base's gestures, poses, colours, garments and talk
// topics (descendants of "gesture", "pose", "color", "garment", "talk_topic") with their phrases.
// The only place that knows about World and KnowledgeBase.
[[nodiscard]] Vocabulary vocabulary_from_world(const world::World& world, const knowledge::KnowledgeBase& knowledge);

}  // namespace errand::language
