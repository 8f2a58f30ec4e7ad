// errand's command generator: the language file's spoken shapes, filled with a world's names, and
// the frames each shape means (data/language/en-frames.yaml).
#include "errand/language/generator.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <stdexcept>

#include "errand/common/data_dir.hpp"
#include "errand/common/error.hpp"
#include "errand/common/random.hpp"
#include "errand/common/yaml_location.hpp"
#include "errand/language/lexicon.hpp"

namespace errand::language {

using Json = nlohmann::ordered_json;

namespace {

// ---------------------------------------------------------------------------------------------
// The frames file

[[noreturn]] void fail(const std::filesystem::path& file, const YAML::Node& node, const std::string& why) {
  throw LoadError(yaml_location(file.string(), node), why);
}

// A template as JSON: maps, lists and strings (numbers and booleans stay text, as YAML wrote them).
Json to_template(const std::filesystem::path& file, const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return nullptr;
  if (node.IsSequence()) {
    Json list = Json::array();
    for (const auto& item : node) list.push_back(to_template(file, item));
    return list;
  }
  if (node.IsMap()) {
    Json object = Json::object();
    for (const auto& item : node) {
      if (!item.first.IsScalar()) fail(file, item.first, "a template's keys must be words");
      object[item.first.Scalar()] = to_template(file, item.second);
    }
    return object;
  }
  fail(file, node, "not a template");
}

ShapeMeaning read_meaning(const std::filesystem::path& file, const std::string& where,
                          const YAML::Node& node) {
  if (!node.IsMap()) fail(file, node, where + " must be a map with frames or value");
  ShapeMeaning meaning;
  meaning.line = yaml_location(file.string(), node).line;
  for (const auto& item : node) {
    const auto& key = item.first.Scalar();
    if (key == "type") {
      if (!item.second.IsScalar() || item.second.Scalar().empty())
        fail(file, item.second, where + ".type must be a name");
      meaning.type = item.second.Scalar();
    } else if (key == "let") {
      if (!item.second.IsMap()) fail(file, item.second, where + ".let must be a map of name to template");
      meaning.let = to_template(file, item.second);
    } else if (key == "frames") {
      if (!item.second.IsSequence())
        fail(file, item.second, where + ".frames must be a list of frame templates");
      meaning.frames = to_template(file, item.second);
    } else if (key == "value") {
      meaning.value = to_template(file, item.second);
    } else {
      fail(file, item.first, "unknown key '" + key + "' in " + where + " (type, let, frames or value)");
    }
  }
  if (!meaning.frames.is_null() && !meaning.value.is_null())
    fail(file, node, where + " has both frames and a value");
  if (meaning.frames.is_null() && meaning.value.is_null())
    fail(file, node, where + " has neither frames nor a value");
  return meaning;
}

// ---------------------------------------------------------------------------------------------
// Shapes: words, {references} and [optional parts]

struct Item {
  enum class Kind { word, reference, optional } kind = Kind::word;
  std::string text;     // the word or the referenced rule
  std::string binding;  // reference: its name in templates ("location", "location.2")
  std::vector<Item> inner;
};

// The loader checked the brackets and names (language_file.cpp), so this reads a valid shape.
std::vector<Item> read_shape(const std::string& shape, std::size_t& at) {
  std::vector<Item> items;
  while (at < shape.size() && shape[at] != ']') {
    char c = shape[at];
    if (c == ' ') {
      ++at;
    } else if (c == '[') {
      ++at;
      Item optional{Item::Kind::optional, "", "", read_shape(shape, at)};
      ++at;
      items.push_back(std::move(optional));
    } else if (c == '{') {
      auto end = shape.find('}', at);
      items.push_back({Item::Kind::reference, shape.substr(at + 1, end - at - 1), "", {}});
      at = end + 1;
    } else {
      auto end = shape.find_first_of(" []{", at);
      if (end == std::string::npos) end = shape.size();
      items.push_back({Item::Kind::word, shape.substr(at, end - at), "", {}});
      at = end;
    }
  }
  return items;
}

void name_bindings(std::vector<Item>& items, std::map<std::string, int>& seen) {
  for (auto& item : items) {
    if (item.kind == Item::Kind::reference) {
      int n = ++seen[item.text];
      item.binding = n == 1 ? item.text : item.text + "." + std::to_string(n);
    } else if (item.kind == Item::Kind::optional) {
      name_bindings(item.inner, seen);
    }
  }
}

void collect_bindings(const std::vector<Item>& items, std::vector<std::string>& out) {
  for (const auto& item : items) {
    if (item.kind == Item::Kind::reference) out.push_back(item.binding);
    if (item.kind == Item::Kind::optional) collect_bindings(item.inner, out);
  }
}

// The names a template refers to ("{thing}" -> "thing").
void template_names(const Json& node, std::vector<std::string>& out) {
  if (node.is_string()) {
    const auto& s = node.get_ref<const std::string&>();
    if (s.size() > 2 && s.front() == '{' && s.back() == '}') out.push_back(s.substr(1, s.size() - 2));
  } else if (node.is_array() || node.is_object()) {
    for (const auto& child : node) template_names(child, out);
  }
}

// ---------------------------------------------------------------------------------------------
// The lists a shape may name, in their usual form (as the speech grammar listens for them).

struct Leaf {
  std::string text;
  Json value;  // null for words that stand for nothing (verbs, prepositions)
};

std::size_t word_count(const std::string& phrase) {
  std::size_t n = 0;
  for (const auto& token : tokenize(phrase))
    if (token != ",") ++n;
  return n;
}

// The usual phrase of an attribute or topic: the language file's first one, else its plain id,
// else the knowledge base's first phrase ("raising their left arm", "the time", "blue").
std::string usual_phrase(const AttributeEntry& entry, const LanguageFile& language, const std::string& kind) {
  if (auto extra = language.attribute_phrases.find(kind); extra != language.attribute_phrases.end())
    if (auto more = extra->second.find(entry.id); more != extra->second.end() && !more->second.empty())
      return more->second.front();
  if (entry.id.find('_') == std::string::npos) return entry.id;
  return entry.phrases.empty() ? std::string{} : entry.phrases.front();
}

std::string usual_plural(const CountableEntry& entry) {
  return entry.plurals.empty() ? english_plural(entry.singular) : entry.plurals.front();
}

std::map<std::string, std::vector<Leaf>> usual_lists(const Vocabulary& vocabulary,
                                                     const LanguageFile& language, std::size_t per_list) {
  std::map<std::string, std::vector<Leaf>> lists;
  auto add = [&](const std::string& list, const std::string& text, Json value) {
    if (!text.empty()) lists[list].push_back({text, std::move(value)});
  };
  for (const auto& room : vocabulary.rooms) add("room", room.name, room.name);
  for (const auto& location : vocabulary.locations) {
    add("location", location.name, location.name);
    if (location.placeable) add("placement", location.name, location.name);
  }
  for (const auto& object : vocabulary.objects) add("object", object.name, object.name);
  for (const auto& person : vocabulary.people) add("name", person.name, person.name);
  for (const auto& category : vocabulary.categories) {
    add("category", category.singular, category.singular);
    add("categories", usual_plural(category), category.singular);
  }
  for (const auto& garment : vocabulary.garments) {
    add("garment", garment.singular, garment.singular);
    add("garments", usual_plural(garment), garment.singular);
  }
  for (const auto& color : vocabulary.colors) add("color", usual_phrase(color, language, "color"), color.id);
  for (const auto& topic : vocabulary.topics) add("topic", usual_phrase(topic, language, "topic"), topic.id);
  auto attributes = [&](const std::vector<AttributeEntry>& entries, const std::string& kind) {
    for (const auto& entry : entries) {
      auto phrase = usual_phrase(entry, language, kind);
      add(kind + (word_count(phrase) == 1 ? "_word" : "_phrase"), phrase, entry.id);
    }
  };
  attributes(vocabulary.gestures, "gesture");
  attributes(vocabulary.poses, "pose");
  auto keyed = [&](const std::string& list, const std::map<std::string, std::vector<std::string>>& phrases) {
    for (const auto& [key, words] : phrases)
      if (!words.empty()) add(list, words.front(), key);
  };
  keyed("property", language.properties);
  keyed("info", language.info);
  keyed("answer_kind", language.answer_kinds);
  auto words = [&](const std::string& prefix,
                   const std::map<std::string, std::vector<std::string>>& lists_by_key) {
    for (const auto& [key, phrases] : lists_by_key)
      for (std::size_t i = 0; i < phrases.size() && (per_list == 0 || i < per_list); ++i)
        add(prefix + key, phrases[i], nullptr);
  };
  words("v_", language.verbs);
  words("p_", language.prepositions);
  words("r_", language.pronouns);
  words("w_", language.words);
  return lists;
}

bool starts_with_vowel(const std::string& text) {
  return !text.empty() && std::string_view("aeiouAEIOU").find(text.front()) != std::string_view::npos;
}

}  // namespace

ShapeMeanings load_shape_meanings(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw LoadError({file.string(), 0, 0}, "cannot read the file");
  } catch (const YAML::Exception& e) {
    throw LoadError(yaml_location(file.string(), e.mark),
                    e.msg);
  }
  if (!root.IsMap()) fail(file, root, "a frames file is a map of spoken rule to its shapes' meanings");
  ShapeMeanings meanings;
  meanings.file = file;
  for (const auto& rule : root) {
    const auto& name = rule.first.Scalar();
    if (!rule.second.IsMap()) fail(file, rule.second, name + " must be a map of shape to meaning");
    auto& shapes = meanings.rules[name];
    for (const auto& item : rule.second) {
      const auto& key = item.first.Scalar();
      if (key == "pick_by_next_word") {
        if (!item.second.IsScalar() || item.second.Scalar() != "vowel")
          fail(file, item.second, name + ".pick_by_next_word must be 'vowel'");
        meanings.pick_by_next_word[name] = "vowel";
        continue;
      }
      shapes[key] = read_meaning(file, name + " '" + key + "'", item.second);
    }
  }
  return meanings;
}

