#pragma once
// errand's knowledge base (the T-Box): a hierarchy of categories (room, container, drink,
// waving, ...) that the language parser, the semantic map and the planner share. Each category
// has a name, singular and plural forms, synonyms, one or more parents (the hierarchy is a DAG)
// and typed properties that descendants inherit unless they set their own.
//
// The knowledge base is immutable once built: it is loaded from YAML files (see
// docs/knowledge-format.md) or made from CategorySpecs, and extended by building a new one.
// Every query is const and may be called from several threads at once.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "errand/common/error.hpp"

namespace errand::knowledge {

// Categories are numbered 0..size()-1 in the order they were declared (files in load order,
// categories in file order). Ids are only meaningful for the KnowledgeBase that issued them.
using CategoryId = std::uint32_t;

// A property value: YAML true/false, an integer, a number, a string or a list of strings.
using PropertyValue = std::variant<bool, std::int64_t, double, std::string, std::vector<std::string>>;

// The well-known property "where is X usually": a list of room and location names.
inline constexpr std::string_view usual_places_key = "usual_places";

// One category as declared. Empty singular or plural means "derived": singular from the name
// ("trash_bin" -> "trash bin"), plural from the singular by English rules ("shelf" -> "shelves").
struct CategorySpec {
  std::string name;
  std::string singular;
  std::string plural;
  std::vector<std::string> synonyms;
  std::vector<std::string> parents;  // the first one is the primary parent (see property())
  std::map<std::string, PropertyValue> properties;
  // Where the category was declared; errors about it point here. Not part of equality.
  SourceLocation where;

  // Equal declarations (where is ignored): what a YAML round trip must preserve.
  friend bool operator==(const CategorySpec& a, const CategorySpec& b) {
    return a.name == b.name && a.singular == b.singular && a.plural == b.plural &&
           a.synonyms == b.synonyms && a.parents == b.parents && a.properties == b.properties;
  }
};

class KnowledgeBase {
 public:
  // An empty knowledge base (no categories).
  KnowledgeBase();
  ~KnowledgeBase();
  KnowledgeBase(const KnowledgeBase&);
  KnowledgeBase& operator=(const KnowledgeBase&);
  KnowledgeBase(KnowledgeBase&&) noexcept;
  KnowledgeBase& operator=(KnowledgeBase&&) noexcept;

  // errand's default knowledge: every *.yaml under data_dir()/knowledge, in file name order.
  static KnowledgeBase load_default();
  // The files in order; a category may name parents declared in any of them.
  // Throws errand::LoadError (file, line, reason) on bad input.
  static KnowledgeBase load(const std::vector<std::filesystem::path>& files);
  // One YAML document given as text; file_name is what errors report (for tests and fuzzing).
  static KnowledgeBase load_from_string(std::string_view yaml, std::string_view file_name = "<string>");
  // This knowledge base plus more files (e.g. a world's knowledge.yaml on top of the default).
  [[nodiscard]] KnowledgeBase extended(const std::vector<std::filesystem::path>& files) const;
  // Programmatic construction (the arena importer, the WordNet importer). Same checks as load;
  // errors point at spec.where when it is set.
  static KnowledgeBase from_specs(std::vector<CategorySpec> specs);
  [[nodiscard]] KnowledgeBase extended(std::vector<CategorySpec> specs) const;

  // By name, singular, plural or synonym, compared as errand::normalize_name does. A word that
  // several categories use resolves by priority: a category's name first, then singular or
  // plural forms, then synonyms; within one priority, the category declared first.
  [[nodiscard]] std::optional<CategoryId> find(std::string_view word) const;
  // Every category that uses the word, in the priority order of find().
  [[nodiscard]] std::vector<CategoryId> find_all(std::string_view word) const;
  // Only by name (normalized), ignoring singulars, plurals and synonyms.
  [[nodiscard]] std::optional<CategoryId> find_by_name(std::string_view name) const;

  [[nodiscard]] std::size_t size() const;
  [[nodiscard]] bool empty() const { return size() == 0; }

  [[nodiscard]] const std::string& name(CategoryId id) const;      // as declared
  [[nodiscard]] const std::string& singular(CategoryId id) const;  // declared or derived
  [[nodiscard]] const std::string& plural(CategoryId id) const;    // declared or derived
  [[nodiscard]] const std::vector<std::string>& synonyms(CategoryId id) const;
  [[nodiscard]] const SourceLocation& where(CategoryId id) const;

