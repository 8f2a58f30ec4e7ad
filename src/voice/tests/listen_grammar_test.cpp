// The command grammar and the pronunciation dictionary: made from a world's vocabulary and the
// language file, so another world changes them without code; espeak-ng fills in unknown names.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "errand/common/error.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/voice/pronunciation.hpp"
#include "errand/voice/speech_grammar.hpp"

namespace errand::voice {
namespace {

std::filesystem::path world(const std::string& name) { return language::default_world_dir().parent_path() / name; }

bool has_word(const SpeechGrammar& grammar, const std::string& word) {
  auto words = grammar.words();
  return std::binary_search(words.begin(), words.end(), word);
}

TEST(SpeechGrammar, ListensForTheWorldsNamesAndTheLanguageFilesVerbs) {
  auto language = language::load_language_file(language::default_language_file());
  auto grammar = make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language);
  EXPECT_TRUE(has_word(grammar, "mangostane"));
  EXPECT_TRUE(has_word(grammar, "dishwasher"));
  EXPECT_TRUE(has_word(grammar, "salute"));
  auto jsgf = grammar.to_jsgf();
  EXPECT_EQ(jsgf.rfind("#JSGF V1.0;", 0), 0u);
  EXPECT_NE(jsgf.find("public <command> ="), std::string::npos);
  EXPECT_NE(jsgf.find("tv stand"), std::string::npos);
}

TEST(SpeechGrammar, AnotherWorldGivesAnotherGrammarWithNoCodeChange) {
  auto language = language::load_language_file(language::default_language_file());
  auto incheon = make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language);
  auto oakridge = make_speech_grammar(language::vocabulary_for_world(world("oakridge_care_home")), language);
  EXPECT_NE(incheon.key, oakridge.key);
  EXPECT_TRUE(has_word(oakridge, "kwame"));
  EXPECT_TRUE(has_word(oakridge, "pharmacy"));
  EXPECT_FALSE(has_word(oakridge, "mangostane"));
  EXPECT_FALSE(has_word(incheon, "kwame"));
  // The same inputs give the same grammar (the cache key is stable).
  EXPECT_EQ(make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language).key, incheon.key);
}

TEST(SpeechGrammar, ASmallerWordListMeansFewerVerbs) {
  auto language = language::load_language_file(language::default_language_file());
  auto vocabulary = language::vocabulary_for_world(world("incheon2026"));
  auto all = make_speech_grammar(vocabulary, language, {.phrases_per_list = 0});
  auto few = make_speech_grammar(vocabulary, language, {.phrases_per_list = 2});
  EXPECT_TRUE(has_word(all, "usher"));  // the last guide verb of en.yaml
  EXPECT_FALSE(has_word(few, "usher"));
  EXPECT_TRUE(has_word(few, "go"));
  EXPECT_TRUE(has_word(few, "mangostane"));  // world names are never cut
}

TEST(SpeechGrammar, SampledSentencesAreReproducibleAndUseOnlyGrammarWords) {
  auto language = language::load_language_file(language::default_language_file());
  auto grammar = make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language);
  auto first = grammar.sample(50, 7);
  EXPECT_EQ(first, grammar.sample(50, 7));
  EXPECT_NE(first, grammar.sample(50, 8));
  auto words = grammar.words();
  for (const auto& sentence : first) {
    std::istringstream in(sentence);
    for (std::string w; in >> w;) EXPECT_TRUE(std::binary_search(words.begin(), words.end(), w)) << w;
  }
}

TEST(SpeechGrammar, WithoutWordsDropsWhatNeedsThem) {
  SpeechGrammar grammar;
  grammar.rules["command"] = {{{"go", false, false, false}, {"place", true, false, false}}};
  grammar.rules["place"] = {{{"kitchen", false, false, false}}, {{"zzyzx", false, false, false}}};
  auto kept = grammar.without_words({"zzyzx"});
  EXPECT_EQ(kept.words(), (std::vector<std::string>{"go", "kitchen"}));
  auto none = grammar.without_words({"zzyzx", "kitchen"});
  EXPECT_TRUE(none.rules.empty());
}

TEST(ArpaModel, HasEveryOrderAndTheSentenceMarks) {
  auto arpa = make_arpa_model({"go to the kitchen", "go to the bedroom"});
  EXPECT_NE(arpa.find("ngram 1=7"), std::string::npos);  // <s> </s> go to the kitchen bedroom
  EXPECT_NE(arpa.find("\\3-grams:"), std::string::npos);
  EXPECT_NE(arpa.find(" go to the\n"), std::string::npos);
  EXPECT_NE(arpa.find("\\end\\"), std::string::npos);
}

TEST(Pronunciation, EspeakPhonemesMapToCmuPhones) {
  EXPECT_EQ(espeak_to_cmu("m'aNg@st,eIn"), "M AE NG G AH S T EY N");
  EXPECT_EQ(espeak_to_cmu("s'0dZu:"), "S AA JH UW");
  EXPECT_EQ(espeak_to_cmu("'',_"), "");
}

TEST(Pronunciation, UnknownWordsComeFromEspeak) {
  PronunciationDictionary known(default_pronunciation_dictionary());
  ASSERT_NE(known.find("kitchen"), nullptr);
  EXPECT_EQ(known.find("mangostane"), nullptr);
  std::vector<std::string> missing;
  auto entries = pronunciation_entries({"kitchen", "mangostane"}, known, &missing);
  EXPECT_NE(entries.find("kitchen K IH CH AH N\n"), std::string::npos);
  EXPECT_NE(entries.find("mangostane M "), std::string::npos);
  EXPECT_TRUE(missing.empty());
}

TEST(Pronunciation, AMalformedDictionaryNamesFileAndLine) {
  auto file = std::filesystem::temp_directory_path() / "errand_listen_bad.dict";
  {
    std::ofstream out(file);
    out << "kitchen K IH CH AH N\nlonely\n";
  }
  try {
    PronunciationDictionary dictionary(file);
    FAIL() << "a word without phones was accepted";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, file.string());
    EXPECT_EQ(error.where().line, 2u);
  }
  std::filesystem::remove(file);
  EXPECT_THROW(PronunciationDictionary("/nonexistent/errand.dict"), LoadError);
}

}  // namespace
}  // namespace errand::voice
