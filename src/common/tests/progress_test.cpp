#include "errand/common/progress.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace {

std::string read_all(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  return text;
}

TEST(Progress, LineShowsDoneTotalRateElapsedEtaAndSuccess) {
  errand::ProgressState state{"eval run", 500, 2000, 400, 500, 10.0, ""};
  EXPECT_EQ(errand::format_progress(state),
            "eval run  500/2000  25.0%  50/s  elapsed 0:10  ETA 0:30  ok 80.0%");
}

TEST(Progress, TheWorksOwnFigureComesLast) {
  errand::ProgressState state{"eval gpsr", 5, 10, 0, 0, 10.0, "mean 1205"};
  EXPECT_EQ(errand::format_progress(state), "eval gpsr  5/10  50.0%  0.50/s  elapsed 0:10  ETA 0:10  mean 1205");
}

TEST(Progress, UnknownTotalHasNoPercentageOrEta) {
  errand::ProgressState state{"parse", 30, 0, 0, 0, 20.0, ""};
  EXPECT_EQ(errand::format_progress(state), "parse  30  1.50/s  elapsed 0:20");
}

TEST(Progress, FinishedWorkHasNoEta) {
  errand::ProgressState state{"x", 10, 10, 0, 0, 5.0, ""};
  EXPECT_EQ(errand::format_progress(state).find("ETA"), std::string::npos);
}

TEST(Progress, Durations) {
  EXPECT_EQ(errand::format_duration(7.2), "0:07");
  EXPECT_EQ(errand::format_duration(754), "12:34");
  EXPECT_EQ(errand::format_duration(3723), "1:02:03");
  EXPECT_EQ(errand::format_duration(-1), "0:00");
}

TEST(Progress, SilentWhenTheStreamIsNotATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    errand::Progress progress("eval run", 3, /*quiet=*/false, file);
    EXPECT_FALSE(progress.shown());
    progress.step(true);
    progress.step(false);
  }
  EXPECT_EQ(read_all(file), "");
  std::fclose(file);
}

TEST(Progress, QuietIsSilentEvenOnATerminalStream) {
  // stderr may or may not be a terminal here; quiet must silence it either way.
  errand::Progress progress("eval run", 3, /*quiet=*/true, stderr);
  EXPECT_FALSE(progress.shown());
}

TEST(Progress, DrawsInPlaceAndEndsTheLineOnce) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    auto progress = errand::Progress::always("eval parse", 3, file);
    progress.step(true);
    progress.step(false);
    progress.step(true);
    EXPECT_EQ(progress.state().succeeded, 2U);
    EXPECT_EQ(progress.state().counted, 3U);
    progress.finish();
    progress.finish();
  }
  auto text = read_all(file);
  std::fclose(file);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1);
  EXPECT_NE(text.find("3/3  100.0%"), std::string::npos) << text;
  EXPECT_NE(text.find("ok 66.7%"), std::string::npos) << text;
}

}  // namespace
