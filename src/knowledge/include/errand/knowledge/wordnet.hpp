#pragma once
// Importing WordNet's noun hierarchy (Princeton WordNet 3.0 database files, as Debian's
// wordnet-base installs them under /usr/share/wordnet) into errand categories, so that errand
// can use a large general-purpose hierarchy or check its own against it.
//
// Each noun synset becomes one category: name = first lemma + "_" + the synset's 8-digit offset
// ("dog_02084071", unique), singular = the first lemma with spaces, synonyms = the other lemmas,
// parents = the synsets its hypernym (@) and instance hypernym (@i) pointers name, in file order.

#include <filesystem>
#include <vector>

#include "errand/knowledge/knowledge_base.hpp"

namespace errand::knowledge {

struct WordNetOptions {
  bool glosses = false;  // also keep each synset's definition as the string property "gloss"
};

// Where Debian's wordnet-base puts the database.
[[nodiscard]] std::filesystem::path default_wordnet_dir();

// Reads DIR/data.noun. Throws LoadError with file and line on a malformed line or a pointer to
// a synset that is not in the file.
[[nodiscard]] std::vector<CategorySpec> import_wordnet_nouns(const std::filesystem::path& wordnet_dir,
                                                             const WordNetOptions& options = {});

}  // namespace errand::knowledge
