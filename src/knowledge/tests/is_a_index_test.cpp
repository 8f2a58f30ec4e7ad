// The interval index answers is_a exactly as a walk up the hierarchy would, on random DAGs.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "test_support.hpp"

namespace errand::knowledge {
namespace {

// Random DAG: category i picks 1-3 parents among earlier categories (declared out of order,
// so the loader has to sort them), a few are extra roots.
std::vector<CategorySpec> random_dag(std::size_t size, unsigned seed, double multi_parent_share) {
  std::mt19937 random(seed);
  std::vector<CategorySpec> specs(size);
  for (std::size_t i = 0; i < size; ++i) {
    specs[i].name = "c" + std::to_string(i);
    if (i == 0 || random() % 20 == 0) continue;
    std::size_t count = std::uniform_real_distribution<>(0, 1)(random) < multi_parent_share ? 2 + random() % 2 : 1;
    std::set<std::size_t> chosen;
    for (std::size_t k = 0; k < count; ++k) chosen.insert(random() % i);
    for (auto p : chosen) specs[i].parents.push_back("c" + std::to_string(p));
  }
  std::shuffle(specs.begin(), specs.end(), random);
  return specs;
}

bool walks_up_to(const KnowledgeBase& kb, CategoryId a, CategoryId b) {
  if (a == b) return true;
  for (CategoryId ancestor : kb.ancestors(a)) {
    if (ancestor == b) return true;
  }
  return false;
}

class IsAIndex : public ::testing::TestWithParam<std::tuple<std::size_t, unsigned, double>> {};

TEST_P(IsAIndex, MatchesAncestorWalkForEveryPair) {
  auto [size, seed, share] = GetParam();
  auto kb = KnowledgeBase::from_specs(random_dag(size, seed, share));
  std::size_t yes = 0;
  for (CategoryId a = 0; a < kb.size(); ++a) {
    auto up = kb.ancestors(a);
    std::set<CategoryId> above(up.begin(), up.end());
    for (CategoryId b = 0; b < kb.size(); ++b) {
      bool expected = a == b || above.count(b) > 0;
      ASSERT_EQ(kb.is_a(a, b), expected) << kb.name(a) << " is_a " << kb.name(b);
      yes += expected ? 1 : 0;
    }
  }
  EXPECT_GT(yes, kb.size());  // the DAG is not flat: some proper is_a pairs exist
}

INSTANTIATE_TEST_SUITE_P(RandomDags, IsAIndex,
                         ::testing::Values(std::make_tuple(60, 1u, 0.0), std::make_tuple(150, 2u, 0.1),
                                           std::make_tuple(200, 3u, 0.5), std::make_tuple(120, 4u, 1.0)));

TEST(IsAIndexDeep, LongChainsAndDiamonds) {
  // A 20 000-deep chain does not overflow any recursion; diamonds at every level.
  std::vector<CategorySpec> specs;
  const std::size_t depth = 20000;
  for (std::size_t i = 0; i < depth; ++i) {
    CategorySpec left;
    left.name = "l" + std::to_string(i);
    CategorySpec right;
    right.name = "r" + std::to_string(i);
    if (i > 0) {
      left.parents = {"l" + std::to_string(i - 1), "r" + std::to_string(i - 1)};
      right.parents = {"r" + std::to_string(i - 1)};
    }
    specs.push_back(left);
    specs.push_back(right);
  }
  auto kb = KnowledgeBase::from_specs(specs);
  auto bottom = *kb.find("l19999");
  EXPECT_TRUE(kb.is_a(bottom, *kb.find("l0")));
  EXPECT_TRUE(kb.is_a(bottom, *kb.find("r0")));
  EXPECT_TRUE(kb.is_a(*kb.find("l5000"), *kb.find("r4000")));
  EXPECT_FALSE(kb.is_a(*kb.find("r5000"), *kb.find("l4000")));
  EXPECT_EQ(kb.depth(bottom), depth - 1);
  EXPECT_TRUE(walks_up_to(kb, *kb.find("l100"), *kb.find("r3")));
  EXPECT_EQ(kb.property(bottom, "missing"), nullptr);
}

}  // namespace
}  // namespace errand::knowledge
