// From audio to frames or a question back.
#include "errand/voice/listener.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>

#include "errand/common/corpus.hpp"
#include "errand/language/json.hpp"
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

// Heard words the steps do not account for: words the parser does not know, left out ("go to the
// kitchen and zorbly") or taken for a person's name ("learn on the tv": a person called "tv"),
// names no step holds ("tail the person at the dishwasher but over the person at the cooking
// table"), and "a" before a plural ("grab a drinks"). A verb that heads no step fails the parse
// itself. Correct parses of the corpora's texts have next to none (docs/voice.md).
std::vector<std::string> unexplained_words(const Hearing& hearing, const language::ParseResult& parse,
                                           const language::Lexicon* lexicon) {
  std::vector<std::string> words = parse.unknown_words;
  words.insert(words.end(), parse.unknown_names.begin(), parse.unknown_names.end());
  if (lexicon != nullptr) {
    std::vector<std::string> heard;
    for (const auto& w : hearing.words) heard.push_back(w.word);
    auto left_out = language::names_left_out(*lexicon, heard, parse);
    words.insert(words.end(), left_out.begin(), left_out.end());
    auto disagree = language::articles_that_disagree(*lexicon, heard);
    words.insert(words.end(), disagree.begin(), disagree.end());
  }
  return words;
}

// Whether a word of this kind decides what the command is, so that guessing it changes the task:
// a verb or simple task says what is done; a filler is dropped, and may stand where words were
// said that the command then goes without; the words that give a command its structure make a
// condition ("if"), an "otherwise", a negation, a correction, an exception, an order ("but
// first"), a quantity ("both"), a question ("where is", "how many"), a slot's role ("to",
// "from", "on") or a new step ("and", "then") of what was said. Guessed, they made "if morgan is
// on the sofa if the coke else give the pepsi" (for "..., give him a coke, else ...") a
// condition on a condition, "till the whats on the counter" (for "tell jane ...") a question for
// the operator, and "greet axel from all riddle the living room" a greeting in the living room.
// Articles are not among them: "the" is heard unsurely in most commands and decides nothing.
bool decides_the_command(language::WordKind kind) {
  using language::WordKind;
  switch (kind) {
    case WordKind::verb:
    case WordKind::simple_task:
    case WordKind::filler:
    case WordKind::condition:
    case WordKind::otherwise:
    case WordKind::negation:
    case WordKind::correction:
    case WordKind::except:
    case WordKind::order:
    case WordKind::quantity:
    case WordKind::ask:
    case WordKind::how_many:
    case WordKind::preposition:
    case WordKind::connective:
      return true;
    default:
      return false;
  }
}

// The first heard phrase below the threshold (its least sure word) that decides the command
// (decides_the_command). Phrases, not words: "left" is a filler on its own but part of the
// gesture "raising their left arm", and "hand" a verb but part of "hand towel"; an unsure name is
// confirmed instead.
bool says_what_is_done(language::WordKind kind) {
  return kind == language::WordKind::verb || kind == language::WordKind::simple_task;
}

std::optional<std::string> unsure_deciding_word(const Hearing& hearing, const language::Lexicon& lexicon,
                                                double verb_threshold, double structure_threshold) {
  std::vector<std::string> heard;
  for (const auto& w : hearing.words) heard.push_back(w.word);
  for (const auto& phrase : language::detail::heard_phrases(lexicon, heard)) {
    if (phrase.meanings == nullptr) continue;
    double least = 1.0;
    for (std::size_t i = phrase.begin; i < phrase.end; ++i) least = std::min(least, hearing.words[i].confidence);
    if (least >= std::max(verb_threshold, structure_threshold)) continue;
    bool unsure = false, name = false;
    for (const auto& meaning : *phrase.meanings) {
      name = name || language::is_world_name(meaning.kind);
      const double threshold = says_what_is_done(meaning.kind) ? verb_threshold : structure_threshold;
      unsure = unsure || (decides_the_command(meaning.kind) && least < threshold);
    }
    if (unsure && !name) return language::detail::words_of(heard, phrase);
  }
  return std::nullopt;
}

}  // namespace

std::string to_string(AskBack::Reason reason) {
  switch (reason) {
    case AskBack::Reason::none: return "none";
    case AskBack::Reason::nothing_heard: return "nothing_heard";
    case AskBack::Reason::unexplained_words: return "unexplained_words";
    case AskBack::Reason::unsure_name: return "unsure_name";
    case AskBack::Reason::unsure_names: return "unsure_names";
    case AskBack::Reason::unsure_word: return "unsure_word";
    case AskBack::Reason::unsure_meaning: return "unsure_meaning";
    case AskBack::Reason::missing_slot: return "missing_slot";
    case AskBack::Reason::not_understood: return "not_understood";
  }
  return "none";
}

