#include "errand/language/language_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>

#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/text.hpp"
#include "errand/common/yaml_location.hpp"

namespace errand::language {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, const YAML::Node& node, const std::string& why) {
  throw LoadError(yaml_location(file.string(), node), why);
}

std::vector<std::string> phrases(const std::filesystem::path& file, const YAML::Node& node, const std::string& what) {
  std::vector<std::string> out;
  if (node.IsScalar()) {
    auto phrase = normalize_name(node.Scalar());
    if (!phrase.empty()) out.push_back(phrase);
    return out;
  }
  if (!node.IsSequence()) fail(file, node, what + " must be a list of phrases");
  for (const auto& item : node) {
    if (!item.IsScalar()) fail(file, item, what + " must be a list of phrases");
    auto phrase = normalize_name(item.Scalar());
    if (!phrase.empty()) out.push_back(phrase);
  }
  return out;
}

std::map<std::string, std::vector<std::string>> phrase_map(const std::filesystem::path& file, const YAML::Node& node,
                                                           const std::string& what, const std::vector<std::string>& keys) {
  std::map<std::string, std::vector<std::string>> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  if (!node.IsMap()) fail(file, node, what + " must be a map");
  for (const auto& item : node) {
    const auto& key = item.first.Scalar();
    if (!keys.empty() && std::find(keys.begin(), keys.end(), key) == keys.end())
      fail(file, item.first, "unknown key '" + key + "' in " + what);
    auto& list = out[key];
    auto more = phrases(file, item.second, what + "." + key);
    list.insert(list.end(), more.begin(), more.end());
  }
  return out;
}

// A map whose keys are whole numbers of at least `low` (or "all" when allowed).
std::map<std::string, std::vector<std::string>> number_map(const std::filesystem::path& file, const YAML::Node& node,
                                                           const std::string& what, long low, bool all_allowed) {
  auto out = phrase_map(file, node, what, {});
  for (const auto& item : node) {
    const auto& key = item.first.Scalar();
    if (all_allowed && key == "all") continue;
    bool digits = !key.empty() && key.size() <= 6 &&
                  std::all_of(key.begin(), key.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
    if (!digits || std::stol(key) < low)
      fail(file, item.first,
           "key '" + key + "' in " + what + " must be a whole number" + (low > 0 ? " >= " + std::to_string(low) : "") +
               (all_allowed ? " or 'all'" : ""));
  }
  return out;
}

// A character of a spoken rule's name: lower case, digits and _.
bool is_rule_name_char(char c) {
  return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
}

// A spoken shape: lower-case words, {rule} references and [optional parts], which may nest.
// Returns what is wrong with it, or nothing.
std::string shape_error(const std::string& shape) {
  int depth = 0;
  bool in_reference = false, reference_empty = true, nothing_said = true;
  for (char c : shape) {
    if (in_reference) {
      if (c == '}') {
        if (reference_empty) return "an empty {} reference";
        in_reference = false;
      } else if (is_rule_name_char(c)) {
        reference_empty = false;
      } else {
        return std::string("'") + c + "' in a {rule} reference (rule names are lower case, digits and _)";
      }
    } else if (c == '{') {
      in_reference = true;
      reference_empty = true;
      nothing_said = false;
    } else if (c == '[') {
      ++depth;
    } else if (c == ']') {
      if (--depth < 0) return "a ']' without its '['";
    } else if (std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c))) {
      nothing_said = false;
    } else if (c != ' ') {
      return std::string("'") + c + "' (shapes are lower-case words, {rule} and [optional])";
    }
  }
  if (in_reference) return "a '{' without its '}'";
  if (depth != 0) return "a '[' without its ']'";
  if (nothing_said) return "nothing to say";
  return {};
}

std::map<std::string, std::vector<std::string>> spoken_shapes(const std::filesystem::path& file, const YAML::Node& node) {
  std::map<std::string, std::vector<std::string>> out;
  if (!node.IsMap()) fail(file, node, "spoken must be a map of rule name to shapes");
  for (const auto& rule : node) {
    const auto& name = rule.first.Scalar();
    if (name.empty() || !std::all_of(name.begin(), name.end(), is_rule_name_char))
      fail(file, rule.first, "spoken rule name '" + name + "' must be lower case, digits and _");
    if (!rule.second.IsSequence()) fail(file, rule.second, "spoken." + name + " must be a list of shapes");
    for (const auto& shape : rule.second) {
      if (!shape.IsScalar()) fail(file, shape, "spoken." + name + " must be a list of shapes");
      if (auto why = shape_error(shape.Scalar()); !why.empty()) fail(file, shape, "spoken." + name + ": " + why);
      out[name].push_back(shape.Scalar());
    }
  }
  if (!out.empty() && !out.contains("command")) fail(file, node, "spoken has no 'command' rule, the shape of a whole command");
  return out;
}

