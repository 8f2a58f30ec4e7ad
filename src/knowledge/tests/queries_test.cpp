#include <gtest/gtest.h>

#include "errand/knowledge/knowledge_base.hpp"

namespace errand::knowledge {
namespace {
TEST(KnowledgeQueries, Placeholder) { EXPECT_EQ(KnowledgeBase().size(), 0u); }
}  // namespace
}  // namespace errand::knowledge
