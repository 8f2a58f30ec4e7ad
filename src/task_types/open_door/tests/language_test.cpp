// open_door's words (data/language/en.yaml's place_tasks), compiled into the language module's
// tests: "open the door to the kitchen", "open the door" here, and what is no place asked back.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

TEST(OpenDoorWords, TheDoorToARoomOrTheDoorHere) {
  EXPECT_EQ(exactly("open the door to the kitchen"), json(R"([{"task":"open_door","at":"kitchen"}])").dump());
  EXPECT_EQ(exactly("please open the door of the bedroom"),
            json(R"([{"task":"open_door","at":"bedroom"}])").dump());
  EXPECT_EQ(exactly("open the door"), json(R"([{"task":"open_door"}])").dump());
  EXPECT_EQ(exactly("open the door and go to the kitchen"),
            json(R"([{"task":"open_door"},{"task":"navigate","to":"kitchen"}])").dump());
  // A place that is no door is the planner's to refuse; the parse says what was said.
  EXPECT_EQ(exactly("open the dishwasher"), json(R"([{"task":"open_door","at":"dishwasher"}])").dump());
}

TEST(OpenDoorWords, WhatIsNoPlaceIsAskedBackNotDropped) {
  expect_refused("open the window");         // an unknown word where the place must be
  expect_refused("open the door for Jane");  // about a place, not a person
  expect_refused("open the coke");
}

}  // namespace
}  // namespace errand::language::testing
