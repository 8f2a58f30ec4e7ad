// errand's diagnostics go through one logger and read as written: no time stamp, no level tag.
#include "errand/common/diagnostics.hpp"

#include <gtest/gtest.h>
#include <spdlog/spdlog.h>

namespace errand {
namespace {

TEST(Diagnostics, AMessageIsPrintedOnStandardErrorAsWritten) {
  print_diagnostics_to_stderr();
  ::testing::internal::CaptureStderr();
  spdlog::error("error: cannot read {}", "corpus.jsonl");
  spdlog::info("{} commands in {:.1f} s", 3, 1.25);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "error: cannot read corpus.jsonl\n3 commands in 1.2 s\n");
  print_diagnostics_to_stderr();  // twice is the same logger, not a second one
  EXPECT_EQ(spdlog::default_logger()->name(), "errand");
}

}  // namespace
}  // namespace errand