std::filesystem::path default_shape_meanings_file() { return data_dir() / "language" / "en-frames.yaml"; }

// ---------------------------------------------------------------------------------------------
// The generator

struct CommandGenerator::Impl {
  struct Alternative {
    std::string shape;
    std::vector<Item> items;
    const ShapeMeaning* meaning = nullptr;  // null: stands for its one reference (or nothing)
    bool usable = true;
  };
  struct Rule {
    std::vector<Alternative> alternatives;
    bool says_frames = false;  // its alternatives are frames (expanded after the parent's lets)
    bool pick_by_vowel = false;
    bool usable = true;
  };

  ShapeMeanings meanings;  // owned: alternatives point into it
  std::map<std::string, std::vector<Leaf>> leaves;
  std::map<std::string, Rule> rules;
  std::vector<const Alternative*> commands;  // the command alternatives of the chosen kinds
  GeneratorOptions options;

  using Values = std::map<std::string, Json>;

  struct Expansion {
    std::string text;
    Json value;
  };

  [[nodiscard]] bool usable(const std::string& name) const {
    if (auto rule = rules.find(name); rule != rules.end()) return rule->second.usable;
    auto leaf = leaves.find(name);
    return leaf != leaves.end() && !leaf->second.empty();
  }

  [[nodiscard]] bool all_usable(const std::vector<Item>& items) const {
    return std::all_of(items.begin(), items.end(), [&](const Item& item) {
      return item.kind != Item::Kind::reference || usable(item.text);
    });
  }

