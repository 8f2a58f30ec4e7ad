// Building and querying the knowledge base.
//
// is_a in constant time: the hierarchy is labelled once, when it is built, with the interval
// scheme of Agrawal, Borgida and Jagadish ("Efficient management of transitive relationships",
// SIGMOD 1989). Every category's primary (first) parent makes a spanning tree; a post-order walk
// of that tree numbers the categories so that each subtree is one interval [low, post]. A DAG's
// other parent links add the child's intervals to the parent and, in reverse topological order,
// to all its ancestors; overlapping and adjacent intervals are merged. a is_a b exactly when
// post(a) lies in one of b's intervals. The interval that holds b itself is stored beside b's
// number, so the tree case is two comparisons; the few extra intervals a DAG link brings are
// kept sorted and binary-searched.
#include "errand/knowledge/knowledge_base.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "errand/common/data_dir.hpp"
#include "errand/common/text.hpp"
#include "errand/knowledge/inflection.hpp"
#include "errand/common/utf8.hpp"

namespace errand::knowledge {

namespace {

struct Interval {
  std::uint32_t low;
  std::uint32_t high;
};

// Where each category sits in the interval labelling.
struct Label {
  std::uint32_t post;         // this category's own number
  std::uint32_t low;          // the interval holding post: [low, high]
  std::uint32_t high;
  std::uint32_t extra_begin;  // further intervals in Index::extra_intervals
  std::uint32_t extra_end;
};

std::string describe(const CategorySpec& spec) { return "category '" + spec.name + "'"; }

[[noreturn]] void fail(const CategorySpec& spec, const std::string& reason) {
  throw LoadError(spec.where, describe(spec) + ": " + reason);
}

std::string location_of(const CategorySpec& spec) {
  return spec.where.file.empty() && spec.where.line == 0 ? std::string("an earlier spec") : spec.where.to_string();
}

}  // namespace

struct KnowledgeBase::Index {
  std::vector<CategorySpec> specs;
  std::vector<std::string> singulars;
  std::vector<std::string> plurals;
  std::vector<std::vector<CategoryId>> parents;
  std::vector<std::vector<CategoryId>> children;
  std::vector<std::uint32_t> depths;
  std::vector<Label> labels;
  std::vector<Interval> extra_intervals;
  std::unordered_map<std::string, CategoryId> names;               // normalized name -> id
  std::unordered_map<std::string, std::vector<CategoryId>> words;  // normalized word -> ids, find() order
};

namespace {


// Every text of the spec, for checks that apply to all of them.
template <typename Visit>
void for_each_text(const CategorySpec& spec, Visit visit) {
  visit(spec.name);
  visit(spec.singular);
  visit(spec.plural);
  for (const auto& word : spec.synonyms) visit(word);
  for (const auto& word : spec.parents) visit(word);
  for (const auto& [key, value] : spec.properties) {
    visit(key);
    if (const auto* text = std::get_if<std::string>(&value)) visit(*text);
    if (const auto* list = std::get_if<std::vector<std::string>>(&value)) {
      for (const auto& item : *list) visit(item);
    }
  }
}

void validate_spec(const CategorySpec& spec) {
  for_each_text(spec, [&](const std::string& text) {
    if (!is_valid_utf8(text)) throw LoadError(spec.where, "a category's text is not valid UTF-8");
  });
  if (normalize_name(spec.name).empty()) {
    throw LoadError(spec.where, "a category needs a non-empty name");
  }
  for (const auto& synonym : spec.synonyms) {
    if (normalize_name(synonym).empty()) fail(spec, "empty synonym");
  }
  for (const auto& parent : spec.parents) {
    if (normalize_name(parent).empty()) fail(spec, "empty parent name");
  }
  for (const auto& [key, value] : spec.properties) {
    if (trim(key).empty()) fail(spec, "property with an empty key");
    if (const auto* number = std::get_if<double>(&value); number != nullptr && !std::isfinite(*number)) {
      fail(spec, "property '" + key + "' is not a finite number");
    }
    if (key == usual_places_key && !std::holds_alternative<std::vector<std::string>>(value)) {
      fail(spec, "property 'usual_places' must be a list of strings (room and location names)");
    }
  }
}

// Kahn's algorithm over parent links; on a cycle, reports one cycle by name.
std::vector<CategoryId> topological_order(const std::vector<CategorySpec>& specs,
                                          const std::vector<std::vector<CategoryId>>& parents,
                                          const std::vector<std::vector<CategoryId>>& children) {
  const auto n = static_cast<CategoryId>(specs.size());
  std::vector<std::uint32_t> missing_parents(n);
  std::vector<CategoryId> order;
  order.reserve(n);
  for (CategoryId id = 0; id < n; ++id) {
    missing_parents[id] = static_cast<std::uint32_t>(parents[id].size());
    if (missing_parents[id] == 0) order.push_back(id);
  }
  for (std::size_t next = 0; next < order.size(); ++next) {
    for (CategoryId child : children[order[next]]) {
      if (--missing_parents[child] == 0) order.push_back(child);
    }
  }
  if (order.size() == n) return order;

  // Every category left over has a parent left over, so walking parents from one of them must
  // come back to a category already on the path: that is a cycle.
  CategoryId start = 0;
  while (missing_parents[start] == 0) ++start;
  std::vector<CategoryId> path;
  std::vector<std::int64_t> position(n, -1);
  CategoryId at = start;
  while (position[at] < 0) {
    position[at] = static_cast<std::int64_t>(path.size());
    path.push_back(at);
    for (CategoryId parent : parents[at]) {
      if (missing_parents[parent] != 0) {
        at = parent;
        break;
      }
    }
  }
  std::vector<CategoryId> cycle(path.begin() + position[at], path.end());
  auto first = std::min_element(cycle.begin(), cycle.end());
  std::rotate(cycle.begin(), first, cycle.end());
  std::string chain;
  for (CategoryId id : cycle) chain += specs[id].name + " -> ";
  chain += specs[cycle.front()].name;
  fail(specs[cycle.front()], "the hierarchy has a cycle: " + chain);
}

}  // namespace

KnowledgeBase::KnowledgeBase() : index_(std::make_shared<Index>()) {}
KnowledgeBase::~KnowledgeBase() = default;
KnowledgeBase::KnowledgeBase(const KnowledgeBase&) = default;
KnowledgeBase& KnowledgeBase::operator=(const KnowledgeBase&) = default;
KnowledgeBase::KnowledgeBase(KnowledgeBase&&) noexcept = default;
KnowledgeBase& KnowledgeBase::operator=(KnowledgeBase&&) noexcept = default;
KnowledgeBase::KnowledgeBase(std::shared_ptr<const Index> index) : index_(std::move(index)) {}

KnowledgeBase KnowledgeBase::build(std::vector<CategorySpec> specs) {
  if (specs.size() >= std::numeric_limits<CategoryId>::max() / 2) {
    throw LoadError({}, "too many categories");
  }
  auto index = std::make_shared<Index>();
  const auto n = static_cast<CategoryId>(specs.size());

  // Names identify categories: each must be unique.
  index->names.reserve(n);
  for (CategoryId id = 0; id < n; ++id) {
    validate_spec(specs[id]);
    auto [it, inserted] = index->names.emplace(normalize_name(specs[id].name), id);
    if (!inserted) {
      fail(specs[id], "declared twice (first at " + location_of(specs[it->second]) + ")");
    }
  }

  // Parents must exist; listing one twice means nothing more than once.
  index->parents.resize(n);
  index->children.resize(n);
  for (CategoryId id = 0; id < n; ++id) {
    for (const auto& parent_name : specs[id].parents) {
      auto found = index->names.find(normalize_name(parent_name));
      if (found == index->names.end()) fail(specs[id], "unknown parent '" + parent_name + "'");
      auto& own = index->parents[id];
      if (std::find(own.begin(), own.end(), found->second) == own.end()) own.push_back(found->second);
    }
    for (CategoryId parent : index->parents[id]) index->children[parent].push_back(id);
  }

  // Words: a synonym or a declared singular/plural that is another category's name would make
  // that name mean two things, which is always an editing mistake. Derived plurals may
  // coincide with a name ("glass" -> "glasses"); the name then wins in find().
  index->singulars.resize(n);
  index->plurals.resize(n);
  // Each category's words, normalized once: singular, plural, synonyms, plurals of synonyms.
  struct Words {
    std::string singular, plural;
    std::vector<std::string> synonyms, synonym_plurals;
  };
  std::vector<Words> words(n);
  std::size_t word_count = 0;
  auto check_not_a_name = [&](CategoryId id, const std::string& normalized, const std::string& word, const char* what) {
    auto named = index->names.find(normalized);
    if (named != index->names.end() && named->second != id) {
      fail(specs[id], std::string(what) + " '" + word + "' is the name of another category (declared at " +
                          location_of(specs[named->second]) + ")");
    }
  };
  for (CategoryId id = 0; id < n; ++id) {
    const auto& spec = specs[id];
    auto& w = words[id];
    index->singulars[id] = spec.singular.empty() ? normalize_name(spec.name) : spec.singular;
    w.singular = normalize_name(index->singulars[id]);
    index->plurals[id] = spec.plural.empty() ? plural_of(w.singular) : spec.plural;
    w.plural = spec.plural.empty() ? index->plurals[id] : normalize_name(spec.plural);
    if (!spec.singular.empty()) check_not_a_name(id, w.singular, spec.singular, "singular");
    if (!spec.plural.empty()) check_not_a_name(id, w.plural, spec.plural, "plural");
    for (const auto& synonym : spec.synonyms) {
      w.synonyms.push_back(normalize_name(synonym));
      check_not_a_name(id, w.synonyms.back(), synonym, "synonym");
      w.synonym_plurals.push_back(plural_of(w.synonyms.back()));
    }
    word_count += 3 + 2 * spec.synonyms.size();
  }
  index->words.reserve(word_count);
  auto add_word = [&](const std::string& normalized, CategoryId id) {
    auto& ids = index->words[normalized];
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  };
  // In priority order, so that each word's list is already in find() order.
  for (const auto& [name, id] : index->names) add_word(name, id);
  for (CategoryId id = 0; id < n; ++id) {
    add_word(words[id].singular, id);
    add_word(words[id].plural, id);
  }
  for (CategoryId id = 0; id < n; ++id) {
    for (const auto& synonym : words[id].synonyms) add_word(synonym, id);
  }
  // Plurals of synonyms ("cupboard" -> "cupboards") come last, so they never shadow a word a
  // category declared.
  for (CategoryId id = 0; id < n; ++id) {
    for (const auto& plural : words[id].synonym_plurals) add_word(plural, id);
  }
  words.clear();

  auto order = topological_order(specs, index->parents, index->children);
  index->depths.assign(n, 0);
  for (CategoryId id : order) {
    for (CategoryId parent : index->parents[id]) {
      index->depths[id] = std::max(index->depths[id], index->depths[parent] + 1);
    }
  }

  // Post-order numbering of the spanning tree of primary parents.
  index->labels.assign(n, Label{});
  std::vector<std::vector<CategoryId>> tree_children(n);
  for (CategoryId id = 0; id < n; ++id) {
    if (!index->parents[id].empty()) tree_children[index->parents[id].front()].push_back(id);
  }
  std::uint32_t counter = 0;
  std::vector<std::pair<CategoryId, std::size_t>> stack;
  for (CategoryId root = 0; root < n; ++root) {
    if (!index->parents[root].empty()) continue;
    stack.emplace_back(root, 0);
    index->labels[root].low = counter;
    while (!stack.empty()) {
      auto& [at, next_child] = stack.back();
      if (next_child < tree_children[at].size()) {
        CategoryId child = tree_children[at][next_child++];
        index->labels[child].low = counter;
        stack.emplace_back(child, 0);
      } else {
        index->labels[at].post = counter++;
        stack.pop_back();
      }
    }
  }

  // Children before parents: each category's intervals are its tree interval merged with every
  // child's intervals that fall outside it.
  std::vector<Interval> gathered;
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    CategoryId id = *it;
    Label& label = index->labels[id];
    label.high = label.post;
    const Interval tree{label.low, label.post};
    gathered.clear();
    gathered.push_back(tree);
    for (CategoryId child : index->children[id]) {
      const Label& of_child = index->labels[child];
      auto add = [&](Interval interval) {
        if (interval.low < tree.low || interval.high > tree.high) gathered.push_back(interval);
      };
      add({of_child.low, of_child.high});
      for (auto e = of_child.extra_begin; e < of_child.extra_end; ++e) add(index->extra_intervals[e]);
    }
    std::sort(gathered.begin(), gathered.end(), [](Interval a, Interval b) { return a.low < b.low; });
    std::vector<Interval> merged;
    for (Interval interval : gathered) {
      if (!merged.empty() && interval.low <= merged.back().high + 1) {
        merged.back().high = std::max(merged.back().high, interval.high);
      } else {
        merged.push_back(interval);
      }
    }
    label.extra_begin = static_cast<std::uint32_t>(index->extra_intervals.size());
    for (Interval interval : merged) {
      if (interval.low <= label.post && label.post <= interval.high) {
        label.low = interval.low;
        label.high = interval.high;
      } else {
        index->extra_intervals.push_back(interval);
      }
    }
    label.extra_end = static_cast<std::uint32_t>(index->extra_intervals.size());
  }

