// Hierarchy queries on a small DAG:
//
//   thing                     animal
//    |-- furniture              |-- pet
//    |    |-- table             |    `-- dog (also under mammal)
//    |    `-- cabinet --.       `-- mammal
//    `-- container -----'             `-- dog
//         `-- box
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::id_of;
using testing::names_of;
using testing::spec;

KnowledgeBase sample() {
  return KnowledgeBase::from_specs({
      spec("thing"),
      spec("furniture", {"thing"}),
      spec("table", {"furniture"}),
      spec("container", {"thing"}),
      spec("cabinet", {"furniture", "container"}),
      spec("box", {"container"}),
      spec("animal"),
      spec("pet", {"animal"}),
      spec("mammal", {"animal"}),
      spec("dog", {"pet", "mammal"}),
  });
}

TEST(KnowledgeQueries, ParentsInDeclaredOrderAndChildrenInDeclarationOrder) {
  auto kb = sample();
  EXPECT_EQ(names_of(kb, kb.parents(id_of(kb, "cabinet"))), (std::vector<std::string>{"furniture", "container"}));
  EXPECT_EQ(names_of(kb, kb.children(id_of(kb, "thing"))), (std::vector<std::string>{"furniture", "container"}));
  EXPECT_EQ(names_of(kb, kb.children(id_of(kb, "container"))), (std::vector<std::string>{"cabinet", "box"}));
  EXPECT_TRUE(kb.parents(id_of(kb, "thing")).empty());
  EXPECT_TRUE(kb.children(id_of(kb, "table")).empty());
}

TEST(KnowledgeQueries, AncestorsNearestFirstEachOnce) {
  auto kb = sample();
  EXPECT_EQ(names_of(kb, kb.ancestors(id_of(kb, "cabinet"))),
            (std::vector<std::string>{"furniture", "container", "thing"}));
  EXPECT_EQ(names_of(kb, kb.ancestors(id_of(kb, "dog"))), (std::vector<std::string>{"pet", "mammal", "animal"}));
  EXPECT_TRUE(kb.ancestors(id_of(kb, "animal")).empty());
}

TEST(KnowledgeQueries, DescendantsWithoutTheCategoryItself) {
  auto kb = sample();
  EXPECT_EQ(names_of(kb, kb.descendants(id_of(kb, "thing"))),
            (std::vector<std::string>{"furniture", "container", "table", "cabinet", "box"}));
  EXPECT_EQ(names_of(kb, kb.descendants(id_of(kb, "animal"))), (std::vector<std::string>{"pet", "mammal", "dog"}));
  EXPECT_TRUE(kb.descendants(id_of(kb, "box")).empty());
}

TEST(KnowledgeQueries, RootsAndDepth) {
  auto kb = sample();
  EXPECT_EQ(names_of(kb, kb.roots()), (std::vector<std::string>{"thing", "animal"}));
  EXPECT_EQ(kb.depth(id_of(kb, "thing")), 0u);
  EXPECT_EQ(kb.depth(id_of(kb, "cabinet")), 2u);
  EXPECT_EQ(kb.depth(id_of(kb, "dog")), 2u);
}

TEST(KnowledgeQueries, IsAIsReflexiveAndFollowsEveryParent) {
  auto kb = sample();
  EXPECT_TRUE(kb.is_a(id_of(kb, "box"), id_of(kb, "box")));
  EXPECT_TRUE(kb.is_a("cabinet", "furniture"));
  EXPECT_TRUE(kb.is_a("cabinet", "container"));  // the second parent
  EXPECT_TRUE(kb.is_a("cabinet", "thing"));
  EXPECT_TRUE(kb.is_a("dog", "mammal"));
  EXPECT_TRUE(kb.is_a("dog", "animal"));
  EXPECT_FALSE(kb.is_a("furniture", "cabinet"));
  EXPECT_FALSE(kb.is_a("table", "container"));
  EXPECT_FALSE(kb.is_a("box", "furniture"));
  EXPECT_FALSE(kb.is_a("dog", "thing"));
  EXPECT_FALSE(kb.is_a("unicorn", "thing"));
  EXPECT_FALSE(kb.is_a("thing", "unicorn"));
}

TEST(KnowledgeQueries, RelatedIsEitherDirection) {
  auto kb = sample();
  EXPECT_TRUE(kb.related(id_of(kb, "thing"), id_of(kb, "box")));
  EXPECT_TRUE(kb.related(id_of(kb, "box"), id_of(kb, "thing")));
  EXPECT_TRUE(kb.related(id_of(kb, "box"), id_of(kb, "box")));
  EXPECT_FALSE(kb.related(id_of(kb, "box"), id_of(kb, "table")));
  EXPECT_FALSE(kb.related(id_of(kb, "dog"), id_of(kb, "box")));
}

