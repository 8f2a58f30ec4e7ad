#pragma once
// Reading YAML with errors that name the file and line (private to errand_world).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/error.hpp"
#include "errand/common/utf8.hpp"
#include "errand/common/yaml_location.hpp"

namespace errand::world::detail {

inline SourceLocation where(const YAML::Mark& mark, const std::string& file) { return yaml_location(file, mark); }
inline SourceLocation where(const YAML::Node& node, const std::string& file) { return yaml_location(file, node); }

[[noreturn]] inline void fail(const YAML::Node& node, const std::string& file, const std::string& reason) {
  throw LoadError(where(node, file), reason);
}

// YAML files are UTF-8; other bytes would be changed to U+FFFD when errand writes the file
// back, so they are refused where they are.
inline void require_utf8(std::string_view text, const std::string& file) {
  if (auto bad = first_invalid_utf8(text); bad != text.size()) {
    throw LoadError({file, line_of_offset(text, bad), 0}, "the file is not valid UTF-8");
  }
}

// Every scalar of a document must be text errand can write back (an escape such as "\ufffe"
// makes one it cannot): refused where it stands. Aliases share nodes, so a small file can name
// one node very many times: `budget` bounds the visits (by the file's size), in bounded time.
inline void require_writable_scalars(const YAML::Node& node, const std::string& file, std::size_t& budget) {
  if (budget == 0) throw LoadError(where(node.Mark(), file), "the file's aliases repeat its nodes too often");
  --budget;
  if (node.IsScalar()) {
    if (first_unwritable_character(node.Scalar()) != node.Scalar().size())
      throw LoadError(where(node.Mark(), file),
                      "the text holds a character errand cannot write back (not UTF-8, or a Unicode noncharacter)");
    return;
  }
  if (node.IsSequence()) {
    for (const auto& item : node) require_writable_scalars(item, file, budget);
  } else if (node.IsMap()) {
    for (const auto& item : node) {
      require_writable_scalars(item.first, file, budget);
      require_writable_scalars(item.second, file, budget);
    }
  }
}

// Parses one document; syntax errors become LoadErrors.
inline YAML::Node parse_document(std::string_view text, const std::string& file) {
  require_utf8(text, file);
  YAML::Node document;
  try {
    document = YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    throw LoadError(where(error.mark, file), error.msg);
  }
  std::size_t budget = 16 * text.size() + 64;
  require_writable_scalars(document, file, budget);
  return document;
}

// Reads a mapping's fields with the mapping's own position in errors about missing keys.
class Fields {
 public:
  Fields(const YAML::Node& node, const std::string& file, std::string what)
      : node_(node), file_(file), what_(std::move(what)) {
    if (!node_.IsMap()) fail(node_, file_, what_ + " must be a mapping");
  }

  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] bool has(const char* key) const { return static_cast<bool>(node_[key]); }
  [[nodiscard]] YAML::Node get(const char* key) const { return node_[key]; }

  [[nodiscard]] YAML::Node required(const char* key) const {
    YAML::Node value = node_[key];
    if (!value || value.IsNull()) fail(node_, file_, what_ + " needs '" + key + "'");
    return value;
  }

  [[nodiscard]] std::string string(const char* key, const std::string& fallback = {}) const {
    YAML::Node value = node_[key];
    if (!value || value.IsNull()) return fallback;
    return scalar(value, key);
  }
  [[nodiscard]] std::string required_string(const char* key) const {
    std::string value = scalar(required(key), key);
    if (value.empty()) fail(node_[key], file_, "'" + std::string(key) + "' of " + what_ + " is empty");
    return value;
  }

  [[nodiscard]] double number(const YAML::Node& value, const char* key) const {
    double number = 0.0;
    if (!value.IsScalar() || !YAML::convert<double>::decode(value, number) || !std::isfinite(number)) {
      fail(value, file_, "'" + std::string(key) + "' of " + what_ + " must be a finite number");
    }
    return number;
  }
  [[nodiscard]] double required_number(const char* key) const { return number(required(key), key); }
  [[nodiscard]] std::optional<double> optional_number(const char* key) const {
    YAML::Node value = node_[key];
    if (!value || value.IsNull()) return std::nullopt;
    return number(value, key);
  }

  [[nodiscard]] bool boolean(const char* key, bool fallback) const {
    YAML::Node value = node_[key];
    if (!value || value.IsNull()) return fallback;
    bool result = false;
    if (value.IsScalar() && YAML::convert<bool>::decode(value, result)) return result;
    int number = 0;
    if (value.IsScalar() && YAML::convert<int>::decode(value, number) && (number == 0 || number == 1)) {
      return number == 1;
    }
    fail(value, file_, "'" + std::string(key) + "' of " + what_ + " must be true or false");
  }

  [[nodiscard]] std::vector<std::string> strings(const char* key) const {
    std::vector<std::string> result;
    YAML::Node value = node_[key];
    if (!value || value.IsNull()) return result;
    if (value.IsScalar()) return {scalar(value, key)};
    if (!value.IsSequence()) fail(value, file_, "'" + std::string(key) + "' of " + what_ + " must be a list of words");
    for (const auto& item : value) result.push_back(scalar(item, key));
    return result;
  }

  [[nodiscard]] std::string scalar(const YAML::Node& value, const char* key) const {
    if (!value.IsScalar()) fail(value, file_, "'" + std::string(key) + "' of " + what_ + " must be a single value");
    const std::string& text = value.Scalar();
    // Control characters (say, from "\0" escapes) have no place in names and would not survive.
    for (char c : text) {
      auto byte = static_cast<unsigned char>(c);
      if ((byte < 0x20 && c != '\t' && c != '\n' && c != '\r') || byte == 0x7f) {
        fail(value, file_, "'" + std::string(key) + "' of " + what_ + " contains a control character");
      }
    }
    return text;
  }

  // Rejects keys the format does not know, so that typos do not pass silently.
  void only(std::initializer_list<std::string_view> known) const {
    for (const auto& entry : node_) {
      if (!entry.first.IsScalar()) fail(entry.first, file_, "keys of " + what_ + " must be words");
      const std::string& key = entry.first.Scalar();
      bool found = false;
      for (std::string_view k : known) found = found || k == key;
      if (!found) fail(entry.first, file_, "unknown field '" + key + "' in " + what_);
    }
  }

 private:
  YAML::Node node_;
  const std::string& file_;
  std::string what_;
};

}  // namespace errand::world::detail