AskBack decide_ask_back(const Hearing& hearing, const language::ParseResult& parse,
                        const language::LanguageFile& language, const language::Lexicon* lexicon,
                        double word_threshold, double structure_word_threshold) {
  AskBack ask;
  auto repeat = [&](AskBack::Reason reason) {
    ask.reason = reason;
    ask.question = question_or(language, "repeat", "Please repeat the command.");
    return ask;
  };
  if (hearing.empty()) return repeat(AskBack::Reason::nothing_heard);
  // Confirming a name would not help: the command would still rest on words nobody explained.
  if (parse.ok && !parse.steps.empty()) {
    auto unexplained = unexplained_words(hearing, parse, lexicon);
    if (!unexplained.empty()) {
      ask.word = unexplained.front();
      return repeat(AskBack::Reason::unexplained_words);
    }
  }
  // Also when nothing is to be done: a guessed "don't" would drop what was asked.
  if (parse.ok && lexicon != nullptr)
    if (auto word = unsure_deciding_word(hearing, *lexicon, word_threshold, structure_word_threshold)) {
      ask.word = *word;
      return repeat(AskBack::Reason::unsure_word);
    }
  // The least sure name first: it is the one most likely swapped for another.
  const language::Correction* unsure = nullptr;
  for (const auto& correction : parse.corrections)
    if (unsure == nullptr || correction.confidence < unsure->confidence) unsure = &correction;
  std::set<std::string> unsure_names;
  for (const auto& correction : parse.corrections) unsure_names.insert(correction.taken_for);
  if (unsure_names.size() > 1 && !parse.steps.empty()) return repeat(AskBack::Reason::unsure_names);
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
  for (const auto& line : read_corpus(jsonl, {.fields = {{"text", FieldKind::string, true}}}).lines) {
    std::string sentence;
    for (const auto& token : language::tokenize(line.entry["text"].get<std::string>()))
      if (token != "," && token != ".") sentence += (sentence.empty() ? "" : " ") + token;
    if (!sentence.empty()) sentences.push_back(std::move(sentence));
  }
  return sentences;
}

Listener::Listener(const language::Vocabulary& vocabulary, const language::LanguageFile& language,
                   const ListenerOptions& options)
    : language_(language),
      parser_(vocabulary, language),
      grammar_(make_speech_grammar(vocabulary, language, options.grammar)),
      threshold_(options.name_confidence_threshold),
      deciding_word_threshold_(options.deciding_word_threshold),
      structure_word_threshold_(options.structure_word_threshold),
      meaning_margin_(options.meaning_margin),
      min_agreement_(options.min_agreement),
      act_on_misfit_shapes_(options.act_on_misfit_shapes) {
  RecognizerOptions recognizer_options = options.recognizer;
  if (options.everyday_model && recognizer_options.fallback) {
    auto sources = options.model;
    sources.rewordings = options.rewordings;
    recognizer_options.model_key = language_model_key(vocabulary, language, sources);
    // Called only while the recogniser is made, and only when its model is not cached.
    recognizer_options.model_sentences = [&vocabulary, &language, sources] {
      return language_model_sentences(vocabulary, language, sources);
    };
  } else if (!options.rewordings.empty()) {
    auto more = corpus_sentences(options.rewordings);
    recognizer_options.extra_sentences.insert(recognizer_options.extra_sentences.end(), more.begin(), more.end());
  }
  recognizer_ = std::make_unique<Recognizer>(grammar_, recognizer_options);
}

Understanding Listener::listen(const Audio& audio) { return understand_best(recognizer_->recognize(audio)); }

namespace {

// 2: frames that can be acted on with no word guessed; 1: frames, with a word guessed (a
// correction) or left unexplained; 0: no frames.
int groundedness(const Understanding& understanding) {
  const auto& parse = understanding.parse;
  if (!parse.ok || parse.steps.empty()) return 0;
  // A hypothesis that means the same without a guessed verb or filler is taken over one with it.
  bool unexplained = understanding.ask_back.reason == AskBack::Reason::unexplained_words ||
                     understanding.ask_back.reason == AskBack::Reason::unsure_word;
  return parse.corrections.empty() && !unexplained ? 2 : 1;
}

// One hypothesis of a hearing, understood.
struct Way {
  std::size_t index;
  Understanding understanding;
  int grounded;
  std::string frames;  // the steps as JSON, to compare meanings
};

// Whether the language model, heard as a check of shapes that fit only just (the first way),
// makes a command and none of its hypotheses means what the shapes' words mean. A model that
// makes no command at all says nothing against the shapes: long generator commands are often
// beyond it.
bool model_means_otherwise(const std::vector<Way>& ways) {
  bool another_command = false;
  for (const auto& way : ways) {
    if (way.understanding.hearing.by != HeardBy::language_model || way.grounded == 0) continue;
    if (way.frames == ways.front().frames) return false;
    // Even a hypothesis with a guessed word speaks against the shapes: it makes other frames of
    // the same audio (counting only surer ones let "bring me a coke from the sofa", heard for
    // "bring me the coke, no, the pepsi", be acted on again).
    another_command = true;
  }
  return another_command;
}

}  // namespace

