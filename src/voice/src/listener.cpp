// From audio to frames or a question back.
#include "errand/voice/listener.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "errand/language/lexicon.hpp"

namespace errand::voice {
namespace {

std::string question_or(const language::LanguageFile& language, const std::string& key, const std::string& fallback,
                        const std::string& thing = "") {
  auto found = language.questions.find(key);
  std::string text = found == language.questions.end() ? fallback : found->second;
  if (auto at = text.find("{thing}"); at != std::string::npos) text.replace(at, 7, thing);
  return text;
}

}  // namespace

std::string to_string(AskBack::Reason reason) {
  switch (reason) {
    case AskBack::Reason::none: return "none";
    case AskBack::Reason::nothing_heard: return "nothing_heard";
    case AskBack::Reason::unsure_name: return "unsure_name";
    case AskBack::Reason::missing_slot: return "missing_slot";
    case AskBack::Reason::not_understood: return "not_understood";
  }
  return "none";
}

AskBack decide_ask_back(const Hearing& hearing, const language::ParseResult& parse, const language::LanguageFile& language,
                        const language::Lexicon* lexicon) {
  AskBack ask;
  auto repeat = [&](AskBack::Reason reason) {
    ask.reason = reason;
    ask.question = question_or(language, "repeat", "Please repeat the command.");
    return ask;
  };
  if (hearing.empty()) return repeat(AskBack::Reason::nothing_heard);
  // The least sure name first: it is the one most likely swapped for another.
  const language::Correction* unsure = nullptr;
  for (const auto& correction : parse.corrections)
    if (unsure == nullptr || correction.confidence < unsure->confidence) unsure = &correction;
  if (unsure != nullptr && !parse.steps.empty()) {
    ask.reason = AskBack::Reason::unsure_name;
    ask.word = unsure->taken_for;
    // A person is named as such ("Did you say Robin?"), a thing or place with its article.
    std::string thing = unsure->taken_for;
    if (lexicon != nullptr) {
      std::vector<int> ids;
      for (const auto& w : language::tokenize(thing)) ids.push_back(lexicon->word_id(w));
      auto match = ids.empty() ? language::LexiconMatch{} : lexicon->longest_match(ids, 0);
      bool person = match.meanings != nullptr &&
                    std::any_of(match.meanings->begin(), match.meanings->end(),
                                [](const language::Meaning& m) { return m.kind == language::WordKind::person_name; });
      if (!person) thing = "the " + thing;
    }
    ask.question = question_or(language, "confirm", "Did you say {thing}?", thing);
    return ask;
  }
  if (!parse.ok && !parse.question.empty() && !parse.steps.empty()) {
    ask.reason = AskBack::Reason::missing_slot;
    ask.question = parse.question;
    return ask;
  }
  if (!parse.ok) return repeat(AskBack::Reason::not_understood);
  return ask;
}

std::vector<std::string> corpus_sentences(const std::filesystem::path& jsonl) {
  std::vector<std::string> sentences;
  std::ifstream in(jsonl, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    auto record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("text") || !record["text"].is_string()) continue;
    std::string sentence;
    for (const auto& token : language::tokenize(record["text"].get<std::string>()))
      if (token != ",") sentence += (sentence.empty() ? "" : " ") + token;
    if (!sentence.empty()) sentences.push_back(std::move(sentence));
  }
  return sentences;
}

Listener::Listener(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
                   const ListenerOptions& options)
    : language_(language),
      parser_(vocabulary, language),
      grammar_(make_speech_grammar(vocabulary, language, options.grammar)),
      threshold_(options.name_confidence_threshold) {
  RecognizerOptions recognizer_options = options.recognizer;
  if (!options.rewordings.empty()) {
    auto more = corpus_sentences(options.rewordings);
    recognizer_options.extra_sentences.insert(recognizer_options.extra_sentences.end(), more.begin(), more.end());
  }
  recognizer_ = std::make_unique<Recognizer>(grammar_, recognizer_options);
}

Understanding Listener::listen(const Audio& audio) { return understand(recognizer_->recognize(audio)); }

Understanding Listener::understand(Hearing hearing) const {
  Understanding understanding;
  std::vector<language::ConfidentWord> words;
  for (const auto& w : hearing.words) words.push_back({w.word, w.confidence});
  understanding.parse = words.empty() ? language::ParseResult{} : language::parse_heard(parser_, words, threshold_);
  if (words.empty()) understanding.parse.error = "nothing was heard";
  understanding.hearing = std::move(hearing);
  understanding.ask_back = decide_ask_back(understanding.hearing, understanding.parse, language_, &parser_.lexicon());
  return understanding;
}

}  // namespace errand::voice
