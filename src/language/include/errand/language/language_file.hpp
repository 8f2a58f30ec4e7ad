#pragma once
// The language file (data/language/en.yaml): the words of a language that are not names of
// things in a world. Verb synonyms per verb class, prepositions, fillers and politeness phrases,
// connectives, pronouns, person nouns, superlatives, the questions the robot asks back, and extra
// phrases for attributes the knowledge base names. Format in docs/language.md.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace errand::language {

struct LanguageFile {
  // Word lists by role; every list maps a key (a verb class, a preposition role, ...) to phrases.
  // Keys the parser knows are listed in docs/language.md; unknown keys are a LoadError.
  std::map<std::string, std::vector<std::string>> verbs;         // verb class: verbs ("go", "move", ...)
  std::map<std::string, std::vector<std::string>> simple_tasks;  // task: verbs, one person/object
  std::map<std::string, std::vector<std::string>> place_tasks;   // task: phrases, one place or none
  std::map<std::string, std::vector<std::string>> prepositions;  // "to", "from", "on", "at", "of", "with"
  std::map<std::string, std::vector<std::string>> pronouns;      // "it", "person", "me", "here", "there", "self"
  std::map<std::string, std::vector<std::string>> words;         // fillers, connectives, ... by role
  std::map<std::string, std::vector<std::string>> properties;    // "biggest": ["biggest", "largest one"]
  std::map<std::string, std::vector<std::string>> info;          // "name": ["name"], "pose": [...]
  std::map<std::string, std::vector<std::string>> answer_kinds;  // "question": [...], "quiz": [...]
  std::map<std::string, std::vector<std::string>> count_what;    // unused keys reserved
  // Extra phrases for knowledge-base attributes: kind ("gesture", "pose", "topic", "color") ->
  // id -> phrases. Ids the vocabulary does not have are ignored.
  std::map<std::string, std::map<std::string, std::vector<std::string>>> attribute_phrases;
  // Version 2 (everyday requests, docs/language.md):
  std::map<std::string, std::vector<std::string>> quantities;  // "all" or a number >= 2 -> phrases ("both")
  std::map<std::string, std::vector<std::string>> numbers;     // a whole number -> words ("two", "thirty")
  std::map<std::string, std::vector<std::string>> durations;   // "second", "minute", "hour", "half" -> words
  std::map<std::string, std::vector<std::string>> asking;      // "location", "contents", "presence" -> phrases
  std::map<std::string, std::string> questions;  // slot -> question asked back, "{object}" filled in
  // The shapes commands are usually said in, for the speech grammar (docs/voice.md): rule name ->
  // alternatives, each words, {rule} references and [optional parts]. "command" is the top rule.
  // Kept as written; the loader has checked the brackets and names.
  std::map<std::string, std::vector<std::string>> spoken;
  // Phrases understood when typed but not listened for: each sounds like a phrase commands say
  // far more often ("tail" like "tell"), so a recogniser that may hear it hears it mostly for
  // the other (docs/voice.md).
  std::vector<std::string> unheard;
};

// The verb classes errand's parser has a reader for (src/language/src/readers/): the keys a
// language file's `verbs:` section may use.
std::vector<std::string> verb_class_names();

// Throws errand::LoadError with file and line when the file cannot be read or has a bad shape.
[[nodiscard]] LanguageFile load_language_file(const std::filesystem::path& file);

// data_dir()/language/en.yaml
[[nodiscard]] std::filesystem::path default_language_file();

}  // namespace errand::language
