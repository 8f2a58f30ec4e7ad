// The command grammar errand listens with, built from a world's vocabulary and the language file.
#include "errand/voice/speech_grammar.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "errand/common/random.hpp"
#include "errand/language/lexicon.hpp"

namespace errand::voice {
namespace {

using language::LanguageFile;
using language::Vocabulary;

GrammarSymbol word(std::string name) { return {std::move(name), false, false, false}; }
GrammarSymbol rule(std::string name) { return {std::move(name), true, false, false}; }
GrammarSymbol maybe(std::string name) { return {std::move(name), true, true, false}; }

// A phrase as the words the parser would see: lower case, apostrophes dropped, symbols split.
std::vector<std::string> phrase_words(const std::string& phrase) {
  std::vector<std::string> words;
  for (auto& token : language::tokenize(phrase))
    if (token != ",") words.push_back(token);
  return words;
}

class GrammarBuilder {
 public:
  explicit GrammarBuilder(SpeechGrammar& grammar) : grammar_(grammar) {}

  // A rule whose alternatives are plain phrases. Duplicates and empty phrases are dropped;
  // returns false (and adds nothing) when no phrase is left, so callers leave the rule out.
  bool phrases(const std::string& name, const std::vector<std::string>& list) {
    std::set<std::vector<std::string>> seen;
    auto& alternatives = grammar_.rules[name];
    for (const auto& phrase : list) {
      auto words = phrase_words(phrase);
      if (words.empty() || !seen.insert(words).second) continue;
      GrammarAlternative alternative;
      for (auto& w : words) alternative.push_back(word(w));
      alternatives.push_back(std::move(alternative));
    }
    if (alternatives.empty()) {
      grammar_.rules.erase(name);
      return false;
    }
    return true;
  }

  void alternatives(const std::string& name, std::vector<GrammarAlternative> list) {
    auto& alternatives = grammar_.rules[name];
    for (auto& alternative : list) {
      if (alternative.empty()) continue;
      if (!usable(alternative)) continue;
      alternatives.push_back(std::move(alternative));
    }
    if (alternatives.empty()) grammar_.rules.erase(name);
  }

  [[nodiscard]] bool has(const std::string& name) const { return grammar_.rules.contains(name); }

 private:
  // An alternative that needs a rule which does not exist (a world without people names, a
  // language file without a verb class) cannot be said; optional references are simply dropped.
  bool usable(GrammarAlternative& alternative) const {
    std::erase_if(alternative, [&](const GrammarSymbol& s) { return s.rule && s.optional && !has(s.name); });
    return std::all_of(alternative.begin(), alternative.end(),
                       [&](const GrammarSymbol& s) { return !s.rule || has(s.name); }) &&
           !alternative.empty();
  }

