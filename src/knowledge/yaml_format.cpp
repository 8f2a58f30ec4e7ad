// Reading and writing errand's knowledge YAML (docs/knowledge-format.md).
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "errand/common/atomic_file.hpp"
#include "errand/common/yaml_text.hpp"
#include "errand/knowledge/knowledge_base.hpp"
#include "errand/common/utf8.hpp"
#include "errand/common/yaml_location.hpp"

namespace errand::knowledge {

namespace {

// What a plain (unquoted) scalar means: true/false, an integer, a finite number, else text.
PropertyValue plain_scalar_value(const std::string& text) {
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  const char* begin = text.data();
  const char* end = begin + text.size();
  std::int64_t integer = 0;
  if (auto [ptr, error] = std::from_chars(begin, end, integer); error == std::errc() && ptr == end && !text.empty()) {
    return integer;
  }
  double number = 0;
  if (auto [ptr, error] = std::from_chars(begin, end, number); error == std::errc() && ptr == end && !text.empty() &&
                                                                std::isfinite(number)) {
    return number;
  }
  return text;
}

// The document as a flat tree, built from yaml-cpp's parser events. This is about twice as fast
// as YAML::Load for large files (no shared node graph to build and free), keeps every node's
// position, and turns an alias into a second reference to the anchored node instead of a copy.
class Document : public YAML::EventHandler {
 public:
  enum class Kind : std::uint8_t { null, scalar, sequence, map };
  struct Node {
    Kind kind = Kind::null;
    YAML::Mark mark;
    std::string tag;
    std::string text;                 // scalars
    std::vector<std::uint32_t> items; // sequences; maps as key, value, key, value, ...
  };
  static constexpr std::uint32_t none = 0xffffffffu;

