#include "errand/tasks/registry.hpp"

#include <gtest/gtest.h>

#include "test_tasks.hpp"

namespace errand::tasks {
namespace {

struct Counter {
  int created = 0;
};

// A task that needs something from its owner, as sim tasks need the robot's body.
class CountingTask : public testing::ScriptedTask {
 public:
  CountingTask(Counter& counter, double work) : ScriptedTask(work) { ++counter.created; }
};

TEST(TaskRegistry, OneLinePerTypeInRegistrationOrder) {
  TaskRegistry registry;
  registry.add<testing::ScriptedTask>("navigate");
  registry.add<testing::ScriptedTask>("grab", 2.0);
  EXPECT_EQ(registry.types(), (std::vector<TaskType>{"navigate", "grab"}));
  EXPECT_TRUE(registry.contains("grab"));
  EXPECT_FALSE(registry.contains("Grab"));
  EXPECT_NE(registry.create("navigate"), nullptr);
  EXPECT_EQ(registry.create("fly"), nullptr);
}

TEST(TaskRegistry, LvalueArgumentsAreKeptByReference) {
  Counter counter;
  TaskRegistry registry;
  registry.add<CountingTask>("count", counter, 1.0);
  auto first = registry.create("count");
  auto second = registry.create("count");
  EXPECT_EQ(counter.created, 2);
  EXPECT_NE(first.get(), second.get());
}

TEST(TaskRegistry, RefusesDuplicateAndEmptyTypes) {
  TaskRegistry registry;
  registry.add<testing::ScriptedTask>("talk");
  EXPECT_THROW(registry.add<testing::ScriptedTask>("talk"), Misuse);
  EXPECT_THROW(registry.add<testing::ScriptedTask>(""), Misuse);
}

}  // namespace
}  // namespace errand::tasks
