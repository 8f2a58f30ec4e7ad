#pragma once
// The sentences errand's n-gram language model is made from: what people say to a service robot,
// not only the RoboCup@Home generator's shapes. Sampled, with the world's names filled in, from
//   - the language file's spoken shapes (the generator's commands),
//   - the broader clause grammar (every synonym of the language file and the world),
//   - errand's templates of everyday wording (data/voice/said.yaml: polite openings, "once you're
//     in the kitchen ...", corrections, negations, waiting, questions, conditions),
// plus reworded commands (data/corpora/rewordings.jsonl). Another world gives other sentences and
// so another model (the recogniser caches it per hash of what it was made from).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"
#include "errand/voice/speech_grammar.hpp"

namespace errand::voice {

struct LanguageModelSources {
  // Templates of everyday wording in the language file's spoken notation (a "said" rule); empty
  // path: none. A file that cannot be read or holds a bad template is a LoadError naming it.
  std::filesystem::path templates;
  // JSON lines with a "text" field (reworded commands); empty path or missing file: none.
  std::filesystem::path rewordings;
  std::size_t shape_sentences = 12000;
  std::size_t clause_sentences = 4000;
  std::size_t template_sentences = 24000;
  // Each reworded command is counted this many times: they are few, and real.
  std::size_t rewording_weight = 3;
  // Phrases of each language-file list the templates may use (verbs, articles, ...); the model
  // can afford more synonyms than the tight shapes grammar.
  std::size_t phrases_per_list = 10;
  std::uint64_t seed = 1;
};

// The default templates file: data/voice/said.yaml.
[[nodiscard]] std::filesystem::path default_templates_file();
// The default sources with the default templates file.
[[nodiscard]] LanguageModelSources with_default_templates();

// A stable key of everything the sentences are made from: the grammar they are sampled from
// (the world's names, the language file's lists and shapes, the templates), the rewordings' text,
// the counts and the seed. The recogniser adds its own grammar's key.
[[nodiscard]] std::string language_model_key(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
                                             const LanguageModelSources& sources);

// The sentences, tokenised as the parser tokenises commands (no punctuation). Throws LoadError
// for a bad templates file, GrammarError for a template naming a rule errand does not know.
[[nodiscard]] std::vector<std::string> language_model_sentences(const language::Vocabulary& vocabulary,
                                                                const language::LanguageFile& language,
                                                                const LanguageModelSources& sources);

// Templates of a file: its spoken rules (all but "command"). Throws LoadError with file and line.
[[nodiscard]] std::map<std::string, std::vector<std::string>> load_templates(
    const std::filesystem::path& file);

}  // namespace errand::voice
