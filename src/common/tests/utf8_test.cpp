// The one UTF-8 validator every loader uses: it must say "no" to each kind of bad sequence.

#include "errand/common/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace errand {
namespace {

TEST(Utf8, AcceptsTextInEveryLength) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("kitchen"));
  EXPECT_TRUE(is_valid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x8D\xB5"));
}

TEST(Utf8, RefusesBadSequencesAndSaysWhere) {
  EXPECT_EQ(first_invalid_utf8("ab\xFFz"), 2u);           // never a lead byte
  EXPECT_EQ(first_invalid_utf8("ab\xC3"), 2u);            // cut short
  EXPECT_EQ(first_invalid_utf8("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(first_invalid_utf8("x\xED\xA0\x80"), 1u);     // a surrogate
  EXPECT_EQ(first_invalid_utf8("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("\xE2\x28\xA1"), 0u);      // a bad continuation byte
  const std::string text = "one\ntwo\nth\x80ree";
  EXPECT_EQ(line_of_offset(text, first_invalid_utf8(text)), 3u);
}

// Found by the fuzzers: a YAML escape made a noncharacter that yaml-cpp writes back as U+FFFD.
TEST(Utf8, NoncharactersCannotBeWrittenBack) {
  EXPECT_EQ(first_unwritable_character("|\xEF\xBF\xBE"), 1u);      // U+FFFE
  EXPECT_EQ(first_unwritable_character("ab\xEF\xBF\xBF"), 2u);     // U+FFFF
  EXPECT_EQ(first_unwritable_character("#\xEF\xB7\x90"), 1u);      // U+FDD0
  EXPECT_EQ(first_unwritable_character("\xF0\x9F\xBF\xBE"), 0u);  // U+1FFFE
  EXPECT_EQ(first_unwritable_character("x\xED\xA0\x80"), 1u);      // not UTF-8 at all
  for (std::string fine : {"caf\xC3\xA9", "\xEF\xBF\xBD", "\xEF\xB7\xB0", "\xF0\x9F\x8D\x8E", "plain"})
    EXPECT_EQ(first_unwritable_character(fine), fine.size()) << fine;
}

}  // namespace
}  // namespace errand
