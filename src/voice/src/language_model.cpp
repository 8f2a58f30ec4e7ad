// The sentences of errand's language model: generator shapes, clause grammar, everyday templates
// and reworded commands, all filled with one world's names.
#include "errand/voice/language_model.hpp"

#include <fstream>
#include <sstream>

#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/voice/listener.hpp"

namespace errand::voice {
namespace {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void add_samples(const SpeechGrammar& grammar, const std::string& top, std::size_t count, std::uint64_t seed,
                 std::vector<std::string>& sentences) {
  if (count == 0 || !grammar.rules.contains(top)) return;
  SpeechGrammar from = grammar;
  from.top_rule = top;
  auto more = from.sample(count, seed);
  sentences.insert(sentences.end(), more.begin(), more.end());
}

}  // namespace

std::filesystem::path default_templates_file() { return data_dir() / "voice" / "said.yaml"; }

LanguageModelSources with_default_templates() {
  LanguageModelSources sources;
  sources.templates = default_templates_file();
  return sources;
}

std::map<std::string, std::vector<std::string>> load_templates(const std::filesystem::path& file) {
  // The same loader as the language file's spoken section: file and line for every bad template.
  auto loaded = language::load_language_file(file);
  auto templates = loaded.spoken;
  templates.erase("command");
  if (!loaded.verbs.empty() || !loaded.words.empty())
    throw LoadError({file.string(), 0, 0}, "a templates file holds only a spoken section");
  if (!templates.contains("said"))
    throw LoadError({file.string(), 0, 0}, "the templates have no 'said' rule, the shape of a whole request");
  return templates;
}

namespace {

// The grammar the model's sentences are sampled from: the language file's lists and shapes, the
// world's names and the templates' rules.
SpeechGrammar model_grammar(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
                            const LanguageModelSources& sources) {
  language::LanguageFile with_templates = language;
  if (!sources.templates.empty())
    for (auto& [name, shapes] : load_templates(sources.templates)) {
      if (with_templates.spoken.contains(name))
        throw GrammarError("the templates' rule '" + name + "' (" + sources.templates.string() +
                           ") is also a spoken rule of the language file: name templates' rules said_...");
      with_templates.spoken[name] = shapes;
    }
  GrammarOptions options;
  options.phrases_per_list = sources.phrases_per_list;
  return make_speech_grammar(vocabulary, with_templates, options);
}

}  // namespace

std::string language_model_key(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
                               const LanguageModelSources& sources) {
  // The grammar's key covers the language file's lists as the model uses them (more phrases per
  // list than the recogniser's own grammar) and its unheard phrases.
  std::string key = "lm3\n" + model_grammar(vocabulary, language, sources).key + "\n";
  if (!sources.templates.empty()) key += file_text(sources.templates) + "\n";
  if (!sources.rewordings.empty()) key += file_text(sources.rewordings) + "\n";
  for (auto n : {sources.shape_sentences, sources.clause_sentences, sources.template_sentences,
                 sources.rewording_weight, sources.phrases_per_list})
    key += std::to_string(n) + " ";
  key += std::to_string(sources.seed);
  return stable_hash(key);
}

std::vector<std::string> language_model_sentences(const language::Vocabulary& vocabulary,
                                                  const language::LanguageFile& language,
                                                  const LanguageModelSources& sources) {
  auto grammar = model_grammar(vocabulary, language, sources);
  std::vector<std::string> sentences;
  if (!grammar.shaped_rule.empty())
    add_samples(grammar, grammar.shaped_rule, sources.shape_sentences, sources.seed, sentences);
  add_samples(grammar, grammar.top_rule, sources.clause_sentences, sources.seed + 1, sentences);
  add_samples(grammar, "s_said", sources.template_sentences, sources.seed + 2, sentences);
  if (!sources.rewordings.empty()) {
    auto reworded = corpus_sentences(sources.rewordings);
    for (std::size_t i = 0; i < sources.rewording_weight; ++i)
      sentences.insert(sentences.end(), reworded.begin(), reworded.end());
  }
  return sentences;
}

}  // namespace errand::voice
