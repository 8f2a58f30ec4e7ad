#include <gtest/gtest.h>
TEST(LanguageSmoke, Builds) { SUCCEED(); }
