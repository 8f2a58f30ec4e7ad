#include "errand/tasks/config.hpp"

#include <gtest/gtest.h>

#include "errand/common/error.hpp"

namespace errand::tasks {
namespace {

TEST(TaskConfig, ParsesDefaultAndPerTypeTimeouts) {
  auto config = parse_task_config("default_timeout: 60\ntimeouts:\n  hear: 20\n  follow: 0\n", "t.yaml");
  EXPECT_EQ(config.timeout_for("hear"), 20.0);
  EXPECT_EQ(config.timeout_for("follow"), 0.0);
  EXPECT_EQ(config.timeout_for("navigate"), 60.0);
}

TEST(TaskConfig, EmptyFileIsUntimed) {
  EXPECT_EQ(parse_task_config("", "t.yaml").timeout_for("x"), 0.0);
}

TEST(TaskConfig, BadInputSaysFileAndLine) {
  try {
    (void)parse_task_config("default_timeout: 5\ntimeouts:\n  hear: soon\n", "t.yaml");
    FAIL() << "expected a LoadError";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, "t.yaml");
    EXPECT_EQ(error.where().line, 3u);
    EXPECT_NE(error.reason().find("hear"), std::string::npos);
  }
  EXPECT_THROW((void)parse_task_config("default_timout: 5\n", "t.yaml"), LoadError);
  EXPECT_THROW((void)parse_task_config("default_timeout: -1\n", "t.yaml"), LoadError);
  EXPECT_THROW((void)parse_task_config("[1, 2\n", "t.yaml"), LoadError);
  EXPECT_THROW((void)parse_task_config("- 1\n", "t.yaml"), LoadError);
}

TEST(TaskConfig, ShippedConfigLoadsAndTimesEveryGpsrTask) {
  auto config = load_default_task_config();
  for (const char* type : {"navigate", "find_object", "grab", "place", "deliver", "find_person",
                           "greet", "follow", "guide", "talk", "answer", "count", "describe",
                           "tell_info", "learn", "recognize", "hear"}) {
    EXPECT_TRUE(config.timeouts.count(type)) << type;
  }
}

}  // namespace
}  // namespace errand::tasks