  // A world without person names cannot say "meet {name}": such alternatives, and rules left
  // with none, are left out until nothing changes.
  void prune() {
    for (bool changed = true; changed;) {
      changed = false;
      for (auto& [name, rule] : rules) {
        bool any = false;
        for (auto& alternative : rule.alternatives) {
          bool now = alternative.usable && all_usable(alternative.items);
          changed |= now != alternative.usable;
          alternative.usable = now;
          any |= now;
        }
        changed |= any != rule.usable;
        rule.usable = any;
      }
    }
  }

  // The value of a template, with the shape's references and the lets in scope.
  static Json evaluate(const Json& node, const Values& local, const Values& lets) {
    if (node.is_string()) {
      const auto& s = node.get_ref<const std::string&>();
      if (s.size() > 2 && s.front() == '{' && s.back() == '}') {
        auto name = s.substr(1, s.size() - 2);
        if (auto found = local.find(name); found != local.end()) return found->second;
        if (auto found = lets.find(name); found != lets.end()) return found->second;
        return nullptr;
      }
      return node;
    }
    if (node.is_array()) {
      Json list = Json::array();
      for (const auto& item : node) {
        auto value = evaluate(item, local, lets);
        if (value.is_array()) {
          for (auto& inner : value) list.push_back(std::move(inner));
        } else if (!value.is_null()) {
          list.push_back(std::move(value));
        }
      }
      return list;
    }
    if (node.is_object()) {
      Json object = Json::object();
      for (const auto& [key, child] : node.items()) {
        auto value = evaluate(child, local, lets);
        if (key == "<<") {
          if (value.is_object())
            for (auto& [inner_key, inner] : value.items()) object[inner_key] = inner;
        } else if (!value.is_null()) {
          object[key] = std::move(value);
        }
      }
      return object;
    }
    return node;
  }