Understanding Listener::understand_best(Hearing hearing) const {
  if (hearing.alternatives.size() < 2) return understand(std::move(hearing));
  auto alternatives = std::move(hearing.alternatives);
  hearing.alternatives.clear();
  const HeardBy best_by = alternatives.front().by;
  // Scores compare within one search only: each hypothesis against its own search's best.
  std::map<HeardBy, double> best_score;
  for (const auto& alternative : alternatives) best_score.try_emplace(alternative.by, alternative.score_per_frame);
  std::vector<Way> ways;
  for (std::size_t i = 0; i < alternatives.size(); ++i) {
    const auto& alternative = alternatives[i];
    if (best_score[alternative.by] - alternative.score_per_frame > meaning_margin_) continue;
    Hearing heard = hearing;
    heard.words = alternative.words;
    heard.text = alternative.text;
    heard.by = alternative.by;
    heard.chosen = i;
    auto understanding = understand(std::move(heard));
    int grounded = groundedness(understanding);
    std::string frames;
    for (const auto& step : understanding.parse.steps) frames += language::to_json(step).dump() + "\n";
    ways.push_back({i, std::move(understanding), grounded, std::move(frames)});
  }
  // Only with a negative margin is even the best left out.
  if (ways.empty()) return understand(std::move(hearing));
  // The best search's first hypothesis with grounded frames and no guessed word, else its first
  // with frames at all, else another search's (a shape that did not fit), else its best words.
  auto pick = [&](auto accept) -> Way* {
    for (auto& way : ways)
      if (accept(way)) return &way;
    return nullptr;
  };
  // Shapes that fit only just come first, the language model's list after them as a check: the
  // shapes' words are acted on unless the model hears another command in the same audio.
  if (best_by == HeardBy::shapes) {
    const bool otherwise = ways.front().grounded > 0 && model_means_otherwise(ways);
    auto understanding = std::move(ways.front().understanding);
    // Confirming one name would not help either: a "yes" would act on shapes the model contradicts.
    const bool confirms = understanding.ask_back.reason == AskBack::Reason::unsure_name;
    if ((!understanding.ask_back.needed() || confirms) && otherwise) {
      understanding.ask_back.reason = AskBack::Reason::unsure_meaning;
      understanding.ask_back.question = question_or(language_, "repeat", "Please repeat the command.");
    }
    understanding.hearing.alternatives = std::move(alternatives);
    return understanding;
  }
  Way* chosen = pick([&](const Way& w) { return w.understanding.hearing.by == best_by && w.grounded == 2; });
  if (chosen == nullptr) chosen = pick([&](const Way& w) { return w.understanding.hearing.by == best_by && w.grounded == 1; });
  bool other_search = false;
  if (chosen == nullptr) {
    chosen = pick([&](const Way& w) { return w.understanding.hearing.by != best_by && w.grounded > 0; });
    other_search = chosen != nullptr;
  }
  if (chosen == nullptr) chosen = &ways.front();
  auto understanding = std::move(chosen->understanding);
  if (!understanding.ask_back.needed() && chosen->grounded > 0) {
    // How many of the best search's hypotheses with frames mean the same: a meaning only some of
    // them give is a guess, and so are the words of a shape that fits the audio badly.
    std::size_t with_frames = 0, same = 0;
    for (const auto& way : ways)
      if (way.understanding.hearing.by == best_by && way.grounded > 0) {
        ++with_frames;
        same += way.frames == chosen->frames ? 1 : 0;
      }
    bool unsure = other_search ? !act_on_misfit_shapes_
                               : with_frames > 0 && static_cast<double>(same) < min_agreement_ * static_cast<double>(with_frames);
    if (unsure) {
      understanding.ask_back.reason = AskBack::Reason::unsure_meaning;
      understanding.ask_back.question = question_or(language_, "repeat", "Please repeat the command.");
    }
  }
  understanding.hearing.alternatives = std::move(alternatives);
  return understanding;
}

Understanding Listener::understand(Hearing hearing) const {
  Understanding understanding;
  std::vector<language::ConfidentWord> words;
  for (const auto& w : hearing.words) words.push_back({w.word, w.confidence});
  understanding.parse = words.empty() ? language::ParseResult{} : language::parse_heard(parser_, words, threshold_);
  if (words.empty()) understanding.parse.error = "nothing was heard";
  understanding.hearing = std::move(hearing);
  understanding.ask_back =
      decide_ask_back(understanding.hearing, understanding.parse, language_, &parser_.lexicon(),
                      deciding_word_threshold_, structure_word_threshold_);
  return understanding;
}

}  // namespace errand::voice
