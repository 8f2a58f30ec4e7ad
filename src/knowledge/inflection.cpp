#include "errand/knowledge/inflection.hpp"

#include <array>
#include <utility>

namespace errand::knowledge {

namespace {

// Household and everyday nouns whose plural no suffix rule produces.
constexpr std::array<std::pair<std::string_view, std::string_view>, 24> irregular_plurals{{
    {"person", "people"},   {"man", "men"},         {"woman", "women"},   {"child", "children"},
    {"foot", "feet"},       {"tooth", "teeth"},     {"mouse", "mice"},    {"goose", "geese"},
    {"shelf", "shelves"},   {"knife", "knives"},    {"leaf", "leaves"},   {"loaf", "loaves"},
    {"half", "halves"},     {"wife", "wives"},      {"life", "lives"},    {"wolf", "wolves"},
    {"thief", "thieves"},   {"scarf", "scarves"},   {"fish", "fish"},     {"sheep", "sheep"},
    {"cutlery", "cutlery"}, {"furniture", "furniture"}, {"luggage", "luggage"}, {"potato", "potatoes"},
}};

bool is_vowel(char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; }

bool ends_with(std::string_view word, std::string_view suffix) {
  return word.size() >= suffix.size() && word.substr(word.size() - suffix.size()) == suffix;
}

std::string plural_of_word(std::string_view word) {
  for (const auto& [singular, plural] : irregular_plurals) {
    if (word == singular) return std::string(plural);
  }
  std::string out(word);
  if (ends_with(word, "s") || ends_with(word, "x") || ends_with(word, "z") || ends_with(word, "ch") ||
      ends_with(word, "sh")) {
    return out + "es";
  }
  if (word.size() >= 2 && word.back() == 'y' && !is_vowel(word[word.size() - 2])) {
    out.pop_back();
    return out + "ies";
  }
  return out + "s";
}

}  // namespace

std::string plural_of(std::string_view singular) {
  auto last_space = singular.find_last_of(' ');
  if (last_space == std::string_view::npos) return plural_of_word(singular);
  return std::string(singular.substr(0, last_space + 1)) + plural_of_word(singular.substr(last_space + 1));
}

}  // namespace errand::knowledge