TEST(KnowledgeQueries, LowestCommonAncestors) {
  auto kb = sample();
  auto lca = [&](const char* a, const char* b) {
    return names_of(kb, kb.lowest_common_ancestors(id_of(kb, a), id_of(kb, b)));
  };
  EXPECT_EQ(lca("table", "box"), (std::vector<std::string>{"thing"}));
  EXPECT_EQ(lca("table", "cabinet"), (std::vector<std::string>{"furniture"}));
  EXPECT_EQ(lca("box", "cabinet"), (std::vector<std::string>{"container"}));
  EXPECT_EQ(lca("cabinet", "thing"), (std::vector<std::string>{"thing"}));
  EXPECT_EQ(lca("box", "box"), (std::vector<std::string>{"box"}));
  EXPECT_TRUE(lca("dog", "box").empty());
}

TEST(KnowledgeQueries, SeveralLowestCommonAncestorsInADag) {
  // x and y both sit under a and b, so a and b are both lowest; the deeper one comes first.
  auto kb = KnowledgeBase::from_specs({spec("top"), spec("a", {"top"}), spec("mid", {"top"}), spec("b", {"mid"}),
                                       spec("x", {"a", "b"}), spec("y", {"b", "a"})});
  EXPECT_EQ(names_of(kb, kb.lowest_common_ancestors(id_of(kb, "x"), id_of(kb, "y"))),
            (std::vector<std::string>{"b", "a"}));
}

TEST(KnowledgeQueries, FindByNameSingularPluralAndSynonymNormalized) {
  CategorySpec bin = spec("trash_bin", {"container"});
  bin.synonyms = {"garbage can", "waste-basket"};
  CategorySpec shelf = spec("shelf");
  auto kb = KnowledgeBase::from_specs({spec("container"), bin, shelf});
  auto id = id_of(kb, "trash_bin");
  EXPECT_EQ(kb.find("Trash Bin"), id);
  EXPECT_EQ(kb.find("trash-bins"), id);
  EXPECT_EQ(kb.find("GARBAGE_CAN"), id);
  EXPECT_EQ(kb.find("waste basket"), id);
  EXPECT_EQ(kb.find("shelves"), id_of(kb, "shelf"));
  EXPECT_EQ(kb.singular(id), "trash bin");
  EXPECT_EQ(kb.plural(id), "trash bins");
  EXPECT_EQ(kb.name(id), "trash_bin");
  EXPECT_EQ(kb.synonyms(id), (std::vector<std::string>{"garbage can", "waste-basket"}));
  EXPECT_EQ(kb.spec(id), bin);
  EXPECT_TRUE(kb.spec(id).plural.empty());  // derived, not declared
  EXPECT_FALSE(kb.find("garbage").has_value());
  EXPECT_FALSE(kb.find("").has_value());
}

TEST(KnowledgeQueries, SharedWordsResolveByPriorityThenDeclarationOrder) {
  CategorySpec glass = spec("glass");  // derived plural "glasses" is another category's name
  CategorySpec glasses = spec("glasses");
  glasses.singular = "glasses";
  glasses.plural = "glasses";
  glasses.synonyms = {"spectacles", "specs"};
  CategorySpec bat = spec("bat_animal");
  bat.singular = "bat";
  CategorySpec club = spec("bat_club");
  club.singular = "bat";
  CategorySpec goggles = spec("goggles");
  goggles.synonyms = {"specs"};
  auto kb = KnowledgeBase::from_specs({glass, glasses, bat, club, goggles});
  EXPECT_EQ(kb.find("glasses"), id_of(kb, "glasses"));  // the name wins over a derived plural
  EXPECT_EQ(names_of(kb, kb.find_all("glasses")), (std::vector<std::string>{"glasses", "glass"}));
  EXPECT_EQ(kb.find("bat"), kb.find_by_name("bat_animal"));  // declared first
  EXPECT_EQ(names_of(kb, kb.find_all("bat")), (std::vector<std::string>{"bat_animal", "bat_club"}));
  EXPECT_EQ(names_of(kb, kb.find_all("specs")), (std::vector<std::string>{"glasses", "goggles"}));
  EXPECT_FALSE(kb.find_by_name("bat").has_value());
  EXPECT_TRUE(kb.find_all("nothing").empty());
}

TEST(KnowledgeQueries, BadIdsThrowOutOfRange) {
  auto kb = sample();
  auto bad = static_cast<CategoryId>(kb.size());
  EXPECT_THROW((void)kb.name(bad), std::out_of_range);
  EXPECT_THROW((void)kb.ancestors(bad), std::out_of_range);
  EXPECT_THROW((void)kb.is_a(bad, 0), std::out_of_range);
  EXPECT_THROW((void)kb.property(bad, "x"), std::out_of_range);
}

TEST(KnowledgeQueries, EmptyKnowledgeBase) {
  KnowledgeBase kb;
  EXPECT_TRUE(kb.empty());
  EXPECT_FALSE(kb.find("thing").has_value());
  EXPECT_TRUE(kb.roots().empty());
}

TEST(KnowledgeQueries, CopiesShareTheImmutableIndex) {
  auto kb = sample();
  KnowledgeBase copy = kb;
  EXPECT_EQ(copy.size(), kb.size());
  EXPECT_TRUE(copy.is_a("dog", "animal"));
}

}  // namespace
}  // namespace errand::knowledge