  [[nodiscard]] const Node& at(std::uint32_t id) const { return nodes_[id]; }
  [[nodiscard]] std::uint32_t root() const { return root_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { add(Kind::null, mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto found = anchors_.find(anchor);
    if (found == anchors_.end()) throw YAML::ParserException(mark, "unknown alias");
    attach(found->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor, const std::string& value) override {
    // An escape ("\ufffe") can make text errand could not write back as it is: refused here.
    if (first_unwritable_character(value) != value.size())
      throw YAML::ParserException(mark, "the text holds a character errand cannot write back (not UTF-8, or a Unicode noncharacter)");
    auto id = add(Kind::scalar, mark, anchor);
    nodes_[id].tag = tag;
    nodes_[id].text = value;
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open_.push_back(add(Kind::sequence, mark, anchor));
    nodes_[open_.back()].tag = tag;
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open_.push_back(add(Kind::map, mark, anchor));
    nodes_[open_.back()].tag = tag;
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  std::uint32_t add(Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    auto id = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node{kind, mark, {}, {}, {}});
    if (anchor != YAML::NullAnchor) anchors_[anchor] = id;
    attach(id);
    return id;
  }
  void attach(std::uint32_t id) {
    if (!open_.empty()) {
      nodes_[open_.back()].items.push_back(id);
    } else if (root_ == none) {
      root_ = id;
    }
  }

  std::vector<Node> nodes_;
  std::vector<std::uint32_t> open_;
  std::unordered_map<YAML::anchor_t, std::uint32_t> anchors_;
  std::uint32_t root_ = none;
};

using Kind = Document::Kind;
using NodeId = std::uint32_t;

// One key: value of a mapping. A missing value has no position of its own (yaml-cpp marks it
// where the next token starts), so errors about it point at the key.
struct Entry {
  std::string key;
  NodeId key_node;
  NodeId value;
};

class Reader {
 public:
  // text_budget: how many strings the reader may take out of the document. Aliases let a small
  // file repeat one long list many times; the budget (the file's size) stops that from
  // exhausting memory, since without aliases no file holds more strings than bytes.
  Reader(const Document& document, std::string file, std::size_t text_budget)
      : doc_(document), file_(std::move(file)), budget_(text_budget) {}

  std::vector<CategorySpec> read_document() {
    std::vector<CategorySpec> specs;
    NodeId root = doc_.root();
    if (root == Document::none || node(root).kind == Kind::null) return specs;  // an empty file declares nothing
    if (node(root).kind != Kind::map) fail(root, "expected a mapping with a 'categories' list at the top");
    for (const auto& [key, key_node, value] : entries(root, {"version", "categories"})) {
      if (key == "version") {
        if (scalar(value, "version", key_node) != "1") fail(value, "unsupported knowledge format version (errand reads 1)");
      } else if (node(value).kind != Kind::null) {
        if (node(value).kind != Kind::sequence) fail(value, "'categories' must be a list of categories");
        specs.reserve(node(value).items.size());
        for (NodeId item : node(value).items) specs.push_back(read_category(item));
      }
    }
    return specs;
  }

 private:
  const Document::Node& node(NodeId id) const { return doc_.at(id); }

  [[noreturn]] void fail(NodeId at, const std::string& reason) const { throw LoadError(where(at), reason); }

  SourceLocation where(NodeId id) const {
    return yaml_location(file_, node(id).mark);
  }

  const std::string& take(NodeId id) {
    if (budget_ == 0) fail(id, "aliases repeat more text than the file holds; write the repeated parts out");
    --budget_;
    return node(id).text;
  }

  // The entries of a mapping, rejecting unknown (when known is not empty) and repeated keys.
  std::vector<Entry> entries(NodeId map, std::initializer_list<std::string_view> known, const char* what = "key") {
    std::vector<Entry> found;
    std::unordered_set<std::string> seen;  // only for large mappings; small ones are searched
    const auto& items = node(map).items;
    for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
      std::string key = scalar(items[i], what);
      if (known.size() > 0 && std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(items[i], "unknown key '" + key + "' (expected one of: " + list + ")");
      }
      bool repeated = items.size() <= 16 ? std::any_of(found.begin(), found.end(), [&](const Entry& e) { return e.key == key; })
                                         : !seen.insert(key).second;
      if (repeated) fail(items[i], std::string(known.size() > 0 ? "key" : "property") + " '" + key + "' is given twice");
      found.push_back({key, items[i], items[i + 1]});
    }
    return found;
  }

  std::string scalar(NodeId id, const std::string& what, NodeId owner) {
    if (node(id).kind == Kind::null) fail(owner, what + " has no value");
    return scalar(id, what);
  }
  std::string scalar(NodeId id, const std::string& what) {
    if (node(id).kind == Kind::null) fail(id, what + " has no value");
    if (node(id).kind != Kind::scalar) fail(id, what + " must be a single word or phrase, not a list or mapping");
    return take(id);
  }

  // A list of strings; a single scalar counts as a list of one.
  std::vector<std::string> strings(NodeId id, const std::string& what) {
    std::vector<std::string> list;
    const auto& n = node(id);
    if (n.kind == Kind::null) return list;
    if (n.kind == Kind::scalar) {
      list.push_back(take(id));
      return list;
    }
    if (n.kind != Kind::sequence) fail(id, what + " must be a list of strings");
    list.reserve(n.items.size());
    for (NodeId item : n.items) {
      if (node(item).kind != Kind::scalar) fail(node(item).kind == Kind::null ? id : item, what + " must be a list of strings");
      list.push_back(take(item));
    }
    return list;
  }

  CategorySpec read_category(NodeId id) {
    if (node(id).kind != Kind::map) fail(id, "a category must be a mapping with at least a 'name'");
    CategorySpec spec;
    spec.where = where(id);
    bool named = false;
    for (const auto& [key, key_node, value] :
         entries(id, {"name", "singular", "plural", "synonyms", "parents", "properties"})) {
      if (key == "name") {
        spec.name = scalar(value, "name", key_node);
        named = true;
      } else if (key == "singular") {
        spec.singular = scalar(value, "singular", key_node);
      } else if (key == "plural") {
        spec.plural = scalar(value, "plural", key_node);
      } else if (key == "synonyms") {
        spec.synonyms = unique(strings(value, "synonyms"));
      } else if (key == "parents") {
        spec.parents = unique(strings(value, "parents"));
      } else if (node(value).kind != Kind::null) {
        if (node(value).kind != Kind::map) fail(value, "'properties' must be a mapping of key: value");
        for (const auto& [pkey, pkey_node, pvalue] : entries(value, {}, "property key")) {
          if (node(pvalue).kind == Kind::null) fail(pkey_node, "property '" + pkey + "' has no value");
          spec.properties.emplace(pkey, property_value(pvalue, pkey));
        }
      }
    }
    if (!named) fail(id, "category without a 'name'");
    return spec;
  }

  static std::vector<std::string> unique(std::vector<std::string> words) {
    std::vector<std::string> kept;
    kept.reserve(words.size());
    for (auto& word : words) {
      if (std::find(kept.begin(), kept.end(), word) == kept.end()) kept.push_back(std::move(word));
    }
    return kept;
  }

  PropertyValue property_value(NodeId id, const std::string& key) {
    const auto& n = node(id);
    if (n.kind == Kind::sequence) return strings(id, "property '" + key + "'");
    if (n.kind != Kind::scalar) fail(id, "property '" + key + "' must be a bool, number, string or list of strings");
    if (n.tag == "!" || n.tag == "tag:yaml.org,2002:str") return take(id);
    if (n.tag != "?" && !n.tag.empty()) fail(id, "property '" + key + "' has an unsupported tag '" + n.tag + "'");
    return plain_scalar_value(take(id));
  }

  const Document& doc_;
  std::string file_;
  std::size_t budget_;
};

}  // namespace

std::vector<CategorySpec> parse_knowledge_yaml(std::string_view yaml, std::string_view file_name) {
  if (auto bad = first_invalid_utf8(yaml); bad != yaml.size()) {
    auto before = yaml.substr(0, bad);
    auto line = static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n')) + 1;
    auto line_start = before.rfind('\n');
    auto column = bad - (line_start == std::string_view::npos ? 0 : line_start + 1) + 1;
    throw LoadError({std::string(file_name), line, column}, "not valid UTF-8 (knowledge files are UTF-8 text)");
  }
  Document document;
  try {
    std::istringstream in{std::string(yaml)};
    YAML::Parser parser(in);
    parser.HandleNextDocument(document);
  } catch (const YAML::Exception& error) {
    throw LoadError(yaml_location(std::string(file_name), error.mark), "not valid YAML: " + error.msg);
  }
  return Reader(document, std::string(file_name), yaml.size() + 64).read_document();
}

std::vector<CategorySpec> read_knowledge_file(const std::filesystem::path& file) {
  return parse_knowledge_yaml(read_file(file), file.string());
}

// ---- writing ---------------------------------------------------------------------------------

namespace {

// Strings are written plain when they read back as the same string, else double-quoted
// (yaml_text.hpp; typed: also when a plain scalar would read back as a number or a boolean).
void emit_string(YAML::Emitter& out, const std::string& text, bool typed) {
  bool quote = yaml_needs_quotes(text);
  if (!quote && typed) {
    auto back = plain_scalar_value(text);
    quote = !std::holds_alternative<std::string>(back);
  }
  if (quote) out << YAML::DoubleQuoted;
  out << text;
}

std::string number_text(double number) {
  char buffer[64];
  auto [ptr, error] = std::to_chars(buffer, buffer + sizeof buffer, number);
  std::string text(buffer, error == std::errc() ? ptr : buffer);
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";  // else it would read back as an integer
  return text;
}

void emit_strings(YAML::Emitter& out, const std::vector<std::string>& list) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const auto& item : list) emit_string(out, item, false);
  out << YAML::EndSeq;
}

void emit_value(YAML::Emitter& out, const PropertyValue& value) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          out << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          out << std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          out << number_text(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          emit_string(out, v, true);
        } else {
          emit_strings(out, v);
        }
      },
      value);
}

}  // namespace

