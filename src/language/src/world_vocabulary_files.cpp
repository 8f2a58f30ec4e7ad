// vocabulary_for_world for a YAML vocabulary file, and for a world folder through the world and
// knowledge modules.
#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/language/world_vocabulary.hpp"

namespace errand::language {

Vocabulary vocabulary_from_world_folder(const std::filesystem::path& world_dir);  // world_vocabulary.cpp

std::filesystem::path default_world_dir() { return data_dir() / "worlds" / "incheon2026"; }

Vocabulary vocabulary_for_world(const std::filesystem::path& world_dir) {
  std::error_code error;
  if (std::filesystem::is_regular_file(world_dir, error)) return load_vocabulary(world_dir);
  if (std::filesystem::is_regular_file(world_dir / "vocabulary.yaml", error)) return load_vocabulary(world_dir / "vocabulary.yaml");
  if (std::filesystem::is_directory(world_dir, error)) return vocabulary_from_world_folder(world_dir);
  // No world there: the vocabulary generated from the arena of the same name.
  auto generated = data_dir() / "corpora" / "vocabularies" / (world_dir.filename().string() + ".yaml");
  if (std::filesystem::is_regular_file(generated, error)) return load_vocabulary(generated);
  throw LoadError({world_dir.string(), 0, 0}, "no world here (neither a world folder nor a vocabulary file)");
}

}  // namespace errand::language