  SpeechGrammar& grammar_;
};

std::vector<std::string> list_of(const std::map<std::string, std::vector<std::string>>& lists, const std::string& key) {
  auto found = lists.find(key);
  return found == lists.end() ? std::vector<std::string>{} : found->second;
}

template <typename Entry>
std::vector<std::string> names_of(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const auto& entry : entries) {
    names.push_back(entry.name);
    names.insert(names.end(), entry.synonyms.begin(), entry.synonyms.end());
  }
  return names;
}

// The phrases of a person attribute or topic: the knowledge base's, then the language file's
// extra ones; the first `limit` of each id (0: all), as only the usual phrasings are listened for.
std::vector<std::string> attribute_phrases(const std::vector<language::AttributeEntry>& entries,
                                           const LanguageFile& language, const std::string& kind, std::size_t limit) {
  std::vector<std::string> phrases;
  auto extra = language.attribute_phrases.find(kind);
  for (const auto& entry : entries) {
    std::vector<std::string> own = entry.phrases;
    // Ids such as "raising_left_arm" are no phrase anyone says; plain ids ("waving") are.
    if (entry.id.find('_') == std::string::npos) own.insert(own.begin(), entry.id);
    if (extra != language.attribute_phrases.end()) {
      auto more = extra->second.find(entry.id);
      if (more != extra->second.end()) own.insert(own.end(), more->second.begin(), more->second.end());
    }
    std::vector<std::string> unique;
    for (auto& phrase : own)
      if (std::find(unique.begin(), unique.end(), phrase) == unique.end()) unique.push_back(phrase);
    if (limit > 0 && unique.size() > limit) unique.resize(limit);
    phrases.insert(phrases.end(), unique.begin(), unique.end());
  }
  return phrases;
}

// The first `limit` phrases (0: all) of a language-file list that are listened for (not `unheard`).
std::vector<std::string> first_heard(std::vector<std::string> list, const LanguageFile& language, std::size_t limit) {
  std::erase_if(list, [&](const std::string& phrase) {
    return std::find(language.unheard.begin(), language.unheard.end(), phrase) != language.unheard.end();
  });
  if (limit > 0 && list.size() > limit) list.resize(limit);
  return list;
}

void add_word_rules(GrammarBuilder& b, const Vocabulary& vocabulary, const LanguageFile& language, std::size_t limit) {
  b.phrases("room", names_of(vocabulary.rooms));
  b.phrases("location", names_of(vocabulary.locations));
  b.phrases("object", names_of(vocabulary.objects));
  b.phrases("name", names_of(vocabulary.people));
  std::vector<std::string> singular, plural, garments, garment_plurals;
  for (const auto& category : vocabulary.categories) {
    singular.push_back(category.singular);
    singular.insert(singular.end(), category.synonyms.begin(), category.synonyms.end());
    plural.insert(plural.end(), category.plurals.begin(), category.plurals.end());
    if (category.plurals.empty()) plural.push_back(language::english_plural(category.singular));
  }
  for (const auto& garment : vocabulary.garments) {
    garments.push_back(garment.singular);
    garments.insert(garments.end(), garment.synonyms.begin(), garment.synonyms.end());
    garment_plurals.insert(garment_plurals.end(), garment.plurals.begin(), garment.plurals.end());
    if (garment.plurals.empty()) garment_plurals.push_back(language::english_plural(garment.singular));
  }
  b.phrases("category", singular);
  b.phrases("categories", plural);
  b.phrases("garment", garments);
  b.phrases("garments", garment_plurals);
  b.phrases("color", attribute_phrases(vocabulary.colors, language, "color", limit));
  b.phrases("gesture", attribute_phrases(vocabulary.gestures, language, "gesture", limit));
  b.phrases("pose", attribute_phrases(vocabulary.poses, language, "pose", limit));
  b.phrases("topic", attribute_phrases(vocabulary.topics, language, "topic", limit));
  std::vector<std::string> attribute_words;
  for (const auto& list : {attribute_phrases(vocabulary.gestures, language, "gesture", limit),
                           attribute_phrases(vocabulary.poses, language, "pose", limit)})
    for (const auto& phrase : list)
      if (phrase_words(phrase).size() == 1) attribute_words.push_back(phrase);
  b.phrases("attribute_word", attribute_words);

  for (const auto& [verb_class, verbs] : language.verbs) b.phrases("v_" + verb_class, first_heard(verbs, language, limit));
  for (const auto& [task, verbs] : language.simple_tasks) b.phrases("t_" + task, first_heard(verbs, language, limit));
  for (const auto& [role, words] : language.prepositions) b.phrases("p_" + role, first_heard(words, language, limit));
  for (const auto& [role, words] : language.pronouns) b.phrases("r_" + role, first_heard(words, language, limit));
  for (const auto& [property, words] : language.properties) b.phrases("q_" + property, first_heard(words, language, limit));
  for (const auto& [info, words] : language.info) b.phrases("i_" + info, first_heard(words, language, limit));
  for (const auto& [kind, words] : language.answer_kinds) b.phrases("k_" + kind, first_heard(words, language, limit));
  for (const auto& key : {"article", "filler", "connective", "person_noun", "person_plural", "object_noun", "wearing",
                          "relative", "how_many"})
    b.phrases(std::string("w_") + key, first_heard(list_of(language.words, key), language, limit));
}

// One rule whose alternatives are all the rules named with a prefix ("v_" verbs, "q_" ...).
void union_rule(GrammarBuilder& b, const SpeechGrammar& grammar, const std::string& name, const std::string& prefix) {
  std::vector<GrammarAlternative> list;
  for (const auto& [rule_name, _] : grammar.rules)
    if (rule_name.starts_with(prefix)) list.push_back({rule(rule_name)});
  b.alternatives(name, std::move(list));
}

void add_phrase_rules(GrammarBuilder& b, const SpeechGrammar& g) {
  union_rule(b, g, "property", "q_");
  union_rule(b, g, "info", "i_");
  union_rule(b, g, "answer_kind", "k_");
  b.alternatives("place", {{rule("room")}, {rule("location")}});
  for (const auto& role : {"at", "from", "to", "on"})
    b.alternatives(std::string(role) + "_place", {{rule(std::string("p_") + role), maybe("w_article"), rule("place")}});
  b.alternatives("where", {{rule("at_place")}, {rule("on_place")}});
  b.alternatives("thing", {{maybe("w_article"), rule("object")},
                           {maybe("w_article"), rule("category")},
                           {maybe("w_article"), rule("w_object_noun")},
                           {rule("r_it")}});
  b.alternatives("things", {{rule("categories")}, {rule("w_object_noun")}});
  b.alternatives("clothing", {{rule("w_wearing"), maybe("w_article"), rule("color"), rule("garment")}});
  b.alternatives("clothings", {{rule("w_wearing"), rule("color"), rule("garments")}});
  b.alternatives("attribute", {{rule("gesture")}, {rule("pose")}});
  b.alternatives("trait", {{rule("attribute")}, {rule("clothing")}});
  b.alternatives("described", {{maybe("w_relative"), rule("trait")}});
  // Before the noun only one-word attributes are said ("the waving person", "a sitting man").
  b.alternatives("someone", {{maybe("w_article"), maybe("attribute_word"), rule("w_person_noun"), maybe("described")}});
  b.alternatives("people", {{maybe("w_article"), maybe("attribute_word"), rule("w_person_noun"), maybe("clothings")}});
  b.alternatives("person", {{rule("name")}, {rule("someone")}, {rule("r_person")}, {rule("r_me")}, {rule("r_self")}});
  b.alternatives("person_at", {{rule("person"), maybe("where")}});
  b.alternatives("target", {{rule("p_to"), rule("person_at")}, {rule("to_place")}});
}

// The clauses of a command, in the shapes the parser turns into frames. A command is a chain of
// clauses in which what one clause introduces is what the next refers to: a clause that finds or
// takes a thing may be followed by clauses about "it", one that finds, meets or greets a person by
// clauses about "them". Keeping the chain in the grammar (instead of any clause after any other)
// is what makes the grammar tight enough to tell one name from another.
void add_clause_rules(GrammarBuilder& b, const LanguageFile& language) {
  // Noun phrases.
  b.alternatives("obj_np", {{maybe("w_article"), rule("object")},
                            {maybe("w_article"), rule("category")},
                            {maybe("w_article"), rule("w_object_noun")}});
  b.alternatives("person_np", {{rule("name")}, {rule("someone")}});
  b.alternatives("of_person", {{rule("p_of"), rule("person_at")}, {rule("p_to"), rule("person_at")}});

  // A thing comes into the command ...
  b.alternatives("obj_intro", {{rule("v_find"), rule("obj_np"), maybe("where")},
                               {rule("v_grab"), rule("obj_np"), maybe("from_place")},
                               {rule("v_grab"), rule("obj_np"), rule("at_place")}});
  // ... and is then taken, brought or put somewhere.
  b.alternatives("take_it", {{rule("v_grab"), rule("r_it"), maybe("from_place")}});
  b.alternatives("use_it", {{rule("v_bring"), rule("r_it"), maybe("target")},
                            {rule("v_bring"), rule("r_me"), rule("r_it")},
                            {rule("v_place"), rule("r_it"), rule("on_place")}});
  b.alternatives("it_use_tail", {{rule("w_connective"), rule("use_it")}});
  b.alternatives("it_chain", {{rule("take_it"), maybe("it_use_tail")}, {rule("use_it")}});
  b.alternatives("it_tail", {{rule("w_connective"), rule("it_chain")}});

  // A person comes into the command ...
  b.alternatives("person_intro", {{rule("v_find"), rule("person_np"), maybe("where")},
                                  {rule("v_meet"), rule("person_np"), maybe("where")},
                                  {rule("v_greet"), rule("person_np"), maybe("where")}});
  // ... and is then spoken to, followed, guided or looked for again.
  b.alternatives("them", {{rule("v_talk"), maybe("r_me"), rule("topic"), maybe("target")},
                          {rule("v_answer"), maybe("w_article"), rule("answer_kind")},
                          {rule("v_follow"), rule("r_person"), maybe("to_place")},
                          {rule("v_guide"), rule("r_person"), rule("to_place")},
                          {rule("v_find"), rule("r_person"), rule("where")},
                          {rule("v_meet"), rule("r_person"), rule("where")}});
  b.alternatives("them_tail", {{rule("w_connective"), rule("them")}});

  b.alternatives("arrival", {{rule("obj_intro"), maybe("it_tail")}, {rule("person_intro"), maybe("them_tail")}});
  b.alternatives("navigate", {{rule("v_navigate"), rule("to_place")}});
  b.alternatives("arrival_tail", {{rule("w_connective"), rule("arrival")}});

  // Commands that are complete in one clause.
  b.alternatives("there_are", {{word("there"), word("are")}, {word("there"), word("is")}});
  b.alternatives("what_is", {{word("what"), word("is")}, {word("which"), word("is")}, {word("whats")}});
  b.alternatives("superlative", {{maybe("what_is"), maybe("w_article"), rule("property"), rule("w_object_noun"), rule("where")},
                                 {maybe("what_is"), maybe("w_article"), rule("property"), rule("category"), rule("where")}});
  b.alternatives("count_body", {{rule("w_how_many"), rule("things"), maybe("there_are"), rule("where")},
                                {rule("w_how_many"), rule("people"), maybe("w_relative"), rule("where"), maybe("w_relative"),
                                 maybe("clothings")},
                                {rule("w_how_many"), rule("people"), maybe("w_relative"), rule("attribute"), maybe("where")}});
  std::vector<GrammarAlternative> single{
      {rule("v_bring"), rule("r_me"), rule("obj_np"), maybe("from_place")},
      {rule("v_bring"), rule("obj_np"), maybe("from_place"), maybe("target")},
      {rule("v_want"), rule("obj_np"), maybe("from_place")},
      {rule("v_place"), rule("obj_np"), rule("on_place")},
      {rule("v_follow"), rule("person_np"), maybe("where"), maybe("from_place"), maybe("to_place")},
      {rule("v_guide"), rule("person_np"), maybe("where"), maybe("from_place"), maybe("to_place")},
      {rule("v_talk"), maybe("r_me"), rule("topic"), maybe("target")},
      {rule("v_talk"), maybe("r_me"), maybe("w_article"), rule("info"), rule("p_of"), rule("person_at"), maybe("target")},
      {rule("v_talk"), rule("r_me"), rule("superlative")},
      {rule("v_talk"), rule("r_me"), rule("count_body")},
      {rule("v_count"), rule("things"), rule("where")},
      {rule("v_count"), rule("people"), rule("where"), maybe("clothings")},
      {rule("v_answer"), maybe("w_article"), rule("answer_kind"), maybe("of_person")},
      {rule("v_stop")},
      {rule("v_continue")}};
  for (const auto& [task, _] : language.simple_tasks) {
    single.push_back({rule("t_" + task), rule("person_np")});
    single.push_back({rule("t_" + task), rule("obj_np")});
  }
  b.alternatives("single", std::move(single));
  b.alternatives("sentence", {{rule("navigate"), maybe("arrival_tail")}, {rule("arrival")}, {rule("single")}});
}

// The usual phrase of an attribute or topic: the language file's first one, else its plain id,
// else the knowledge base's first phrase ("raising their left arm", "the time", "blue").
std::string usual_phrase(const language::AttributeEntry& entry, const LanguageFile& language, const std::string& kind) {
  if (auto extra = language.attribute_phrases.find(kind); extra != language.attribute_phrases.end())
    if (auto more = extra->second.find(entry.id); more != extra->second.end() && !more->second.empty())
      return more->second.front();
  if (entry.id.find('_') == std::string::npos) return entry.id;
  return entry.phrases.empty() ? std::string{} : entry.phrases.front();
}

std::vector<std::string> first_of_each(const std::map<std::string, std::vector<std::string>>& lists) {
  std::vector<std::string> firsts;
  for (const auto& [_, phrases] : lists)
    if (!phrases.empty()) firsts.push_back(phrases.front());
  return firsts;
}

// The lists a spoken shape may name, in their usual form: canonical names without synonyms and
// one phrase per attribute, so that the shapes stay as tight as the commands people are given.
const std::set<std::string>& usual_list_names() {
  static const std::set<std::string> names{"room",   "location",      "placement",      "object",    "category",
                                           "categories", "name",    "color",          "garment",   "garments",
                                           "topic",  "property",      "info",           "answer_kind", "gesture_word",
                                           "gesture_phrase", "pose_word", "pose_phrase"};
  return names;
}

void add_usual_rules(GrammarBuilder& b, const Vocabulary& vocabulary, const LanguageFile& language) {
  std::vector<std::string> rooms, locations, placements, objects, names, singular, plural, garments, garment_plurals;
  for (const auto& room : vocabulary.rooms) rooms.push_back(room.name);
  for (const auto& location : vocabulary.locations) {
    locations.push_back(location.name);
    if (location.placeable) placements.push_back(location.name);
  }
  for (const auto& object : vocabulary.objects) objects.push_back(object.name);
  for (const auto& person : vocabulary.people) names.push_back(person.name);
  for (const auto& category : vocabulary.categories) {
    // Arena files name a category by its plural as often as by its singular ("a linens").
    auto usual_plural = category.plurals.empty() ? language::english_plural(category.singular) : category.plurals.front();
    singular.push_back(category.singular);
    singular.push_back(usual_plural);
    plural.push_back(usual_plural);
  }
  for (const auto& garment : vocabulary.garments) {
    garments.push_back(garment.singular);
    garment_plurals.push_back(garment.plurals.empty() ? language::english_plural(garment.singular) : garment.plurals.front());
  }
  b.phrases("u_room", rooms);
  b.phrases("u_location", locations);
  b.phrases("u_placement", placements);
  b.phrases("u_object", objects);
  b.phrases("u_name", names);
  b.phrases("u_category", singular);
  b.phrases("u_categories", plural);
  b.phrases("u_garment", garments);
  b.phrases("u_garments", garment_plurals);
  auto usual = [&](const std::vector<language::AttributeEntry>& entries, const std::string& kind) {
    std::vector<std::string> words, phrases;
    for (const auto& entry : entries) {
      auto phrase = usual_phrase(entry, language, kind);
      (phrase_words(phrase).size() == 1 ? words : phrases).push_back(phrase);
    }
    return std::pair{words, phrases};
  };
  std::vector<std::string> colors, topics;
  for (const auto& color : vocabulary.colors) colors.push_back(usual_phrase(color, language, "color"));
  for (const auto& topic : vocabulary.topics) topics.push_back(usual_phrase(topic, language, "topic"));
  b.phrases("u_color", colors);
  b.phrases("u_topic", topics);
  auto [gesture_words, gesture_phrases] = usual(vocabulary.gestures, "gesture");
  auto [pose_words, pose_phrases] = usual(vocabulary.poses, "pose");
  b.phrases("u_gesture_word", gesture_words);
  b.phrases("u_gesture_phrase", gesture_phrases);
  b.phrases("u_pose_word", pose_words);
  b.phrases("u_pose_phrase", pose_phrases);
  b.phrases("u_property", first_of_each(language.properties));
  b.phrases("u_info", first_of_each(language.info));
  b.phrases("u_answer_kind", first_of_each(language.answer_kinds));
}

// Removes alternatives that need a rule which is not there, and rules left with nothing to say,
// until nothing changes (removing one rule can empty the rules that need it).
void prune(SpeechGrammar& grammar) {
  auto& rules = grammar.rules;
  for (bool changed = true; changed;) {
    changed = false;
    for (auto it = rules.begin(); it != rules.end();) {
      if (it->second.empty()) {
        it = rules.erase(it);
        changed = true;
      } else {
        ++it;
      }
    }
    for (auto& [_, alternatives] : rules) {
      for (auto& alternative : alternatives)
        changed |= std::erase_if(alternative, [&](const GrammarSymbol& s) {
                      return s.rule && s.optional && !rules.contains(s.name);
                    }) > 0;
      changed |= std::erase_if(alternatives, [&](const GrammarAlternative& alternative) {
                   return alternative.empty() || std::any_of(alternative.begin(), alternative.end(), [&](const GrammarSymbol& s) {
                            return s.rule && !rules.contains(s.name);
                          });
                 }) > 0;
    }
  }
}

// Reads the language file's spoken shapes into rules named "s_<name>"; an optional part of
// several words or references becomes a rule of its own ("s_<name>_<n>").
class ShapeReader {
 public:
  ShapeReader(SpeechGrammar& grammar, const LanguageFile& language) : grammar_(grammar), language_(language) {}

