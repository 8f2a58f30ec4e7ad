// Reading and writing errand's knowledge YAML (docs/knowledge-format.md).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "errand/common/atomic_file.hpp"
#include "errand/knowledge/knowledge_base.hpp"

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

// One key: value of a mapping. A missing value has no position of its own (yaml-cpp marks it
// where the next token starts), so errors about it point at the key.
struct Entry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::vector<CategorySpec> read_document(const YAML::Node& root) const {
    std::vector<CategorySpec> specs;
    if (!root.IsDefined() || root.IsNull()) return specs;  // an empty file declares nothing
    if (!root.IsMap()) fail(root, "expected a mapping with a 'categories' list at the top");
    for (const auto& [key, key_node, value] : entries(root, {"version", "categories"})) {
      if (key == "version") {
        if (scalar(value, "version", key_node) != "1") fail(value, "unsupported knowledge format version (errand reads 1)");
      } else if (!value.IsNull()) {
        if (!value.IsSequence()) fail(value, "'categories' must be a list of categories");
        for (const auto& item : value) specs.push_back(read_category(item));
      }
    }
    return specs;
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& reason) const {
    throw LoadError(where(at), reason);
  }

 private:
  SourceLocation where(const YAML::Node& node) const {
    auto mark = node.Mark();
    if (mark.is_null()) return {file_};
    return {file_, static_cast<std::size_t>(mark.line) + 1, static_cast<std::size_t>(mark.column) + 1};
  }

  // The entries of a mapping as (key, value), rejecting unknown and repeated keys.
  std::vector<Entry> entries(const YAML::Node& map, std::initializer_list<std::string_view> known) const {
    std::vector<Entry> found;
    std::set<std::string> seen;
    for (const auto& entry : map) {
      std::string key = scalar(entry.first, "key");
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        fail(entry.first, "unknown key '" + key + "' (expected one of: " + list + ")");
      }
      if (!seen.insert(key).second) fail(entry.first, "key '" + key + "' is given twice");
      found.push_back({key, entry.first, entry.second});
    }
    return found;
  }

  std::string scalar(const YAML::Node& node, const std::string& what, const YAML::Node& owner) const {
    if (node.IsNull()) fail(owner, what + " has no value");
    return scalar(node, what);
  }
  std::string scalar(const YAML::Node& node, const std::string& what) const {
    if (node.IsNull()) fail(node, what + " has no value");
    if (!node.IsScalar()) fail(node, what + " must be a single word or phrase, not a list or mapping");
    return node.Scalar();
  }

  // A list of strings; a single scalar counts as a list of one.
  std::vector<std::string> strings(const YAML::Node& node, const std::string& what) const {
    std::vector<std::string> list;
    if (node.IsNull()) return list;
    if (node.IsScalar()) {
      list.push_back(node.Scalar());
      return list;
    }
    if (!node.IsSequence()) fail(node, what + " must be a list of strings");
    for (const auto& item : node) {
      if (!item.IsScalar()) fail(item.IsNull() ? node : item, what + " must be a list of strings");
      list.push_back(item.Scalar());
    }
    return list;
  }

  CategorySpec read_category(const YAML::Node& node) const {
    if (!node.IsMap()) fail(node, "a category must be a mapping with at least a 'name'");
    CategorySpec spec;
    spec.where = where(node);
    bool named = false;
    for (const auto& [key, key_node, value] :
         entries(node, {"name", "singular", "plural", "synonyms", "parents", "properties"})) {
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
      } else if (!value.IsNull()) {
        if (!value.IsMap()) fail(value, "'properties' must be a mapping of key: value");
        for (const auto& [pkey, pkey_node, pvalue] : entries_any(value)) {
          if (pvalue.IsNull()) fail(pkey_node, "property '" + pkey + "' has no value");
          spec.properties.emplace(pkey, property_value(pvalue, pkey));
        }
      }
    }
    if (!named) fail(node, "category without a 'name'");
    return spec;
  }

  std::vector<Entry> entries_any(const YAML::Node& map) const {
    std::vector<Entry> found;
    std::set<std::string> seen;
    for (const auto& entry : map) {
      std::string key = scalar(entry.first, "property key");
      if (!seen.insert(key).second) fail(entry.first, "property '" + key + "' is given twice");
      found.push_back({key, entry.first, entry.second});
    }
    return found;
  }

  static std::vector<std::string> unique(std::vector<std::string> words) {
    std::vector<std::string> kept;
    for (auto& word : words) {
      if (std::find(kept.begin(), kept.end(), word) == kept.end()) kept.push_back(std::move(word));
    }
    return kept;
  }

  PropertyValue property_value(const YAML::Node& node, const std::string& key) const {
    if (node.IsNull()) fail(node, "property '" + key + "' has no value");
    if (node.IsSequence()) return strings(node, "property '" + key + "'");
    if (!node.IsScalar()) fail(node, "property '" + key + "' must be a bool, number, string or list of strings");
    const std::string& tag = node.Tag();
    if (tag == "!" || tag == "tag:yaml.org,2002:str") return node.Scalar();
    if (tag != "?" && !tag.empty()) fail(node, "property '" + key + "' has an unsupported tag '" + tag + "'");
    return plain_scalar_value(node.Scalar());
  }

  std::string file_;
};

}  // namespace

std::vector<CategorySpec> parse_knowledge_yaml(std::string_view yaml, std::string_view file_name) {
  Reader reader{std::string(file_name)};
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& error) {
    SourceLocation where{std::string(file_name)};
    if (!error.mark.is_null()) {
      where.line = static_cast<std::size_t>(error.mark.line) + 1;
      where.column = static_cast<std::size_t>(error.mark.column) + 1;
    }
    throw LoadError(where, "not valid YAML: " + error.msg);
  }
  try {
    return reader.read_document(root);
  } catch (const YAML::Exception& error) {
    // yaml-cpp reports conversion problems this way; keep the file name.
    throw LoadError({std::string(file_name)}, "unreadable YAML: " + error.msg);
  }
}

std::vector<CategorySpec> read_knowledge_file(const std::filesystem::path& file) {
  return parse_knowledge_yaml(read_file(file), file.string());
}

// ---- writing ---------------------------------------------------------------------------------

namespace {

bool reads_as_null(const std::string& text) {
  return text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL";
}

// Strings are written plain when they read back as the same string, else double-quoted.
void emit_string(YAML::Emitter& out, const std::string& text, bool typed) {
  bool quote = reads_as_null(text);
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