  struct Piece {
    std::string text;
    const Item* pending = nullptr;  // a reference expanded after the lets
    const Rule* pick = nullptr;     // a/an: chosen by the next word
  };

  void walk(const std::vector<Item>& items, Random& random, std::vector<Piece>& pieces, Values& local) const {
    for (const auto& item : items) {
      switch (item.kind) {
        case Item::Kind::word:
          pieces.push_back({item.text});
          break;
        case Item::Kind::optional: {
          bool say = all_usable(item.inner) && random.chance(0.5);
          if (say) {
            walk(item.inner, random, pieces, local);
          } else {
            std::vector<std::string> left_out;
            collect_bindings(item.inner, left_out);
            for (auto& name : left_out) local[name] = nullptr;
          }
          break;
        }
        case Item::Kind::reference: {
          auto rule = rules.find(item.text);
          if (rule != rules.end() && rule->second.says_frames) {
            pieces.push_back({"", &item});
          } else if (rule != rules.end() && rule->second.pick_by_vowel) {
            pieces.push_back({"", nullptr, &rule->second});
          } else {
            auto expansion = expand(item.text, random, {});
            pieces.push_back({expansion.text});
            local[item.binding] = std::move(expansion.value);
          }
          break;
        }
      }
    }
  }

  Expansion expand_alternative(const Alternative& alternative, Random& random, const Values& lets) const {
    std::vector<Piece> pieces;
    Values local;
    walk(alternative.items, random, pieces, local);
    Values inner_lets = lets;
    if (alternative.meaning != nullptr && alternative.meaning->let.is_object())
      for (const auto& [name, node] : alternative.meaning->let.items())
        inner_lets[name] = evaluate(node, local, lets);
    for (auto& piece : pieces) {
      if (piece.pending == nullptr) continue;
      auto expansion = expand(piece.pending->text, random, inner_lets);
      piece.text = std::move(expansion.text);
      local[piece.pending->binding] = std::move(expansion.value);
    }
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (pieces[i].pick == nullptr) continue;
      bool vowel = i + 1 < pieces.size() && starts_with_vowel(pieces[i + 1].text);
      const auto& choices = pieces[i].pick->alternatives;
      const auto& chosen = choices[vowel && choices.size() > 1 ? 1 : 0];
      pieces[i].text = expand_alternative(chosen, random, lets).text;
    }
    Expansion out;
    for (const auto& piece : pieces) {
      if (piece.text.empty()) continue;
      if (!out.text.empty()) out.text += ' ';
      out.text += piece.text;
    }
    if (alternative.meaning != nullptr) {
      const auto& meaning = *alternative.meaning;
      out.value = evaluate(meaning.frames.is_null() ? meaning.value : meaning.frames, local, inner_lets);
    } else if (local.size() == 1) {
      out.value = local.begin()->second;
    }
    return out;
  }

  Expansion expand(const std::string& name, Random& random, const Values& lets) const {
    if (auto rule = rules.find(name); rule != rules.end()) {
      std::vector<const Alternative*> choices;
      for (const auto& alternative : rule->second.alternatives)
        if (alternative.usable) choices.push_back(&alternative);
      return expand_alternative(*choices[random.below(choices.size())], random, lets);
    }
    const auto& list = leaves.at(name);
    const auto& leaf = list[random.below(list.size())];
    return {leaf.text, leaf.value};
  }
};

