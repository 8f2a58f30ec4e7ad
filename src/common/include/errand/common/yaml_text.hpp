#pragma once
// Writing text into YAML so that it reads back as the same text: one rule for every errand
// writer (map.yaml, semantic.yaml, the knowledge base). yaml-cpp's emitter writes some strings
// plain that do not survive a read: a trailing carriage return becomes part of the line break
// ("map.pgm\r" reads back as "map.pgm"), words such as "null" read back as nothing, and blanks
// at the edges are dropped. Those are written double-quoted, where yaml-cpp escapes them.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <string>
#include <string_view>

namespace errand {

// True when a plain scalar would not read back as `text`.
inline bool yaml_needs_quotes(std::string_view text) {
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") return true;
  auto blank = [](char c) { return c == ' ' || c == '\t'; };
  if (blank(text.front()) || blank(text.back())) return true;
  return std::any_of(text.begin(), text.end(), [](char c) {
    auto byte = static_cast<unsigned char>(c);
    return byte < 0x20 || byte == 0x7f;
  });
}

// Writes `text` plain where that reads back the same, else double-quoted.
inline YAML::Emitter& emit_yaml_text(YAML::Emitter& out, const std::string& text) {
  if (yaml_needs_quotes(text)) out << YAML::DoubleQuoted;
  return out << text;
}

}  // namespace errand
