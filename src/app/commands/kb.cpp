// `errand kb ...`: ask the knowledge base (the category hierarchy) questions from the shell.
//
//   errand kb show cabinet            errand kb is-a mug container     (exit 0 yes, 1 no)
//   errand kb ancestors sofa          errand kb descendants gesture
//   errand kb lca cabinet table       errand kb property cabinet openable
//   errand kb where drink --world worlds/home
//   errand kb check my_world/knowledge.yaml
//   errand kb import-wordnet --out wordnet.yaml
//
// Every command reads the default knowledge base, then --world DIR's knowledge.yaml if it has
// one, then each --kb FILE, and prints a table, or JSON with --json.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "command_registry.hpp"
#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/knowledge/wordnet.hpp"

namespace {

using errand::knowledge::CategoryId;
using errand::knowledge::KnowledgeBase;
using errand::knowledge::PropertyValue;
using Json = nlohmann::ordered_json;

struct KbOptions {
  std::vector<std::string> kb_files;
  std::string world;
  bool no_default = false;
  bool json = false;
  std::string first;   // category / word
  std::string second;  // second category or property key
  std::vector<std::string> check_files;
  std::string wordnet_dir = errand::knowledge::default_wordnet_dir().string();
  std::string out;
  bool glosses = false;
};

KbOptions& options() {
  static KbOptions shared;  // one subcommand runs per process
  return shared;
}

void add_source_options(CLI::App& command) {
  auto& o = options();
  command.add_option("--kb", o.kb_files, "Knowledge file loaded on top of the default (repeatable)")
      ->check(CLI::ExistingFile);
  command.add_option("--world", o.world, "World folder whose knowledge.yaml is loaded on top of the default");
  command.add_flag("--no-default", o.no_default, "Do not load errand's default knowledge base");
  command.add_flag("--json", o.json, "Print JSON instead of a table");
}

std::vector<std::filesystem::path> extra_files() {
  const auto& o = options();
  std::vector<std::filesystem::path> files;
  if (!o.world.empty()) {
    std::filesystem::path folder = o.world;
    if (!std::filesystem::is_directory(folder)) throw errand::LoadError({o.world}, "world folder not found");
    if (std::filesystem::exists(folder / "knowledge.yaml")) files.push_back(folder / "knowledge.yaml");
  }
  files.insert(files.end(), o.kb_files.begin(), o.kb_files.end());
  return files;
}

KnowledgeBase load_knowledge() {
  KnowledgeBase base = options().no_default ? KnowledgeBase() : KnowledgeBase::load_default();
  auto files = extra_files();
  return files.empty() ? base : base.extended(files);
}

CategoryId resolve(const KnowledgeBase& kb, const std::string& word) {
  auto id = kb.find(word);
  if (!id) throw std::invalid_argument("unknown category '" + word + "'");
  return *id;
}

// ---- output ----------------------------------------------------------------------------------

void print_json(const Json& json) { std::printf("%s\n", json.dump(2).c_str()); }

// Left-aligned columns, two spaces apart; the first row is the header.
void print_table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    if (widths.size() < row.size()) widths.resize(row.size(), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    std::printf("%s\n", line.c_str());
  }
}

std::string joined(const std::vector<std::string>& words) {
  if (words.empty()) return "-";
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
  return text;
}

std::vector<std::string> names(const KnowledgeBase& kb, const std::vector<CategoryId>& ids) {
  std::vector<std::string> out;
  for (CategoryId id : ids) out.push_back(kb.name(id));
  return out;
}

Json value_json(const PropertyValue& value) {
  return std::visit([](const auto& v) { return Json(v); }, value);
}

void print_category_list(const KnowledgeBase& kb, const std::string& what, CategoryId of,
                         const std::vector<CategoryId>& ids) {
  if (options().json) {
    Json json{{"category", kb.name(of)}, {what, names(kb, ids)}};
    print_json(json);
    return;
  }
  std::vector<std::vector<std::string>> rows{{"category", "singular", "plural", "depth"}};
  for (CategoryId id : ids) rows.push_back({kb.name(id), kb.singular(id), kb.plural(id), std::to_string(kb.depth(id))});
  if (ids.empty()) {
    std::printf("%s has no %s\n", kb.name(of).c_str(), what.c_str());
    return;
  }
  print_table(rows);
}

// ---- commands --------------------------------------------------------------------------------

