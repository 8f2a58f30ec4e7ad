#pragma once
// UTF-8 validation, in one place for every errand loader: errand writes knowledge and world files
// back, and bytes that are not UTF-8 would come back altered (U+FFFD), so they are refused when
// loading, where they are.

#include <cstddef>
#include <string_view>

namespace errand {

// The offset of the first byte that does not start a valid UTF-8 sequence (overlong forms,
// surrogates and code points above U+10FFFF are invalid), or text.size() when all is valid.
inline std::size_t first_invalid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80) {
      ++i;
      continue;
    }
    std::size_t length = 0;
    char32_t code = 0;
    char32_t minimum = 0;
    if ((byte & 0xE0) == 0xC0) {
      length = 2, code = byte & 0x1F, minimum = 0x80;
    } else if ((byte & 0xF0) == 0xE0) {
      length = 3, code = byte & 0x0F, minimum = 0x800;
    } else if ((byte & 0xF8) == 0xF0) {
      length = 4, code = byte & 0x07, minimum = 0x10000;
    } else {
      return i;
    }
    if (i + length > text.size()) return i;
    for (std::size_t k = 1; k < length; ++k) {
      auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xC0) != 0x80) return i;
      code = (code << 6) | (next & 0x3F);
    }
    if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return i;
    i += length;
  }
  return text.size();
}

inline bool is_valid_utf8(std::string_view text) { return first_invalid_utf8(text) == text.size(); }

// The offset of the first character errand could not write back into a YAML file as it is: bytes
// that are not UTF-8, or a Unicode noncharacter (U+FDD0..U+FDEF, U+FFFE and U+FFFF of every
// plane), which yaml-cpp's emitter replaces by U+FFFD. A YAML escape ("\ufffe") can put one into
// a name; text.size() when there is none.
inline std::size_t first_unwritable_character(std::string_view text) {
  std::size_t bad = first_invalid_utf8(text);
  for (std::size_t i = 0; i + 2 < bad; ++i) {
    auto b0 = static_cast<unsigned char>(text[i]), b1 = static_cast<unsigned char>(text[i + 1]),
         b2 = static_cast<unsigned char>(text[i + 2]);
    if (b0 == 0xEF && b1 == 0xB7 && b2 >= 0x90 && b2 <= 0xAF) return i;  // U+FDD0..U+FDEF
    if (b0 == 0xEF && b1 == 0xBF && (b2 == 0xBE || b2 == 0xBF)) return i;  // U+FFFE, U+FFFF
    if (i + 3 < bad && b0 >= 0xF0 && (b1 & 0x0F) == 0x0F && b2 == 0xBF) {  // U+xFFFE, U+xFFFF
      auto b3 = static_cast<unsigned char>(text[i + 3]);
      if (b3 == 0xBE || b3 == 0xBF) return i;
    }
  }
  return bad;
}

// The 1-based line of a byte offset.
inline std::size_t line_of_offset(std::string_view text, std::size_t offset) {
  std::size_t line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

}  // namespace errand
