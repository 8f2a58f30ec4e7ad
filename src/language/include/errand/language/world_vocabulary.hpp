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