  void read_all() {
    for (const auto& [name, shapes] : language_.spoken) {
      rule_ = name;
      for (const auto& shape : shapes) {
        text_ = &shape;
        at_ = 0;
        auto alternative = sequence();
        if (!alternative.empty()) grammar_.rules["s_" + name].push_back(std::move(alternative));
      }
    }
  }

 private:
  GrammarAlternative sequence() {
    GrammarAlternative symbols;
    const std::string& text = *text_;
    while (at_ < text.size() && text[at_] != ']') {
      char c = text[at_];
      if (c == ' ') {
        ++at_;
      } else if (c == '[') {
        ++at_;
        auto inner = sequence();
        ++at_;  // the ']' (the loader checked that it is there)
        if (inner.size() == 1) {
          inner.front().optional = true;
          symbols.push_back(inner.front());
        } else if (!inner.empty()) {
          auto name = "s_" + rule_ + "_" + std::to_string(++optional_parts_);
          grammar_.rules[name].push_back(std::move(inner));
          symbols.push_back(maybe(name));
        }
      } else if (c == '{') {
        auto end = text.find('}', at_);
        symbols.push_back(rule(resolve(text.substr(at_ + 1, end - at_ - 1))));
        at_ = end + 1;
      } else {
        auto end = text.find_first_of(" []{", at_);
        if (end == std::string::npos) end = text.size();
        symbols.push_back(word(text.substr(at_, end - at_)));
        at_ = end;
      }
    }
    return symbols;
  }

