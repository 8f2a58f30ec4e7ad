// Typed properties, inheritance, overrides and the DAG conflict rule.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::id_of;
using testing::spec;
using Strings = std::vector<std::string>;

KnowledgeBase sample() {
  return KnowledgeBase::from_specs({
      spec("artifact", {}, {{"graspable", false}, {"weight_kg", 10.5}, {"label", std::string("thing")}}),
      spec("grippable", {"artifact"}, {{"graspable", true}, {"max_items", std::int64_t{3}}}),
      spec("container", {"artifact"}, {{"can_contain", true}, {"usual_places", Strings{"kitchen"}}}),
      spec("furniture", {"artifact"}, {{"usual_places", Strings{"living room", "bedroom"}}, {"max_items", std::int64_t{20}}}),
      spec("cup", {"grippable", "container"}),
      spec("cabinet", {"furniture", "container"}, {{"openable", true}}),
      spec("chest", {"container", "furniture"}),
      spec("drink", {"grippable"}, {{"usual_places", Strings{"cabinet", "fridge"}}}),
      spec("juice", {"drink"}),
  });
}

TEST(KnowledgeProperties, OwnValueOfEveryType) {
  auto kb = sample();
  auto artifact = id_of(kb, "artifact");
  ASSERT_NE(kb.property(artifact, "graspable"), nullptr);
  EXPECT_EQ(*kb.property(artifact, "graspable"), PropertyValue(false));
  EXPECT_EQ(*kb.property(artifact, "weight_kg"), PropertyValue(10.5));
  EXPECT_EQ(*kb.property(artifact, "label"), PropertyValue(std::string("thing")));
  EXPECT_EQ(*kb.property(id_of(kb, "grippable"), "max_items"), PropertyValue(std::int64_t{3}));
  EXPECT_EQ(*kb.property(id_of(kb, "container"), "usual_places"), PropertyValue(Strings{"kitchen"}));
}

TEST(KnowledgeProperties, InheritedFromAncestors) {
  auto kb = sample();
  auto juice = id_of(kb, "juice");
  EXPECT_EQ(*kb.property(juice, "graspable"), PropertyValue(true));
  EXPECT_EQ(*kb.property(juice, "weight_kg"), PropertyValue(10.5));
  EXPECT_EQ(kb.property_owner(juice, "weight_kg"), kb.find("artifact"));
  EXPECT_EQ(kb.property_owner(juice, "graspable"), kb.find("grippable"));
  EXPECT_EQ(kb.property(juice, "openable"), nullptr);
  EXPECT_FALSE(kb.property_owner(juice, "openable").has_value());
}

TEST(KnowledgeProperties, OwnValueOverridesInherited) {
  auto kb = sample();
  EXPECT_EQ(*kb.property(id_of(kb, "grippable"), "graspable"), PropertyValue(true));
  EXPECT_EQ(*kb.property(id_of(kb, "artifact"), "graspable"), PropertyValue(false));
  EXPECT_EQ(kb.usual_places(id_of(kb, "drink")), (Strings{"cabinet", "fridge"}));
}

TEST(KnowledgeProperties, ConflictingParentsThePrimaryParentWins) {
  auto kb = sample();
  // cabinet: furniture first, container second; chest the other way round.
  EXPECT_EQ(kb.usual_places(id_of(kb, "cabinet")), (Strings{"living room", "bedroom"}));
  EXPECT_EQ(kb.usual_places(id_of(kb, "chest")), (Strings{"kitchen"}));
  // cup: the whole primary line (grippable, then artifact) is searched before container.
  EXPECT_EQ(*kb.property(id_of(kb, "cup"), "graspable"), PropertyValue(true));
  EXPECT_EQ(*kb.property(id_of(kb, "cup"), "can_contain"), PropertyValue(true));
  EXPECT_EQ(kb.usual_places(id_of(kb, "cup")), (Strings{"kitchen"}));
}

TEST(KnowledgeProperties, DepthFirstPrimaryLineBeatsNearerSecondParent) {
  // a's primary parent p1 inherits 'x' from far up; the second parent p2 has it itself.
  // The documented rule is "primary parent's line first", so the far value wins.
  auto kb = KnowledgeBase::from_specs({spec("root", {}, {{"x", std::int64_t{1}}}), spec("p1", {"root"}),
                                       spec("p2", {}, {{"x", std::int64_t{2}}}), spec("a", {"p1", "p2"})});
  EXPECT_EQ(*kb.property(id_of(kb, "a"), "x"), PropertyValue(std::int64_t{1}));
}

TEST(KnowledgeProperties, AllPropertiesResolvedTheSameWay) {
  auto kb = sample();
  auto all = kb.properties(id_of(kb, "cabinet"));
  EXPECT_EQ(all.at("openable"), PropertyValue(true));
  EXPECT_EQ(all.at("max_items"), PropertyValue(std::int64_t{20}));
  EXPECT_EQ(all.at("can_contain"), PropertyValue(true));
  EXPECT_EQ(all.at("graspable"), PropertyValue(false));
  EXPECT_EQ(all.at("usual_places"), PropertyValue(Strings{"living room", "bedroom"}));
  EXPECT_EQ(all.size(), 7u);
  for (const auto& [key, value] : all) EXPECT_EQ(*kb.property(id_of(kb, "cabinet"), key), value) << key;
  EXPECT_EQ(kb.own_properties(id_of(kb, "cabinet")).size(), 1u);
}

TEST(KnowledgeProperties, UsualPlacesEmptyWhenNobodySaysSo) {
  auto kb = sample();
  EXPECT_TRUE(kb.usual_places(id_of(kb, "grippable")).empty());
  EXPECT_EQ(kb.usual_places(id_of(kb, "juice")), (Strings{"cabinet", "fridge"}));
}

TEST(KnowledgeProperties, UsualPlacesMustBeAList) {
  auto error = testing::load_error(
      [] { (void)KnowledgeBase::from_specs({spec("drink", {}, {{"usual_places", std::string("cabinet")}})}); });
  EXPECT_NE(error.reason().find("usual_places"), std::string::npos);
}

TEST(KnowledgeProperties, ToStringOfValues) {
  EXPECT_EQ(to_string(PropertyValue(true)), "true");
  EXPECT_EQ(to_string(PropertyValue(std::int64_t{-4})), "-4");
  EXPECT_EQ(to_string(PropertyValue(2.0)), "2.0");
  EXPECT_EQ(to_string(PropertyValue(0.25)), "0.25");
  EXPECT_EQ(to_string(PropertyValue(std::string("hi"))), "\"hi\"");
  EXPECT_EQ(to_string(PropertyValue(Strings{"a", "b"})), "[a, b]");
}

}  // namespace
}  // namespace errand::knowledge
