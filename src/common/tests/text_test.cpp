#include "errand/common/text.hpp"

#include <gtest/gtest.h>

namespace errand {
namespace {

TEST(NormalizeName, TreatsUnderscoreDashAndSpaceAlike) {
  EXPECT_EQ(normalize_name("Hand_Towel"), "hand towel");
  EXPECT_EQ(normalize_name("  t-shirt  "), "t shirt");
  EXPECT_EQ(normalize_name("living   room"), "living room");
  EXPECT_EQ(normalize_name(""), "");
  EXPECT_EQ(normalize_name("__"), "");
}

TEST(SameName, MatchesNormalizedForms) {
  EXPECT_TRUE(same_name("hand_towel", "Hand Towel"));
  EXPECT_TRUE(same_name("t-shirt", "t  shirt"));
  EXPECT_TRUE(same_name(" kitchen ", "kitchen"));
  EXPECT_FALSE(same_name("handtowel", "hand towel"));
  EXPECT_FALSE(same_name("kitchen", "kitchens"));
  EXPECT_FALSE(same_name("", "a"));
  EXPECT_TRUE(same_name("", "  "));
}

TEST(SplitWords, DropsEmptyPieces) {
  auto words = split_words("  go to\tthe  kitchen ");
  ASSERT_EQ(words.size(), 4u);
  EXPECT_EQ(words[0], "go");
  EXPECT_EQ(words[3], "kitchen");
}

}  // namespace
TEST(Text, NonBlankLinesAreTrimmedAndBlankOnesLeftOut) {
  EXPECT_EQ(errand::non_blank_lines("go to the kitchen\n\n  say hello \r\n"),
            (std::vector<std::string>{"go to the kitchen", "say hello"}));
  EXPECT_TRUE(errand::non_blank_lines(" \n\t").empty());
  EXPECT_EQ(errand::non_blank_lines("one"), (std::vector<std::string>{"one"}));
}

}  // namespace errand