  // A spoken rule of the language file, else a usual list, else a list of the language file.
  std::string resolve(const std::string& name) const {
    if (language_.spoken.contains(name)) return "s_" + name;
    if (usual_list_names().contains(name)) return "u_" + name;
    static const std::array<const char*, 8> list_prefixes{"v_", "p_", "r_", "w_", "q_", "i_", "k_", "t_"};
    for (const char* prefix : list_prefixes)
      if (name.starts_with(prefix)) return name;
    throw GrammarError("the language file's spoken." + rule_ + " names {" + name +
                       "}, which is no spoken rule, usual list or word list (docs/voice.md lists them)");
  }

  SpeechGrammar& grammar_;
  const LanguageFile& language_;
  std::string rule_;
  const std::string* text_ = nullptr;
  std::size_t at_ = 0;
  int optional_parts_ = 0;
};

}  // namespace

SpeechGrammar make_speech_grammar(const Vocabulary& vocabulary, const LanguageFile& language, const GrammarOptions& options) {
  SpeechGrammar grammar;
  GrammarBuilder b(grammar);
  add_word_rules(b, vocabulary, language, options.phrases_per_list);
  add_phrase_rules(b, grammar);
  add_clause_rules(b, language);
  b.alternatives("command", {{maybe("w_filler"), rule("sentence"), maybe("w_filler")}});
  if (options.shapes && !language.spoken.empty()) {
    add_usual_rules(b, vocabulary, language);
    ShapeReader(grammar, language).read_all();
    prune(grammar);
    if (grammar.rules.contains("s_command")) grammar.shaped_rule = "s_command";
  }
  grammar.key = stable_hash(grammar.to_jsgf() + (grammar.shaped_rule.empty() ? "" : grammar.to_jsgf(grammar.shaped_rule)));
  return grammar;
}

