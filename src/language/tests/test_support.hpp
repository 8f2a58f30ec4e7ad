#pragma once
// Parsers over the shipped language file and the test vocabularies, shared by the language tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"
#include "errand/language/world_vocabulary.hpp"

namespace errand::language::testing {

inline std::filesystem::path source_dir() { return ERRAND_SOURCE_DIR; }
inline std::filesystem::path corpora() { return source_dir() / "data" / "corpora"; }

// The parser for a world: its folder under data/worlds when the world module built it, else the
// vocabulary generated from the arena of the same name.
inline const Parser& parser_for(const std::string& world) {
  static std::map<std::string, std::unique_ptr<Parser>> parsers;
  auto& parser = parsers[world];
  if (!parser) {
    auto folder = source_dir() / "data" / "worlds" / world;
    auto vocabulary = std::filesystem::is_directory(folder) ? vocabulary_for_world(folder)
                                                            : load_vocabulary(corpora() / "vocabularies" / (world + ".yaml"));
    parser = std::make_unique<Parser>(vocabulary, load_language_file(source_dir() / "data" / "language" / "en.yaml"));
  }
  return *parser;
}

inline const Parser& incheon() { return parser_for("incheon2026"); }

inline const Parser& thesis() {
  static Parser parser(load_vocabulary(corpora() / "vocabularies" / "thesis.yaml"),
                       load_language_file(source_dir() / "data" / "language" / "en.yaml"));
  return parser;
}

// The steps of a parse as the spec's JSON.
inline nlohmann::json steps(const ParseResult& result) { return nlohmann::json::parse(to_json(result)["steps"].dump()); }

// "" when the parse matches the expected steps (spec rules), else why not, with the frames got.
inline std::string mismatch(const Parser& parser, const std::string& text, const std::string& expected_steps) {
  auto result = parser.parse(text);
  auto expected = nlohmann::json::parse(expected_steps);
  std::string why;
  if (!result.ok) return "not understood: " + result.error + " | got " + steps(result).dump();
  if (!json_matches(expected, steps(result), &why)) return why + " | got " + steps(result).dump();
  return "";
}

// The steps exactly (no extra fields, nothing missing), as the spec's JSON.
inline std::string exactly(const std::string& text) {
  auto result = incheon().parse(text);
  return std::string(result.ok ? "" : "REFUSED ") + steps(result).dump();
}

inline nlohmann::json json(const char* text) { return nlohmann::json::parse(text); }

// The parse refuses and asks back.
inline void expect_refused(const std::string& text) {
  auto result = incheon().parse(text);
  EXPECT_FALSE(result.ok) << text << " -> " << steps(result).dump();
  EXPECT_FALSE(result.error.empty()) << text;
  EXPECT_FALSE(result.question.empty()) << text;
}

}  // namespace errand::language::testing
