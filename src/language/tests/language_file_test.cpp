// Loading the language file and vocabularies: bad files say which file and line.
#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

#include "errand/common/error.hpp"
#include "test_support.hpp"

namespace errand::language::testing {
namespace {

std::filesystem::path write_temp(const std::string& name, const std::string& content) {
  auto path = std::filesystem::temp_directory_path() / ("errand_language_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << content;
  return path;
}

TEST(LanguageFile, ShippedFileLoads) {
  auto language = load_language_file(source_dir() / "data" / "language" / "en.yaml");
  EXPECT_FALSE(language.verbs.at("navigate").empty());
  EXPECT_FALSE(language.prepositions.at("to").empty());
}

TEST(LanguageFile, UnknownVerbClassNamesFileAndLine) {
  auto path = write_temp("bad.yaml", "verbs:\n  navigate: [go]\n  fly: [soar]\n");
  try {
    (void)load_language_file(path);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 3u);
    EXPECT_NE(error.reason().find("fly"), std::string::npos);
  }
  std::filesystem::remove(path);
}

// Phrases understood when typed but not listened for: a list of phrases, else an error with the line.
TEST(LanguageFile, UnheardPhrasesAreAListOfPhrases) {
  auto shipped = load_language_file(source_dir() / "data" / "language" / "en.yaml");
  EXPECT_EQ(shipped.unheard, std::vector<std::string>{"tail"});
  auto good = write_temp("unheard.yaml", "verbs:\n  follow: [follow, tail]\nunheard: [tail]\n");
  EXPECT_EQ(load_language_file(good).unheard, std::vector<std::string>{"tail"});
  std::filesystem::remove(good);
  // A map where a list belongs, and a phrase in no list (a typo): each names its line.
  const std::vector<std::tuple<std::string, std::size_t, std::string>> bad{
      {"verbs:\n  follow: [follow]\nunheard:\n  follow: tail\n", 4, "unheard"},
      {"verbs:\n  follow: [follow, tail]\nunheard: [tial]\n", 3, "'tial' is in no list"}};
  for (const auto& [text, line, why] : bad) {
    auto path = write_temp("unheard_bad.yaml", text);
    try {
      (void)load_language_file(path);
      ADD_FAILURE() << "expected a LoadError for " << text;
    } catch (const LoadError& error) {
      EXPECT_EQ(error.where().line, line) << error.what();
      EXPECT_NE(error.reason().find(why), std::string::npos) << error.reason();
    }
    std::filesystem::remove(path);
  }
}

TEST(LanguageFile, ShippedFileHasSpokenShapes) {
  auto language = load_language_file(source_dir() / "data" / "language" / "en.yaml");
  ASSERT_TRUE(language.spoken.contains("command"));
  EXPECT_GT(language.spoken.at("command").size(), 10u);
}

TEST(LanguageFile, ABadSpokenShapeNamesFileLineAndWhat) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"spoken:\n  command:\n    - \"go to the [{room}\"\n", "'['"},
      {"spoken:\n  command:\n    - \"go to the {room\"\n", "'{'"},
      {"spoken:\n  command:\n    - \"go to the {Room}\"\n", "'R'"},
      {"spoken:\n  command:\n    - \"go to the room]\"\n", "']'"},
      {"spoken:\n  command:\n    - \"go, then stop\"\n", "','"},
      {"spoken:\n  command:\n    - \"[ ]\"\n", "nothing to say"},
      {"spoken:\n  command:\n    - \"{}\"\n", "empty"},
      {"spoken:\n  command: \"go\"\n", "list of shapes"},
      {"spoken:\n  go_next:\n    - \"go\"\n", "no 'command' rule"},
      {"spoken:\n  Command:\n    - \"go\"\n", "lower case"}};
  for (const auto& [text, why] : cases) {
    auto path = write_temp("spoken.yaml", text);
    try {
      (void)load_language_file(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const LoadError& error) {
      EXPECT_GE(error.where().line, 1u) << text;
      EXPECT_NE(error.reason().find(why), std::string::npos) << text << " -> " << error.reason();
    }
    std::filesystem::remove(path);
  }
  auto path = write_temp("spoken_good.yaml", "spoken:\n  command:\n    - \"{v_navigate} to the {place} [and {next}]\"\n");
  EXPECT_EQ(load_language_file(path).spoken.at("command").size(), 1u);
  std::filesystem::remove(path);
}

TEST(LanguageFile, BrokenYamlIsALoadError) {
  auto path = write_temp("broken.yaml", "verbs: [unclosed\n");
  EXPECT_THROW((void)load_language_file(path), LoadError);
  std::filesystem::remove(path);
  EXPECT_THROW((void)load_language_file("/no/such/file.yaml"), LoadError);
}

TEST(LanguageFile, NewVerbWordsNeedNoCode) {
  auto language = load_language_file(source_dir() / "data" / "language" / "en.yaml");
  language.verbs["navigate"].push_back("zoom");
  language.simple_tasks["push"] = {"push", "shove"};
  Parser parser(load_vocabulary(corpora() / "vocabularies" / "thesis.yaml"), language);
  EXPECT_EQ(mismatch(parser, "zoom to the kitchen", R"([{"task":"navigate","to":"kitchen"}])"), "");
  EXPECT_EQ(mismatch(parser, "shove the juice", R"([{"task":"push","object":"juice"}])"), "");
}

TEST(Vocabulary, BadEntryNamesFileAndLine) {
  auto path = write_temp("vocabulary.yaml", "rooms: [kitchen]\nobjects:\n  - {name: cup}\n");
  try {
    (void)load_vocabulary(path);
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().line, 3u);
  }
  std::filesystem::remove(path);
}

TEST(Vocabulary, PluralsDefaultToEnglish) {
  EXPECT_EQ(english_plural("cleaning supply"), "cleaning supplies");
  EXPECT_EQ(english_plural("dish"), "dishes");
  EXPECT_EQ(english_plural("toy"), "toys");
}

TEST(Lexicon, TokenizerAndPhoneticKey) {
  EXPECT_EQ(tokenize("Team's T-shirt, ok."), (std::vector<std::string>{"teams", "t", "shirt", ",", "ok", "."}));
  EXPECT_EQ(soundex("robert"), "R163");
  EXPECT_EQ(soundex("rupert"), "R163");
}

}  // namespace
}  // namespace errand::language::testing