namespace {

// The rules a top rule needs, itself included.
std::set<std::string> reachable_rules(const SpeechGrammar& grammar, const std::string& top) {
  std::set<std::string> seen;
  std::vector<std::string> open{top};
  while (!open.empty()) {
    auto name = open.back();
    open.pop_back();
    auto found = grammar.rules.find(name);
    if (found == grammar.rules.end() || !seen.insert(name).second) continue;
    for (const auto& alternative : found->second)
      for (const auto& symbol : alternative)
        if (symbol.rule) open.push_back(symbol.name);
  }
  return seen;
}

}  // namespace

std::string SpeechGrammar::to_jsgf(const std::string& top) const {
  const std::string& public_rule = top.empty() ? top_rule : top;
  auto needed = reachable_rules(*this, public_rule);
  std::ostringstream out;
  out << "#JSGF V1.0;\ngrammar errand;\n";
  auto symbol_text = [](const GrammarSymbol& s) {
    std::string text = s.rule ? "<" + s.name + ">" : s.name;
    if (s.repeat) return text + "*";
    return s.optional ? "[" + text + "]" : text;
  };
  for (const auto& [name, alternatives] : rules) {
    if (!needed.contains(name)) continue;
    out << (name == public_rule ? "public <" : "<") << name << "> = ";
    for (std::size_t a = 0; a < alternatives.size(); ++a) {
      if (a > 0) out << " | ";
      if (alternatives.size() > 1) out << '(';
      for (std::size_t s = 0; s < alternatives[a].size(); ++s) out << (s > 0 ? " " : "") << symbol_text(alternatives[a][s]);
      if (alternatives.size() > 1) out << ')';
    }
    out << ";\n";
  }
  return out.str();
}

