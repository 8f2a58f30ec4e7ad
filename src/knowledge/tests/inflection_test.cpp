#include <gtest/gtest.h>

#include "errand/knowledge/inflection.hpp"

namespace errand::knowledge {
namespace {

TEST(Inflection, RegularSuffixes) {
  EXPECT_EQ(plural_of("cup"), "cups");
  EXPECT_EQ(plural_of("box"), "boxes");
  EXPECT_EQ(plural_of("glass"), "glasses");
  EXPECT_EQ(plural_of("dish"), "dishes");
  EXPECT_EQ(plural_of("couch"), "couches");
  EXPECT_EQ(plural_of("berry"), "berries");
  EXPECT_EQ(plural_of("tray"), "trays");
}

TEST(Inflection, LastWordOfAPhraseAndIrregulars) {
  EXPECT_EQ(plural_of("trash bin"), "trash bins");
  EXPECT_EQ(plural_of("cleaning supply"), "cleaning supplies");
  EXPECT_EQ(plural_of("shelf"), "shelves");
  EXPECT_EQ(plural_of("kitchen knife"), "kitchen knives");
  EXPECT_EQ(plural_of("person"), "people");
  EXPECT_EQ(plural_of("t shirt"), "t shirts");
}

}  // namespace
}  // namespace errand::knowledge