namespace {

// True for a reference to a world or knowledge list in its usual form, or to a word list of the
// language file (v_<verb class>, p_<preposition>, r_<pronoun>, w_<words>).
bool names_a_list(const std::string& name, const LanguageFile& language) {
  static const std::set<std::string> usual{
      "room", "location",    "placement",    "object",         "category",  "categories",
      "name", "color",       "garment",      "garments",       "topic",     "property",
      "info", "answer_kind", "gesture_word", "gesture_phrase", "pose_word", "pose_phrase"};
  if (usual.contains(name)) return true;
  auto in = [&](const std::map<std::string, std::vector<std::string>>& lists, std::string_view prefix) {
    return name.starts_with(prefix) && lists.contains(name.substr(prefix.size()));
  };
  return in(language.verbs, "v_") || in(language.prepositions, "p_") || in(language.pronouns, "r_") ||
         in(language.words, "w_");
}

[[noreturn]] void fail_at(const ShapeMeanings& meanings, std::size_t line, const std::string& why) {
  throw LoadError({meanings.file.string(), line, 0}, why);
}

}  // namespace

CommandGenerator::CommandGenerator(const Vocabulary& vocabulary, const LanguageFile& language,
                                   const ShapeMeanings& meanings, GeneratorOptions options)
    : impl_(std::make_unique<Impl>()) {
  auto& impl = *impl_;
  impl.meanings = meanings;
  impl.options = std::move(options);
  impl.leaves = usual_lists(vocabulary, language, impl.options.phrases_per_list);
  if (!language.spoken.contains("command"))
    throw LoadError({impl.meanings.file.string(), 0, 0},
                    "the language file has no spoken shapes to generate commands from");

  std::set<std::string> let_names;
  for (const auto& [rule, shapes] : impl.meanings.rules)
    for (const auto& [shape, meaning] : shapes)
      if (meaning.let.is_object())
        for (const auto& [name, _] : meaning.let.items()) let_names.insert(name);

  for (const auto& [name, shapes] : language.spoken) {
    auto& rule = impl.rules[name];
    rule.pick_by_vowel = impl.meanings.pick_by_next_word.contains(name);
    auto own = impl.meanings.rules.find(name);
    for (const auto& shape : shapes) {
      Impl::Alternative alternative;
      alternative.shape = shape;
      std::size_t at = 0;
      alternative.items = read_shape(shape, at);
      std::map<std::string, int> seen;
      name_bindings(alternative.items, seen);
      if (own != impl.meanings.rules.end())
        if (auto found = own->second.find(shape); found != own->second.end())
          alternative.meaning = &found->second;
      if (alternative.meaning != nullptr && !alternative.meaning->frames.is_null()) rule.says_frames = true;
      rule.alternatives.push_back(std::move(alternative));
    }
  }

  for (const auto& [name, shapes] : impl.meanings.rules) {
    auto rule = impl.rules.find(name);
    if (rule == impl.rules.end())
      fail_at(impl.meanings, 0, "'" + name + "' is no rule of the language file's spoken section");
    for (const auto& [shape, meaning] : shapes) {
      const auto& alternatives = rule->second.alternatives;
      // A plain reference: clang 14 (the sanitizer build) cannot capture a structured binding.
      const std::string& wanted_shape = shape;
      auto found = std::find_if(alternatives.begin(), alternatives.end(),
                                [&](const auto& a) { return a.shape == wanted_shape; });
      if (found == alternatives.end())
        fail_at(impl.meanings, meaning.line, "spoken." + name + " has no shape '" + shape + "'");
      std::vector<std::string> bound, used;
      collect_bindings(found->items, bound);
      template_names(meaning.let, used);
      template_names(meaning.frames, used);
      template_names(meaning.value, used);
      for (const auto& reference : used)
        if (std::find(bound.begin(), bound.end(), reference) == bound.end() && !let_names.contains(reference))
          fail_at(impl.meanings, meaning.line,
                  name + " '" + shape + "': {" + reference +
                      "} is neither a reference of the shape nor a let name");
      if (name == "command" && (meaning.frames.is_null() || meaning.type.empty()))
        fail_at(impl.meanings, meaning.line, "command '" + shape + "' needs a type and frames");
    }
  }

  for (auto& [name, rule] : impl.rules) {
    for (auto& alternative : rule.alternatives) {
      for (const auto& item : alternative.items) {
        std::vector<Item> flat{item};
        for (std::size_t i = 0; i < flat.size(); ++i) {
          auto inner = flat[i].inner;
          flat.insert(flat.end(), inner.begin(), inner.end());
          if (flat[i].kind == Item::Kind::reference && !impl.rules.contains(flat[i].text) &&
              !names_a_list(flat[i].text, language))
            throw LoadError(
                {impl.meanings.file.string(), 0, 0},
                "spoken." + name + " '" + alternative.shape + "': {" + flat[i].text + "} names nothing");
        }
      }
      if (alternative.meaning != nullptr || rule.pick_by_vowel) continue;
      std::vector<std::string> bound;
      collect_bindings(alternative.items, bound);
      if (rule.says_frames || bound.size() > 1)
        fail_at(impl.meanings, 0,
                "spoken." + name + " '" + alternative.shape + "' has no meaning in the frames file");
    }
  }

  // The GPSR shapes nest a few levels deep; a rule that refers to itself would never end.
  std::map<std::string, int> state;  // 1: being visited, 2: done
  std::function<void(const std::string&)> visit = [&](const std::string& name) {
    auto rule = impl.rules.find(name);
    if (rule == impl.rules.end() || state[name] == 2) return;
    if (state[name] == 1)
      throw LoadError({impl.meanings.file.string(), 0, 0},
                      "spoken rule '" + name + "' refers to itself: commands would never end");
    state[name] = 1;
    for (const auto& alternative : rule->second.alternatives) {
      std::vector<Item> flat = alternative.items;
      for (std::size_t i = 0; i < flat.size(); ++i) {
        auto inner = flat[i].inner;
        flat.insert(flat.end(), inner.begin(), inner.end());
        if (flat[i].kind == Item::Kind::reference) visit(flat[i].text);
      }
    }
    state[name] = 2;
  };
  for (const auto& [name, _] : impl.rules) visit(name);

  impl.prune();
  std::set<std::string> known_kinds;
  for (const auto& alternative : impl.rules["command"].alternatives) {
    if (alternative.meaning == nullptr) continue;
    known_kinds.insert(alternative.meaning->type);
    if (alternative.usable &&
        (impl.options.kinds.empty() || impl.options.kinds.contains(alternative.meaning->type)))
      impl.commands.push_back(&alternative);
  }
  for (const auto& kind : impl.options.kinds)
    if (!known_kinds.contains(kind)) {
      std::string all;
      for (const auto& known : known_kinds) all += (all.empty() ? "" : ", ") + known;
      throw std::invalid_argument("unknown command kind '" + kind + "' (kinds: " + all + ")");
    }
  if (impl.commands.empty())
    throw std::invalid_argument(
        "this world can say none of the command kinds asked for (it lacks names they need)");
}