std::vector<std::string> SpeechGrammar::words() const {
  std::set<std::string> words;
  for (const auto& [_, alternatives] : rules)
    for (const auto& alternative : alternatives)
      for (const auto& symbol : alternative)
        if (!symbol.rule) words.insert(symbol.name);
  return {words.begin(), words.end()};
}

std::vector<std::string> SpeechGrammar::sample(std::size_t count, std::uint64_t seed) const {
  Random random(seed);  // the same sentences on every machine
  auto next = [&random](std::uint64_t bound) { return random.below(bound); };
  std::vector<std::string> sentences;
  std::function<void(const std::string&, int, std::string&)> expand = [&](const std::string& name, int depth,
                                                                          std::string& out) {
    auto found = rules.find(name);
    if (found == rules.end() || depth > 24) return;
    const auto& alternative = found->second[next(found->second.size())];
    for (const auto& symbol : alternative) {
      int times = 1;
      if (symbol.repeat) times = static_cast<int>(next(4));
      else if (symbol.optional) times = static_cast<int>(next(2));
      for (int t = 0; t < times; ++t) {
        if (symbol.rule) {
          expand(symbol.name, depth + 1, out);
        } else {
          if (!out.empty()) out += ' ';
          out += symbol.name;
        }
      }
    }
  };
  for (std::size_t i = 0; i < count; ++i) {
    std::string sentence;
    expand(top_rule, 0, sentence);
    if (!sentence.empty()) sentences.push_back(std::move(sentence));
  }
  return sentences;
}