  // Direct parents in declared order; direct children in declaration order.
  [[nodiscard]] std::vector<CategoryId> parents(CategoryId id) const;
  [[nodiscard]] std::vector<CategoryId> children(CategoryId id) const;
  // Proper ancestors / descendants (the category itself is not included), nearest first
  // (breadth-first; parents in declared order, children in declaration order), each once.
  [[nodiscard]] std::vector<CategoryId> ancestors(CategoryId id) const;
  [[nodiscard]] std::vector<CategoryId> descendants(CategoryId id) const;
  // Categories without parents, in declaration order.
  [[nodiscard]] std::vector<CategoryId> roots() const;
  // Length of the longest path from a root (roots have depth 0).
  [[nodiscard]] std::size_t depth(CategoryId id) const;

  // a is b or a descendant of b (reflexive). Constant time for the spanning tree, a binary
  // search over a few extra intervals for DAG links (see docs/knowledge-format.md).
  [[nodiscard]] bool is_a(CategoryId a, CategoryId b) const;
  // By word (find()); false when either word is unknown.
  [[nodiscard]] bool is_a(std::string_view a, std::string_view b) const;
  // is_a(a, b) or is_a(b, a).
  [[nodiscard]] bool related(CategoryId a, CategoryId b) const;
  // The common ancestors (each category counts as its own ancestor) that have no descendant
  // which is also a common ancestor; deepest first, then in declaration order. Empty when the
  // two share no ancestor.
  [[nodiscard]] std::vector<CategoryId> lowest_common_ancestors(CategoryId a, CategoryId b) const;

  // The category's own value for key, else the inherited one: the parents are searched depth
  // first in declared order, so the primary (first) parent's line wins over later parents when
  // they disagree. nullptr when no ancestor sets it. The pointer lives as long as this object.
  [[nodiscard]] const PropertyValue* property(CategoryId id, std::string_view key) const;
  // The category whose own value property() returns (the category itself or an ancestor).
  [[nodiscard]] std::optional<CategoryId> property_owner(CategoryId id, std::string_view key) const;
  // Properties set on this category itself.
  [[nodiscard]] const std::map<std::string, PropertyValue>& own_properties(CategoryId id) const;
  // Every property the category has, own and inherited, resolved as property() does.
  [[nodiscard]] std::map<std::string, PropertyValue> properties(CategoryId id) const;
  // "Where is X usually": the inherited usual_places property (room and location names).
  [[nodiscard]] std::vector<std::string> usual_places(CategoryId id) const;

  // Size of the lookup structures, for benchmarks and `errand kb check`: how many intervals
  // beyond one per category the is_a index needed for the DAG's extra parent links, and how
  // many distinct words find() knows.
  struct IndexStats {
    std::size_t extra_intervals = 0;
    std::size_t words = 0;
  };
  [[nodiscard]] IndexStats index_stats() const;

  // One category's declaration as given (empty singular/plural when derived).
  [[nodiscard]] const CategorySpec& spec(CategoryId id) const;
  // The declarations this knowledge base was built from, in order; to_yaml(specs()) loads back
  // into an identical knowledge base.
  [[nodiscard]] std::vector<CategorySpec> specs() const;

 private:
  struct Index;
  explicit KnowledgeBase(std::shared_ptr<const Index> index);
  static KnowledgeBase build(std::vector<CategorySpec> specs);
  std::shared_ptr<const Index> index_;  // immutable, so copies share it
};

// The specs as errand knowledge YAML (docs/knowledge-format.md).
[[nodiscard]] std::string to_yaml(const std::vector<CategorySpec>& specs);
// Reads the categories of one YAML document (no cross-category checks: those happen when a
// KnowledgeBase is built). Throws LoadError.
[[nodiscard]] std::vector<CategorySpec> parse_knowledge_yaml(std::string_view yaml, std::string_view file_name);
[[nodiscard]] std::vector<CategorySpec> read_knowledge_file(const std::filesystem::path& file);

// A readable form of a value: true, 42, 0.5, "text", [a, b].
[[nodiscard]] std::string to_string(const PropertyValue& value);

}  // namespace errand::knowledge