void show() {
  auto kb = load_knowledge();
  CategoryId id = resolve(kb, options().first);
  auto properties = kb.properties(id);
  if (options().json) {
    Json props = Json::object();
    for (const auto& [key, value] : properties) {
      props[key] = Json{{"value", value_json(value)}, {"from", kb.name(*kb.property_owner(id, key))}};
    }
    print_json(Json{{"name", kb.name(id)},
                    {"singular", kb.singular(id)},
                    {"plural", kb.plural(id)},
                    {"synonyms", kb.synonyms(id)},
                    {"parents", names(kb, kb.parents(id))},
                    {"children", names(kb, kb.children(id))},
                    {"ancestors", names(kb, kb.ancestors(id))},
                    {"depth", kb.depth(id)},
                    {"properties", props},
                    {"declared_at", kb.where(id).to_string()}});
    return;
  }
  print_table({{"name", kb.name(id)},
               {"singular", kb.singular(id)},
               {"plural", kb.plural(id)},
               {"synonyms", joined(kb.synonyms(id))},
               {"parents", joined(names(kb, kb.parents(id)))},
               {"children", joined(names(kb, kb.children(id)))},
               {"ancestors", joined(names(kb, kb.ancestors(id)))},
               {"declared at", kb.where(id).to_string()}});
  if (properties.empty()) return;
  std::printf("\n");
  std::vector<std::vector<std::string>> rows{{"property", "value", "from"}};
  for (const auto& [key, value] : properties) {
    auto owner = *kb.property_owner(id, key);
    rows.push_back({key, errand::knowledge::to_string(value), owner == id ? "(own)" : kb.name(owner)});
  }
  print_table(rows);
}

void find(int& exit_code) {
  auto kb = load_knowledge();
  auto ids = kb.find_all(options().first);
  if (options().json) {
    print_json(Json{{"word", options().first}, {"categories", names(kb, ids)}});
  } else if (ids.empty()) {
    std::printf("no category is called '%s'\n", options().first.c_str());
  } else {
    std::vector<std::vector<std::string>> rows{{"category", "singular", "parents"}};
    for (CategoryId id : ids) rows.push_back({kb.name(id), kb.singular(id), joined(names(kb, kb.parents(id)))});
    print_table(rows);
  }
  exit_code = ids.empty() ? 1 : 0;
}

void is_a(int& exit_code) {
  auto kb = load_knowledge();
  CategoryId a = resolve(kb, options().first);
  CategoryId b = resolve(kb, options().second);
  bool yes = kb.is_a(a, b);
  if (options().json) {
    print_json(Json{{"a", kb.name(a)}, {"b", kb.name(b)}, {"is_a", yes}});
  } else {
    std::printf("%s: %s is %s%s\n", yes ? "yes" : "no", kb.name(a).c_str(), yes ? "a " : "not a ", kb.name(b).c_str());
  }
  exit_code = yes ? 0 : 1;
}

void lca(int& exit_code) {
  auto kb = load_knowledge();
  CategoryId a = resolve(kb, options().first);
  CategoryId b = resolve(kb, options().second);
  auto lowest = kb.lowest_common_ancestors(a, b);
  if (options().json) {
    print_json(Json{{"a", kb.name(a)}, {"b", kb.name(b)}, {"lowest_common_ancestors", names(kb, lowest)}});
  } else if (lowest.empty()) {
    std::printf("%s and %s have no common ancestor\n", kb.name(a).c_str(), kb.name(b).c_str());
  } else {
    std::vector<std::vector<std::string>> rows{{"category", "depth"}};
    for (CategoryId id : lowest) rows.push_back({kb.name(id), std::to_string(kb.depth(id))});
    print_table(rows);
  }
  exit_code = lowest.empty() ? 1 : 0;
}

void property(int& exit_code) {
  auto kb = load_knowledge();
  CategoryId id = resolve(kb, options().first);
  const auto& key = options().second;
  const PropertyValue* value = kb.property(id, key);
  auto owner = kb.property_owner(id, key);
  if (options().json) {
    Json json{{"category", kb.name(id)}, {"key", key}, {"value", value ? value_json(*value) : Json()}};
    json["from"] = owner ? Json(kb.name(*owner)) : Json();
    print_json(json);
  } else if (value == nullptr) {
    std::printf("%s has no property '%s'\n", kb.name(id).c_str(), key.c_str());
  } else {
    print_table({{"category", "property", "value", "from"},
                 {kb.name(id), key, errand::knowledge::to_string(*value), kb.name(*owner)}});
  }
  exit_code = value ? 0 : 1;
}

void where(int& exit_code) {
  auto kb = load_knowledge();
  CategoryId id = resolve(kb, options().first);
  auto places = kb.usual_places(id);
  auto owner = kb.property_owner(id, errand::knowledge::usual_places_key);
  if (options().json) {
    Json json{{"category", kb.name(id)}, {"usual_places", places}};
    json["from"] = owner ? Json(kb.name(*owner)) : Json();
    print_json(json);
  } else if (places.empty()) {
    std::printf("errand does not know where %s usually is\n", kb.plural(id).c_str());
  } else {
    std::vector<std::vector<std::string>> rows{{"usual place", "from"}};
    for (const auto& place : places) rows.push_back({place, kb.name(*owner)});
    print_table(rows);
  }
  exit_code = places.empty() ? 1 : 0;
}

Json error_json(const errand::LoadError& error) {
  return Json{{"file", error.where().file},
              {"line", error.where().line},
              {"column", error.where().column},
              {"reason", error.reason()}};
}