  index->specs = std::move(specs);
  return KnowledgeBase(std::move(index));
}

KnowledgeBase KnowledgeBase::from_specs(std::vector<CategorySpec> specs) { return build(std::move(specs)); }

KnowledgeBase KnowledgeBase::extended(std::vector<CategorySpec> specs) const {
  auto all = index_->specs;
  all.insert(all.end(), std::make_move_iterator(specs.begin()), std::make_move_iterator(specs.end()));
  return build(std::move(all));
}

KnowledgeBase KnowledgeBase::load(const std::vector<std::filesystem::path>& files) {
  return KnowledgeBase().extended(files);
}

KnowledgeBase KnowledgeBase::extended(const std::vector<std::filesystem::path>& files) const {
  std::vector<CategorySpec> more;
  for (const auto& file : files) {
    auto specs = read_knowledge_file(file);
    more.insert(more.end(), std::make_move_iterator(specs.begin()), std::make_move_iterator(specs.end()));
  }
  return extended(std::move(more));
}

KnowledgeBase KnowledgeBase::load_from_string(std::string_view yaml, std::string_view file_name) {
  return build(parse_knowledge_yaml(yaml, file_name));
}

KnowledgeBase KnowledgeBase::load_default() {
  auto folder = data_dir() / "knowledge";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw LoadError({folder.string()}, "the default knowledge folder does not exist (set ERRAND_DATA?)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return load(files);
}

// ---- lookups ---------------------------------------------------------------------------------

namespace {
void check_id(CategoryId id, std::size_t size) {
  if (id >= size) throw std::out_of_range("category id " + std::to_string(id) + " is out of range");
}
}  // namespace

std::optional<CategoryId> KnowledgeBase::find(std::string_view word) const {
  auto found = index_->words.find(normalize_name(word));
  if (found == index_->words.end()) return std::nullopt;
  return found->second.front();
}

std::vector<CategoryId> KnowledgeBase::find_all(std::string_view word) const {
  auto found = index_->words.find(normalize_name(word));
  if (found == index_->words.end()) return {};
  return found->second;
}

std::optional<CategoryId> KnowledgeBase::find_by_name(std::string_view name) const {
  auto found = index_->names.find(normalize_name(name));
  if (found == index_->names.end()) return std::nullopt;
  return found->second;
}

std::size_t KnowledgeBase::size() const { return index_->specs.size(); }

const std::string& KnowledgeBase::name(CategoryId id) const {
  check_id(id, size());
  return index_->specs[id].name;
}
const std::string& KnowledgeBase::singular(CategoryId id) const {
  check_id(id, size());
  return index_->singulars[id];
}
const std::string& KnowledgeBase::plural(CategoryId id) const {
  check_id(id, size());
  return index_->plurals[id];
}
const std::vector<std::string>& KnowledgeBase::synonyms(CategoryId id) const {
  check_id(id, size());
  return index_->specs[id].synonyms;
}
const SourceLocation& KnowledgeBase::where(CategoryId id) const {
  check_id(id, size());
  return index_->specs[id].where;
}

std::vector<CategoryId> KnowledgeBase::parents(CategoryId id) const {
  check_id(id, size());
  return index_->parents[id];
}
std::vector<CategoryId> KnowledgeBase::children(CategoryId id) const {
  check_id(id, size());
  return index_->children[id];
}

namespace {
// Breadth-first over one direction of links, without the start.
std::vector<CategoryId> reachable(CategoryId start, const std::vector<std::vector<CategoryId>>& links) {
  std::vector<CategoryId> found;
  std::unordered_set<CategoryId> seen{start};
  std::vector<CategoryId> frontier{start};
  for (std::size_t next = 0; next < frontier.size(); ++next) {
    for (CategoryId linked : links[frontier[next]]) {
      if (seen.insert(linked).second) {
        frontier.push_back(linked);
        found.push_back(linked);
      }
    }
  }
  return found;
}
}  // namespace

std::vector<CategoryId> KnowledgeBase::ancestors(CategoryId id) const {
  check_id(id, size());
  return reachable(id, index_->parents);
}
std::vector<CategoryId> KnowledgeBase::descendants(CategoryId id) const {
  check_id(id, size());
  return reachable(id, index_->children);
}

std::vector<CategoryId> KnowledgeBase::roots() const {
  std::vector<CategoryId> found;
  for (CategoryId id = 0; id < size(); ++id) {
    if (index_->parents[id].empty()) found.push_back(id);
  }
  return found;
}

std::size_t KnowledgeBase::depth(CategoryId id) const {
  check_id(id, size());
  return index_->depths[id];
}

bool KnowledgeBase::is_a(CategoryId a, CategoryId b) const {
  const auto& labels = index_->labels;
  if (a >= labels.size() || b >= labels.size()) check_id(std::max(a, b), labels.size());
  const std::uint32_t post = labels[a].post;
  const Label& of_b = labels[b];
  if (post >= of_b.low && post <= of_b.high) return true;
  if (of_b.extra_begin == of_b.extra_end) return false;
  auto begin = index_->extra_intervals.begin() + of_b.extra_begin;
  auto end = index_->extra_intervals.begin() + of_b.extra_end;
  auto after = std::upper_bound(begin, end, post, [](std::uint32_t p, Interval i) { return p < i.low; });
  return after != begin && post <= std::prev(after)->high;
}

bool KnowledgeBase::is_a(std::string_view a, std::string_view b) const {
  auto id_a = find(a);
  auto id_b = find(b);
  return id_a && id_b && is_a(*id_a, *id_b);
}

bool KnowledgeBase::related(CategoryId a, CategoryId b) const { return is_a(a, b) || is_a(b, a); }

std::vector<CategoryId> KnowledgeBase::lowest_common_ancestors(CategoryId a, CategoryId b) const {
  check_id(a, size());
  check_id(b, size());
  auto of_a = ancestors(a);
  of_a.push_back(a);
  std::unordered_set<CategoryId> common;
  for (CategoryId candidate : of_a) {
    if (is_a(b, candidate)) common.insert(candidate);
  }
  // A common ancestor is lowest when none of its children is common too: any common
  // descendant of it would be reached through one of its children, which would then be common.
  std::vector<CategoryId> lowest;
  for (CategoryId candidate : common) {
    const auto& kids = index_->children[candidate];
    if (std::none_of(kids.begin(), kids.end(), [&](CategoryId kid) { return common.count(kid) > 0; })) {
      lowest.push_back(candidate);
    }
  }
  std::sort(lowest.begin(), lowest.end(), [&](CategoryId x, CategoryId y) {
    if (index_->depths[x] != index_->depths[y]) return index_->depths[x] > index_->depths[y];
    return x < y;
  });
  return lowest;
}

// ---- properties ------------------------------------------------------------------------------

namespace {
// Calls visit(id) for the category and its ancestors, depth first, parents in declared order,
// each once, until visit returns true.
template <typename Visit>
void walk_up(CategoryId start, const std::vector<std::vector<CategoryId>>& parents, Visit visit) {
  std::vector<CategoryId> stack{start};
  std::unordered_set<CategoryId> seen;
  while (!stack.empty()) {
    CategoryId at = stack.back();
    stack.pop_back();
    if (!seen.insert(at).second) continue;
    if (visit(at)) return;
    const auto& up = parents[at];
    for (auto it = up.rbegin(); it != up.rend(); ++it) stack.push_back(*it);
  }
}
}  // namespace

std::optional<CategoryId> KnowledgeBase::property_owner(CategoryId id, std::string_view key) const {
  check_id(id, size());
  std::optional<CategoryId> owner;
  const std::string wanted(key);
  walk_up(id, index_->parents, [&](CategoryId at) {
    if (index_->specs[at].properties.count(wanted) == 0) return false;
    owner = at;
    return true;
  });
  return owner;
}

const PropertyValue* KnowledgeBase::property(CategoryId id, std::string_view key) const {
  auto owner = property_owner(id, key);
  if (!owner) return nullptr;
  return &index_->specs[*owner].properties.find(std::string(key))->second;
}

const std::map<std::string, PropertyValue>& KnowledgeBase::own_properties(CategoryId id) const {
  check_id(id, size());
  return index_->specs[id].properties;
}

std::map<std::string, PropertyValue> KnowledgeBase::properties(CategoryId id) const {
  check_id(id, size());
  std::map<std::string, PropertyValue> resolved;
  walk_up(id, index_->parents, [&](CategoryId at) {
    for (const auto& [key, value] : index_->specs[at].properties) resolved.emplace(key, value);
    return false;
  });
  return resolved;
}

std::vector<std::string> KnowledgeBase::usual_places(CategoryId id) const {
  const auto* value = property(id, usual_places_key);
  if (value == nullptr) return {};
  if (const auto* places = std::get_if<std::vector<std::string>>(value)) return *places;
  return {};
}

KnowledgeBase::IndexStats KnowledgeBase::index_stats() const {
  return {index_->extra_intervals.size(), index_->words.size()};
}

const CategorySpec& KnowledgeBase::spec(CategoryId id) const {
  check_id(id, size());
  return index_->specs[id];
}

std::vector<CategorySpec> KnowledgeBase::specs() const { return index_->specs; }

}  // namespace errand::knowledge
