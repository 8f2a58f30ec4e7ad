// errand_map_corpus: maps a GPSR corpus onto another arena. Every entity of the source world is
// mapped consistently onto an entity of the same kind in the target world (room -> room,
// placeable location -> placeable location, other location -> other location, object -> object,
// category -> category, name -> name), in the command text and in the expected frames alike, so
// that the mapped corpus tests the parser on the second arena's names.
//
//   errand_map_corpus SOURCE_WORLD TARGET_WORLD IN.jsonl OUT.jsonl
//
// A world is a world folder or a vocabulary YAML file (see world_vocabulary.hpp). Names the two
// worlds share (entrance, exit) map to themselves.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "errand/common/atomic_file.hpp"
#include "errand/common/corpus.hpp"
#include "errand/common/diagnostics.hpp"
#include "errand/common/error.hpp"
#include "errand/common/text.hpp"
#include "errand/language/world_vocabulary.hpp"

namespace {

using errand::language::Vocabulary;

struct Mapping {
  std::map<std::string, std::string> to;          // source name -> target name
  std::map<std::string, std::string> phrase_to;   // source phrase (singular or plural) -> target phrase
  std::map<std::string, std::string> phrase_name; // source phrase -> source canonical name
};

// Maps the i-th source name to the i-th target name (cycling), names both lists share to themselves.
void map_names(Mapping& mapping, const std::vector<std::string>& source, const std::vector<std::string>& target) {
  if (target.empty()) return;
  std::set<std::string> shared;
  for (const auto& name : source)
    if (std::find(target.begin(), target.end(), name) != target.end()) shared.insert(name);
  std::vector<std::string> free;
  for (const auto& name : target)
    if (shared.count(name) == 0) free.push_back(name);
  std::size_t next = 0;
  for (const auto& name : source) {
    std::string mapped = shared.count(name) != 0 ? name : (free.empty() ? target[next++ % target.size()] : free[next++ % free.size()]);
    mapping.to[name] = mapped;
    mapping.phrase_to[name] = mapped;
    mapping.phrase_name[name] = name;
  }
}

Mapping build_mapping(const Vocabulary& source, const Vocabulary& target) {
  Mapping mapping;
  auto names = [](const auto& list, auto get) {
    std::vector<std::string> out;
    for (const auto& entry : list) out.push_back(errand::normalize_name(get(entry)));
    return out;
  };
  map_names(mapping, names(source.rooms, [](const auto& e) { return e.name; }), names(target.rooms, [](const auto& e) { return e.name; }));
  for (bool placeable : {true, false}) {
    std::vector<std::string> from, to;
    for (const auto& location : source.locations)
      if (location.placeable == placeable) from.push_back(errand::normalize_name(location.name));
    for (const auto& location : target.locations)
      if (location.placeable == placeable) to.push_back(errand::normalize_name(location.name));
    map_names(mapping, from, to);
  }
  map_names(mapping, names(source.objects, [](const auto& e) { return e.name; }), names(target.objects, [](const auto& e) { return e.name; }));
  map_names(mapping, names(source.people, [](const auto& e) { return e.name; }), names(target.people, [](const auto& e) { return e.name; }));
  auto source_categories = names(source.categories, [](const auto& e) { return e.singular; });
  auto target_categories = names(target.categories, [](const auto& e) { return e.singular; });
  map_names(mapping, source_categories, target_categories);
  // Plural category words map to the target category's plural.
  for (std::size_t i = 0; i < source.categories.size(); ++i) {
    auto singular = errand::normalize_name(source.categories[i].singular);
    const auto& mapped = mapping.to[singular];
    std::string plural = mapped;
    for (const auto& category : target.categories)
      if (errand::normalize_name(category.singular) == mapped && !category.plurals.empty()) plural = errand::normalize_name(category.plurals.front());
    for (const auto& source_plural : source.categories[i].plurals) {
      mapping.phrase_to[errand::normalize_name(source_plural)] = plural;
      mapping.phrase_name[errand::normalize_name(source_plural)] = singular;
    }
  }
  return mapping;
}

// The names a command's expected frames use: only mentions of these are entities to map ("a white
// shirt" an object in one command is clothing in another).
void collect_values(const nlohmann::ordered_json& node, std::set<std::string>& values) {
  if (node.is_object()) {
    for (const auto& [key, value] : node.items()) {
      if (value.is_string() && (key == "object" || key == "category" || key == "name" || key == "to" || key == "at" ||
                                key == "from" || key == "on"))
        values.insert(errand::normalize_name(value.get<std::string>()));
      else collect_values(value, values);
    }
  } else if (node.is_array()) {
    for (const auto& item : node) collect_values(item, values);
  }
}

void map_values(nlohmann::ordered_json& node, const Mapping& mapping) {
  if (node.is_object()) {
    for (auto& [key, value] : node.items()) {
      if (value.is_string() && (key == "object" || key == "category" || key == "name" || key == "to" || key == "at" ||
                                key == "from" || key == "on")) {
        auto it = mapping.to.find(errand::normalize_name(value.get<std::string>()));
        if (it != mapping.to.end()) value = it->second;
      } else {
        map_values(value, mapping);
      }
    }
  } else if (node.is_array()) {
    for (auto& item : node) map_values(item, mapping);
  }
}

bool starts_with_vowel(const std::string& word) { return !word.empty() && std::string("aeiou").find(word[0]) != std::string::npos; }

// Replaces entity mentions in a command by longest match over the source phrases; keeps the
// text's other words as they were, and fixes "a"/"an" before a replaced word.
// Punctuation becomes words of its own, so that "bedroom?" is found; it is glued back after.
std::vector<std::string> words_and_marks(const std::string& text) {
  std::vector<std::string> words;
  for (const auto& piece : errand::split_words(text)) {
    std::size_t begin = 0, end = piece.size();
    while (begin < end && std::ispunct(static_cast<unsigned char>(piece[begin])) != 0) words.push_back(piece.substr(begin++, 1));
    std::vector<std::string> trailing;
    while (end > begin && std::ispunct(static_cast<unsigned char>(piece[end - 1])) != 0 && piece[end - 1] != '\'')
      trailing.insert(trailing.begin(), piece.substr(--end, 1));
    if (end > begin) words.push_back(piece.substr(begin, end - begin));
    words.insert(words.end(), trailing.begin(), trailing.end());
  }
  return words;
}

bool is_mark(const std::string& word) { return word.size() == 1 && std::ispunct(static_cast<unsigned char>(word[0])) != 0; }

std::string map_text(const std::string& text, const Mapping& mapping, const std::set<std::string>& values, std::size_t longest) {
  auto words = words_and_marks(text);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < words.size();) {
    bool replaced = false;
    for (std::size_t length = std::min(longest, words.size() - i); length > 0 && !replaced; --length) {
      std::string phrase;
      for (std::size_t k = 0; k < length; ++k) phrase += (k == 0 ? "" : " ") + errand::to_lower(words[i + k]);
      auto it = mapping.phrase_to.find(phrase);
      if (it == mapping.phrase_to.end() || values.count(mapping.phrase_name.at(phrase)) == 0) continue;
      std::string mapped = it->second;
      if (std::isupper(static_cast<unsigned char>(words[i][0])) != 0) mapped[0] = static_cast<char>(std::toupper(mapped[0]));
      if (!out.empty() && (errand::to_lower(out.back()) == "a" || errand::to_lower(out.back()) == "an")) {
        bool upper = std::isupper(static_cast<unsigned char>(out.back()[0])) != 0;
        out.back() = starts_with_vowel(errand::to_lower(mapped)) ? (upper ? "An" : "an") : (upper ? "A" : "a");
      }
      out.push_back(mapped);
      i += length;
      replaced = true;
    }
    if (!replaced) out.push_back(words[i++]);
  }
  std::string joined;
  for (const auto& word : out) joined += (joined.empty() || is_mark(word) ? "" : " ") + word;
  return joined;
}

}  // namespace