std::string to_yaml(const std::vector<CategorySpec>& specs) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "version" << YAML::Value << 1;
  out << YAML::Key << "categories" << YAML::Value << YAML::BeginSeq;
  for (const auto& spec : specs) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value;
    emit_string(out, spec.name, false);
    if (!spec.singular.empty()) {
      out << YAML::Key << "singular" << YAML::Value;
      emit_string(out, spec.singular, false);
    }
    if (!spec.plural.empty()) {
      out << YAML::Key << "plural" << YAML::Value;
      emit_string(out, spec.plural, false);
    }
    if (!spec.synonyms.empty()) {
      out << YAML::Key << "synonyms" << YAML::Value;
      emit_strings(out, spec.synonyms);
    }
    if (!spec.parents.empty()) {
      out << YAML::Key << "parents" << YAML::Value;
      emit_strings(out, spec.parents);
    }
    if (!spec.properties.empty()) {
      out << YAML::Key << "properties" << YAML::Value << YAML::BeginMap;
      for (const auto& [key, value] : spec.properties) {
        out << YAML::Key;
        emit_string(out, key, false);
        out << YAML::Value;
        emit_value(out, value);
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string to_string(const PropertyValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          return std::to_string(v);
        } else if constexpr (std::is_same_v<T, double>) {
          return number_text(v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          return "\"" + v + "\"";
        } else {
          std::string text = "[";
          for (std::size_t i = 0; i < v.size(); ++i) text += (i == 0 ? "" : ", ") + v[i];
          return text + "]";
        }
      },
      value);
}

}  // namespace errand::knowledge