CommandGenerator::~CommandGenerator() = default;
CommandGenerator::CommandGenerator(CommandGenerator&&) noexcept = default;
CommandGenerator& CommandGenerator::operator=(CommandGenerator&&) noexcept = default;

GeneratedCommand CommandGenerator::generate(std::uint64_t seed, std::size_t index) const {
  const auto& impl = *impl_;
  Random random(stable_hash(std::to_string(seed) + ":" + std::to_string(index)));
  const auto& alternative = *impl.commands[random.below(impl.commands.size())];
  auto expansion = impl.expand_alternative(alternative, random, {});
  GeneratedCommand command;
  char id[32];
  std::snprintf(id, sizeof id, "-%05zu", index + 1);
  command.id = impl.options.id_prefix + id;
  command.text = std::move(expansion.text);
  if (!command.text.empty())
    command.text.front() = static_cast<char>(std::toupper(static_cast<unsigned char>(command.text.front())));
  command.type = alternative.meaning->type;
  command.expected = std::move(expansion.value);
  return command;
}

std::vector<std::string> CommandGenerator::kinds() const {
  std::vector<std::string> out;
  for (const auto* alternative : impl_->commands) out.push_back(alternative->meaning->type);
  return out;
}

Json to_json(const GeneratedCommand& command) {
  return Json{
      {"id", command.id}, {"text", command.text}, {"type", command.type}, {"expected", command.expected}};
}

}  // namespace errand::language