SpeechGrammar SpeechGrammar::without_words(const std::set<std::string>& words) const {
  SpeechGrammar kept = *this;
  if (words.empty()) return kept;
  for (auto& [_, alternatives] : kept.rules)
    std::erase_if(alternatives, [&](const GrammarAlternative& alternative) {
      return std::any_of(alternative.begin(), alternative.end(),
                         [&](const GrammarSymbol& s) { return !s.rule && words.contains(s.name); });
    });
  prune(kept);
  if (!kept.shaped_rule.empty() && !kept.rules.contains(kept.shaped_rule)) kept.shaped_rule.clear();
  return kept;
}

bool SpeechGrammar::accepts(const std::vector<std::string>& words, const std::string& top) const {
  // Where each rule can end when it starts at a position, memoised; a rule met again while it is
  // being matched at the same position (no grammar errand makes does this) matches nothing there.
  std::map<std::pair<std::string, std::size_t>, std::set<std::size_t>> memo;
  std::set<std::pair<std::string, std::size_t>> active;
  std::function<std::set<std::size_t>(const std::string&, std::size_t)> ends = [&](const std::string& name,
                                                                                   std::size_t from) {
    auto key = std::pair{name, from};
    if (auto found = memo.find(key); found != memo.end()) return found->second;
    auto rule_found = rules.find(name);
    if (rule_found == rules.end() || !active.insert(key).second) return std::set<std::size_t>{};
    std::set<std::size_t> result;
    for (const auto& alternative : rule_found->second) {
      std::set<std::size_t> at{from};
      for (const auto& symbol : alternative) {
        auto step = [&](const std::set<std::size_t>& starts) {
          std::set<std::size_t> next;
          for (auto position : starts) {
            if (symbol.rule) {
              auto more = ends(symbol.name, position);
              next.insert(more.begin(), more.end());
            } else if (position < words.size() && words[position] == symbol.name) {
              next.insert(position + 1);
            }
          }
          return next;
        };
        auto next = step(at);
        if (symbol.repeat)
          for (auto frontier = next; !frontier.empty();) {
            auto further = step(frontier);
            frontier.clear();
            for (auto position : further)
              if (next.insert(position).second) frontier.insert(position);
          }
        if (symbol.optional || symbol.repeat) next.insert(at.begin(), at.end());
        at = std::move(next);
        if (at.empty()) break;
      }
      result.insert(at.begin(), at.end());
    }
    active.erase(key);
    memo[key] = result;
    return result;
  };
  return ends(top.empty() ? top_rule : top, 0).contains(words.size());
}

