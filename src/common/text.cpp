#include "errand/common/text.hpp"

#include <cctype>

namespace errand {

namespace {
bool is_separator(char c) {
  return c == '_' || c == '-' || std::isspace(static_cast<unsigned char>(c)) != 0;
}
char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }
}  // namespace

std::string normalize_name(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (char c : text) {
    if (is_separator(c)) {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += lower(c);
  }
  return out;
}

bool same_name(std::string_view a, std::string_view b) {
  // Walk both strings as normalize_name would emit them.
  std::size_t i = 0;
  std::size_t j = 0;
  auto next = [](std::string_view s, std::size_t& k, bool& started) -> int {
    bool space = false;
    while (k < s.size() && is_separator(s[k])) {
      space = true;
      ++k;
    }
    if (k == s.size()) return -1;  // trailing separators are dropped
    if (space && started) return ' ';
    started = true;
    return lower(s[k++]);
  };
  bool started_a = false;
  bool started_b = false;
  while (true) {
    std::size_t saved_i = i;
    std::size_t saved_j = j;
    int ca = next(a, i, started_a);
    int cb = next(b, j, started_b);
    if (ca != cb) return false;
    if (ca == -1) return true;
    // A space was emitted without consuming the following character: step back onto it.
    if (ca == ' ') {
      i = saved_i;
      j = saved_j;
      while (i < a.size() && is_separator(a[i])) ++i;
      while (j < b.size() && is_separator(b[j])) ++j;
    }
  }
}

std::vector<std::string> split_words(std::string_view text) {
  std::vector<std::string> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
    std::size_t start = i;
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) == 0) ++i;
    if (i > start) words.emplace_back(text.substr(start, i - start));
  }
  return words;
}

std::string to_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = lower(c);
  return out;
}

std::string_view trim(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start])) != 0) ++start;
  std::size_t end = text.size();
  while (end > start && std::isspace(static_cast<unsigned char>(text[end - 1])) != 0) --end;
  return text.substr(start, end - start);
}

std::vector<std::string> non_blank_lines(std::string_view text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    auto end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    if (auto line = trim(text.substr(start, end - start)); !line.empty()) lines.emplace_back(line);
    start = end + 1;
  }
  return lines;
}

}  // namespace errand