// Each file is read on its own first, so that syntax errors in several files are all reported;
// then everything is built together, which finds the errors between categories.
void check(int& exit_code) {
  std::vector<errand::LoadError> errors;
  std::vector<errand::knowledge::CategorySpec> specs;
  for (const auto& file : options().check_files) {
    try {
      auto read = errand::knowledge::read_knowledge_file(file);
      specs.insert(specs.end(), read.begin(), read.end());
    } catch (const errand::LoadError& error) {
      errors.push_back(error);
    }
  }
  std::size_t total = 0;
  if (errors.empty()) {
    try {
      auto kb = load_knowledge().extended(specs);
      total = kb.size();
    } catch (const errand::LoadError& error) {
      errors.push_back(error);
    }
  }
  if (options().json) {
    Json list = Json::array();
    for (const auto& error : errors) list.push_back(error_json(error));
    print_json(Json{{"ok", errors.empty()}, {"categories", specs.size()}, {"total", total}, {"errors", list}});
  } else if (errors.empty()) {
    std::printf("ok: %zu categories checked, %zu in the knowledge base\n", specs.size(), total);
  } else {
    for (const auto& error : errors) std::printf("error: %s\n", error.what());
  }
  exit_code = errors.empty() ? 0 : 1;
}

void import_wordnet() {
  const auto& o = options();
  auto specs = errand::knowledge::import_wordnet_nouns(o.wordnet_dir, {.glosses = o.glosses});
  auto kb = KnowledgeBase::from_specs(specs);  // the same checks a later load makes
  errand::write_file_atomically(o.out, errand::knowledge::to_yaml(kb.specs()));
  if (o.json) {
    print_json(Json{{"categories", kb.size()}, {"out", o.out}});
  } else {
    std::printf("wrote %zu WordNet noun categories to %s\n", kb.size(), o.out.c_str());
  }
}

void setup(CLI::App& root, int& exit_code) {
  auto& group = errand::app::subcommand_group(root, "kb", "Ask the knowledge base (the category hierarchy)");
  auto& o = options();
  int* code = &exit_code;

  auto* show_command = group.add_subcommand("show", "Everything about one category");
  show_command->add_option("category", o.first, "Category name or word")->required();
  add_source_options(*show_command);
  show_command->callback([] { show(); });

  auto* find_command = group.add_subcommand("find", "The categories a word may mean (exit 1 if none)");
  find_command->add_option("word", o.first, "Word or phrase")->required();
  add_source_options(*find_command);
  find_command->callback([code] { find(*code); });

  auto* is_a_command = group.add_subcommand("is-a", "Whether A is a B (exit 0 yes, 1 no)");
  is_a_command->add_option("a", o.first, "Category")->required();
  is_a_command->add_option("b", o.second, "Category")->required();
  add_source_options(*is_a_command);
  is_a_command->callback([code] { is_a(*code); });

  auto* ancestors_command = group.add_subcommand("ancestors", "All categories above one, nearest first");
  ancestors_command->add_option("category", o.first, "Category")->required();
  add_source_options(*ancestors_command);
  ancestors_command->callback([] {
    auto kb = load_knowledge();
    auto id = resolve(kb, options().first);
    print_category_list(kb, "ancestors", id, kb.ancestors(id));
  });

  auto* descendants_command = group.add_subcommand("descendants", "All categories below one, nearest first");
  descendants_command->add_option("category", o.first, "Category")->required();
  add_source_options(*descendants_command);
  descendants_command->callback([] {
    auto kb = load_knowledge();
    auto id = resolve(kb, options().first);
    print_category_list(kb, "descendants", id, kb.descendants(id));
  });

  auto* lca_command = group.add_subcommand("lca", "Lowest common ancestors of two categories");
  lca_command->add_option("a", o.first, "Category")->required();
  lca_command->add_option("b", o.second, "Category")->required();
  add_source_options(*lca_command);
  lca_command->callback([code] { lca(*code); });

  auto* property_command = group.add_subcommand("property", "A property, own or inherited (exit 1 if unset)");
  property_command->add_option("category", o.first, "Category")->required();
  property_command->add_option("key", o.second, "Property key")->required();
  add_source_options(*property_command);
  property_command->callback([code] { property(*code); });

  auto* where_command = group.add_subcommand("where", "Where a category is usually found (exit 1 if unknown)");
  where_command->add_option("category", o.first, "Category")->required();
  add_source_options(*where_command);
  where_command->callback([code] { where(*code); });

  auto* check_command = group.add_subcommand("check", "Check knowledge files (exit 1 on errors)");
  check_command->add_option("files", o.check_files, "Knowledge YAML files")->required()->check(CLI::ExistingFile);
  add_source_options(*check_command);
  check_command->callback([code] { check(*code); });

  auto* wordnet_command = group.add_subcommand("import-wordnet", "Write WordNet's noun hierarchy as errand knowledge YAML");
  wordnet_command->add_option("--wordnet", o.wordnet_dir, "WordNet database folder (holds data.noun)")
      ->capture_default_str();
  wordnet_command->add_option("--out", o.out, "YAML file to write")->required();
  wordnet_command->add_flag("--glosses", o.glosses, "Keep each synset's definition as the property 'gloss'");
  wordnet_command->add_flag("--json", o.json, "Print JSON instead of a sentence");
  wordnet_command->callback([] { import_wordnet(); });
}

}  // namespace

ERRAND_COMMAND(kb, setup);
