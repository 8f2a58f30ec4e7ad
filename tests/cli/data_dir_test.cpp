#include <gtest/gtest.h>

#include "run_errand.hpp"

namespace {

TEST(ErrandCommandLine, PrintsItsDataFolder) {
  auto result = errand::testing::run_errand({"data-dir"});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.out.find("data"), std::string::npos);
}

TEST(ErrandCommandLine, UnknownSubcommandIsUsageError) {
  auto result = errand::testing::run_errand({"no-such-command"});
  EXPECT_EQ(result.exit_code, 2);
}

}  // namespace
