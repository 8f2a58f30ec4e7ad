#pragma once
// Levenshtein distance between two sequences: the fewest insertions, deletions and
// substitutions that turn one into the other. errand uses it on the letters of a word (a
// misheard name, errand::language's fuzzy words) and on the words of a sentence (the word error
// rate of `eval listen`).
//
//   errand::edit_distance(std::string_view("kitten"), std::string_view("sitting"))  // 3
//   errand::edit_distance(reference_words, heard_words)                             // word errors

#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <cstddef>
#include <limits>

namespace errand {

// With a limit, any distance above it is returned as limit + 1, and the work stops as soon as
// that is certain (the fuzzy matcher compares one word with thousands). Rows of up to 64
// elements stay on the stack.
template <typename Sequence>
[[nodiscard]] std::size_t edit_distance(const Sequence& a, const Sequence& b,
                                        std::size_t limit = std::numeric_limits<std::size_t>::max() - 1) {
  const auto& shorter = a.size() <= b.size() ? a : b;
  const auto& longer = a.size() <= b.size() ? b : a;
  if (longer.size() - shorter.size() > limit) return limit + 1;
  const std::size_t width = shorter.size() + 1;
  boost::container::small_vector<std::size_t, 2 * 65> rows(2 * width);
  std::size_t* previous = rows.data();
  std::size_t* current = rows.data() + width;
  for (std::size_t i = 0; i < width; ++i) previous[i] = i;
  for (std::size_t j = 1; j <= longer.size(); ++j) {
    current[0] = j;
    std::size_t row_best = current[0];
    for (std::size_t i = 1; i <= shorter.size(); ++i) {
      const std::size_t cost = shorter[i - 1] == longer[j - 1] ? 0 : 1;
      current[i] = std::min({previous[i] + 1, current[i - 1] + 1, previous[i - 1] + cost});
      row_best = std::min(row_best, current[i]);
    }
    if (row_best > limit) return limit + 1;
    std::swap(previous, current);
  }
  return previous[shorter.size()];
}

}  // namespace errand
