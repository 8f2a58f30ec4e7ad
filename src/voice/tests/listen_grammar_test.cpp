// The command grammar and the pronunciation dictionary: made from a world's vocabulary and the
// language file, so another world changes them without code; espeak-ng fills in unknown names.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "errand/common/error.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/voice/language_model.hpp"
#include "errand/voice/listener.hpp"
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

// "tail" (a way to say follow) sounds like "tell", which commands say far more often: a recogniser
// that may hear it heard "tail the person at the dishwasher" for "tell the person ...". The
// language file's unheard phrases are understood when typed but not listened for.
TEST(SpeechGrammar, UnheardPhrasesAreUnderstoodButNotListenedFor) {
  auto language = language::load_language_file(language::default_language_file());
  ASSERT_NE(std::find(language.unheard.begin(), language.unheard.end(), "tail"), language.unheard.end());
  auto vocabulary = language::vocabulary_for_world(world("incheon2026"));
  auto grammar = make_speech_grammar(vocabulary, language, {.phrases_per_list = 0});
  EXPECT_FALSE(has_word(grammar, "tail"));
  EXPECT_TRUE(has_word(grammar, "trail")) << "the other follow verbs are still listened for";
  EXPECT_TRUE(has_word(grammar, "tell"));
  language.unheard.clear();
  EXPECT_TRUE(has_word(make_speech_grammar(vocabulary, language, {.phrases_per_list = 0}), "tail"));
  language.unheard = {"follow"};
  EXPECT_FALSE(has_word(make_speech_grammar(vocabulary, language, {.phrases_per_list = 0}), "follow"));
}

// The language model's sentences come from the language file's lists, so its cache key must follow
// them: with the key of the templates and counts alone, marking "tail" unheard left the cached
// model hearing "tail".
TEST(LanguageModel, ItsSentencesAndKeyFollowTheLanguageFile) {
  auto language = language::load_language_file(language::default_language_file());
  auto vocabulary = language::vocabulary_for_world(world("incheon2026"));
  auto sources = with_default_templates();
  sources.shape_sentences = 300;
  sources.clause_sentences = 300;
  sources.template_sentences = 3000;
  const auto key = language_model_key(vocabulary, language, sources);
  EXPECT_EQ(language_model_key(vocabulary, language, sources), key) << "the same inputs, the same key";
  auto heard = [](const std::vector<std::string>& sentences, const std::string& word) {
    return std::count_if(sentences.begin(), sentences.end(), [&](const std::string& sentence) {
      return (" " + sentence + " ").find(" " + word + " ") != std::string::npos;
    });
  };
  auto sentences = language_model_sentences(vocabulary, language, sources);
  EXPECT_EQ(heard(sentences, "tail"), 0);
  EXPECT_GT(heard(sentences, "follow"), 0);
  language.unheard.clear();
  EXPECT_NE(language_model_key(vocabulary, language, sources), key);
  EXPECT_GT(heard(language_model_sentences(vocabulary, language, sources), "tail"), 0);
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

// The words of each command of a corpus, as the parser tokenises them.
std::vector<std::vector<std::string>> corpus_commands(const std::filesystem::path& file) {
  std::vector<std::vector<std::string>> commands;
  for (const auto& sentence : corpus_sentences(file)) {
    std::vector<std::string> words;
    std::istringstream in(sentence);
    for (std::string w; in >> w;) words.push_back(w);
    commands.push_back(std::move(words));
  }
  return commands;
}

// Every command of the official generator, in two arenas, is one of the spoken shapes: the
// shapes are the generator's, and the arena's names fill them in with no code change.
TEST(SpeechGrammar, EveryGeneratorCommandIsASpokenShapeInBothArenas) {
  auto language = language::load_language_file(language::default_language_file());
  auto corpora = language::default_world_dir().parent_path().parent_path() / "corpora";
  for (const auto& [arena, corpus] : {std::pair{"incheon2026", "gpsr-incheon2026-dev.jsonl"},
                                      std::pair{"oakridge_care_home", "gpsr-oakridge_care_home.jsonl"}}) {
    auto grammar = make_speech_grammar(language::vocabulary_for_world(world(arena)), language);
    ASSERT_EQ(grammar.shaped_rule, "s_command");
    auto commands = corpus_commands(corpora / corpus);
    ASSERT_GT(commands.size(), 1000u);
    std::size_t outside = 0;
    for (const auto& words : commands)
      if (!grammar.accepts(words, grammar.shaped_rule)) {
        if (++outside <= 5) ADD_FAILURE() << arena << ": not a spoken shape: " << testing::PrintToString(words);
      }
    EXPECT_EQ(outside, 0u) << arena;
  }
}

TEST(SpeechGrammar, TheShapesAreTighterThanTheClauseGrammar) {
  auto language = language::load_language_file(language::default_language_file());
  auto grammar = make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language);
  std::vector<std::string> usual{"bring", "me", "a", "pepsi", "from", "the", "shelf"};
  std::vector<std::string> reworded{"please", "bring", "me", "the", "pepsi", "from", "the", "shelf"};
  EXPECT_TRUE(grammar.accepts(usual, grammar.shaped_rule));
  EXPECT_TRUE(grammar.accepts(usual));
  EXPECT_FALSE(grammar.accepts(reworded, grammar.shaped_rule));
  EXPECT_TRUE(grammar.accepts(reworded));
  // The shapes' JSGF holds only what the shapes need, and no synonym of a world name.
  auto shapes = grammar.to_jsgf(grammar.shaped_rule);
  EXPECT_NE(shapes.find("public <s_command> ="), std::string::npos);
  EXPECT_EQ(shapes.find("<sentence>"), std::string::npos);
  EXPECT_EQ(shapes.find("greyish"), std::string::npos);
  EXPECT_EQ(grammar.to_jsgf().find("<s_command>"), std::string::npos);
}

TEST(SpeechGrammar, WithoutSpokenShapesOnlyTheClauseGrammarIsListenedFor) {
  auto language = language::load_language_file(language::default_language_file());
  auto vocabulary = language::vocabulary_for_world(world("incheon2026"));
  EXPECT_TRUE(make_speech_grammar(vocabulary, language, {.shapes = false}).shaped_rule.empty());
  language.spoken.clear();
  EXPECT_TRUE(make_speech_grammar(vocabulary, language).shaped_rule.empty());
}

TEST(SpeechGrammar, AShapeNamingNoRuleIsAnError) {
  auto language = language::load_language_file(language::default_language_file());
  language.spoken["command"].push_back("{v_navigate} to the {rom}");
  try {
    (void)make_speech_grammar(language::vocabulary_for_world(world("incheon2026")), language);
    FAIL() << "a reference to no rule was accepted";
  } catch (const GrammarError& error) {
    EXPECT_NE(std::string(error.what()).find("{rom}"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace errand::voice