bool in_a_list(const LanguageFile& language, const std::string& phrase) {
  for (const auto* lists : {&language.verbs, &language.simple_tasks, &language.place_tasks, &language.prepositions,
                            &language.pronouns, &language.words, &language.properties, &language.info, &language.answer_kinds})
    for (const auto& [_, list] : *lists)
      if (std::find(list.begin(), list.end(), phrase) != list.end()) return true;
  return false;
}

}  // namespace

LanguageFile load_language_file(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw LoadError({file.string(), 0, 0}, "cannot read the language file");
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_location(file.string(), error.mark),
                    error.msg);
  }
  if (!root.IsMap()) fail(file, root, "a language file must be a map");
  LanguageFile language;
  static const std::vector<std::string> verb_classes = verb_class_names();
  static const std::vector<std::string> roles{"to", "from", "on", "at", "of", "with", "for"};
  static const std::vector<std::string> pronouns{"it", "person", "me", "here", "there", "self"};
  static const std::vector<std::string> word_roles{"article", "filler", "connective", "person_noun", "person_plural", "object_noun",
                                                   "wearing", "relative", "how_many", "condition", "negation", "otherwise",
                                                   "number", "known_words", "correction", "except", "first",
                                                   "before", "after", "arrival", "arrival_me"};
  static const std::vector<std::string> infos{"name", "pose", "gesture"};
  static const std::vector<std::string> kinds{"question", "quiz"};
  YAML::Node unheard_node;
  for (const auto& item : root) {
    const auto& key = item.first.Scalar();
    const auto& node = item.second;
    if (key == "verbs") language.verbs = phrase_map(file, node, key, verb_classes);
    else if (key == "simple_tasks") language.simple_tasks = phrase_map(file, node, key, {});
    else if (key == "place_tasks") language.place_tasks = phrase_map(file, node, key, {});
    else if (key == "prepositions") language.prepositions = phrase_map(file, node, key, roles);
    else if (key == "pronouns") language.pronouns = phrase_map(file, node, key, pronouns);
    else if (key == "words") language.words = phrase_map(file, node, key, word_roles);
    else if (key == "properties") language.properties = phrase_map(file, node, key, {});
    else if (key == "info") language.info = phrase_map(file, node, key, infos);
    else if (key == "answer_kinds") language.answer_kinds = phrase_map(file, node, key, kinds);
    else if (key == "quantities") language.quantities = number_map(file, node, key, 2, true);
    else if (key == "numbers") language.numbers = number_map(file, node, key, 0, false);
    else if (key == "durations") language.durations = phrase_map(file, node, key, {"second", "minute", "hour", "half"});
    else if (key == "asking") language.asking = phrase_map(file, node, key, {"location", "contents", "presence"});
    else if (key == "attribute_phrases") {
      if (!node.IsMap()) fail(file, node, "attribute_phrases must be a map");
      for (const auto& kind : node) {
        const auto& name = kind.first.Scalar();
        if (name != "gesture" && name != "pose" && name != "topic" && name != "color")
          fail(file, kind.first, "unknown attribute kind '" + name + "'");
        language.attribute_phrases[name] = phrase_map(file, kind.second, "attribute_phrases." + name, {});
      }
    } else if (key == "questions") {
      if (!node.IsMap()) fail(file, node, "questions must be a map");
      for (const auto& question : node) {
        if (!question.second.IsScalar()) fail(file, question.second, "a question must be a text");
        language.questions[question.first.Scalar()] = question.second.Scalar();
      }
    } else if (key == "spoken") {
      language.spoken = spoken_shapes(file, node);
    } else if (key == "unheard") {
      language.unheard = phrases(file, node, key);
      unheard_node = node;
    } else {
      fail(file, item.first, "unknown section '" + key + "'");
    }
  }
  // An unheard phrase no list has would silently leave everything listened for (a typo).
  for (const auto& phrase : language.unheard)
    if (!in_a_list(language, phrase)) fail(file, unheard_node, "unheard phrase '" + phrase + "' is in no list of this file");
  return language;
}

std::filesystem::path default_language_file() { return data_dir() / "language" / "en.yaml"; }

}  // namespace errand::language