int main(int argc, char** argv) {
  errand::print_diagnostics_to_stderr();
  if (argc != 5) {
    spdlog::error("usage: {} SOURCE_WORLD TARGET_WORLD IN.jsonl OUT.jsonl", argv[0]);
    return 2;
  }
  try {
    auto mapping = build_mapping(errand::language::vocabulary_for_world(argv[1]), errand::language::vocabulary_for_world(argv[2]));
    std::size_t longest = 1;
    for (const auto& [phrase, mapped] : mapping.phrase_to) longest = std::max(longest, errand::split_words(phrase).size());
    std::string out;
    const auto corpus = errand::read_corpus(argv[3], {.fields = {{"text", errand::FieldKind::string, true},
                                                                 {"expected", errand::FieldKind::array, true}}});
    for (const auto& line : corpus.lines) {
      auto record = line.entry;
      nlohmann::ordered_json expected = record["expected"];
      std::set<std::string> values;
      collect_values(expected, values);
      record["text"] = map_text(record["text"].get<std::string>(), mapping, values, longest);
      map_values(expected, mapping);
      record["expected"] = expected;
      out += record.dump() + "\n";
    }
    errand::write_file_atomically(argv[4], out);
  } catch (const errand::LoadError& error) {
    spdlog::error("error: {}: {}", error.where().to_string(), error.reason());
    return 2;
  } catch (const std::exception& error) {
    spdlog::error("error: {}", error.what());
    return 2;
  }
  return 0;
}