std::string make_arpa_model(const std::vector<std::string>& sentences) {
  // Counts of 1-, 2- and 3-grams, keys as words joined by single spaces.
  std::array<std::map<std::string, double>, 3> counts;
  for (const auto& sentence : sentences) {
    std::vector<std::string> words{"<s>"};
    std::istringstream in(sentence);
    for (std::string w; in >> w;) words.push_back(w);
    words.push_back("</s>");
    for (std::size_t i = 0; i < words.size(); ++i) {
      std::string key;
      for (std::size_t n = 0; n < 3 && i + n < words.size(); ++n) {
        key += (n > 0 ? " " : "") + words[i + n];
        counts[n][key] += 1.0;
      }
    }
  }
  counts[0].erase("<s>");  // <s> is a context only; it gets a unigram entry with no probability mass below
  constexpr double discount = 0.5;
  auto context_of = [](const std::string& key) { return key.substr(0, key.rfind(' ')); };
  auto last_of = [](const std::string& key) { return key.substr(key.find(' ') + 1); };
  // Per context: its total count and how many distinct continuations it has (for the back-off mass).
  std::array<std::unordered_map<std::string, std::pair<double, double>>, 3> contexts;
  for (std::size_t n = 1; n < 3; ++n)
    for (const auto& [key, count] : counts[n]) {
      auto& c = contexts[n][context_of(key)];
      c.first += count;
      c.second += 1.0;
    }
  double total = 0;
  for (const auto& [_, count] : counts[0]) total += count;
  std::array<std::map<std::string, double>, 3> log_prob;
  for (const auto& [key, count] : counts[0]) log_prob[0][key] = std::log10(count / total);
  for (std::size_t n = 1; n < 3; ++n)
    for (const auto& [key, count] : counts[n]) {
      const auto& c = contexts[n][context_of(key)];
      log_prob[n][key] = std::log10((count - discount) / c.first);
    }
  // Back-off weight of a context: the discounted mass spread over the lower order's
  // probabilities of the words never seen after it.
  auto backoff = [&](std::size_t n, const std::string& context) -> double {
    auto found = contexts[n + 1].find(context);
    if (found == contexts[n + 1].end()) return 0.0;
    double left = discount * found->second.second / found->second.first;
    double seen_lower = 0;
    for (auto it = counts[n + 1].lower_bound(context + " "); it != counts[n + 1].end() && it->first.starts_with(context + " ");
         ++it) {
      std::string lower = n == 0 ? last_of(it->first) : last_of(it->first);
      if (n == 1) lower = it->first.substr(it->first.find(' ') + 1);
      auto p = log_prob[n].find(lower);
      if (p != log_prob[n].end()) seen_lower += std::pow(10.0, p->second);
    }
    double rest = std::max(1e-9, 1.0 - seen_lower);
    return std::log10(left / rest);
  };
  std::ostringstream out;
  out << "\\data\\\n";
  out << "ngram 1=" << counts[0].size() + 1 << "\n";
  out << "ngram 2=" << counts[1].size() << "\n";
  out << "ngram 3=" << counts[2].size() << "\n\n\\1-grams:\n";
  char buffer[64];
  auto number = [&](double value) {
    std::snprintf(buffer, sizeof buffer, "%.4f", value);
    return std::string(buffer);
  };
  out << "-99.0000 <s> " << number(backoff(0, "<s>")) << "\n";
  for (const auto& [key, p] : log_prob[0]) out << number(p) << ' ' << key << ' ' << number(backoff(0, key)) << '\n';
  out << "\n\\2-grams:\n";
  for (const auto& [key, p] : log_prob[1]) out << number(p) << ' ' << key << ' ' << number(backoff(1, key)) << '\n';
  out << "\n\\3-grams:\n";
  for (const auto& [key, p] : log_prob[2]) out << number(p) << ' ' << key << '\n';
  out << "\n\\end\\\n";
  return out.str();
}

std::string stable_hash(const std::string& text) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(errand::stable_hash(text)));
  return buffer;
}

}  // namespace errand::voice
