// Levenshtein distance on letters and on words, and the limit past which it stops counting.
#include "errand/common/edit_distance.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace errand {
namespace {

using namespace std::string_view_literals;

TEST(EditDistance, CountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("kitten"sv, "sitting"sv), 3U);
  EXPECT_EQ(edit_distance("sitting"sv, "kitten"sv), 3U) << "either way round";
  EXPECT_EQ(edit_distance("sponge"sv, "sponge"sv), 0U);
  EXPECT_EQ(edit_distance(""sv, "cup"sv), 3U);
  EXPECT_EQ(edit_distance("flaw"sv, "lawn"sv), 2U);
}

TEST(EditDistance, PastTheLimitItSaysOnlyLimitPlusOne) {
  EXPECT_EQ(edit_distance("kitten"sv, "sitting"sv, 5), 3U);
  EXPECT_EQ(edit_distance("kitten"sv, "sitting"sv, 1), 2U);
  EXPECT_EQ(edit_distance("cup"sv, "cupboard"sv, 2), 3U) << "lengths alone exceed the limit";
  EXPECT_EQ(edit_distance("cup"sv, "cub"sv, 1), 1U) << "at the limit is within it";
}

TEST(EditDistance, WordsOfASentenceAreASequenceToo) {
  const std::vector<std::string> said{"go", "to", "the", "kitchen"};
  EXPECT_EQ(edit_distance(said, std::vector<std::string>{"go", "to", "kitchen"}), 1U);
  EXPECT_EQ(edit_distance(said, std::vector<std::string>{"go", "to", "the", "chicken", "now"}), 2U);
  EXPECT_EQ(edit_distance(said, std::vector<std::string>{}), 4U);
  // Longer than the 64 elements kept on the stack.
  const std::string long_a(100, 'a'), long_b = std::string(99, 'a') + "b";
  EXPECT_EQ(edit_distance(std::string_view(long_a), std::string_view(long_b)), 1U);
}

}  // namespace
}  // namespace errand
