// The knowledge errand ships: the thesis's hierarchies, household furniture and the attribute
// vocabularies of the command-frames spec with the words people use for them.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <set>

#include <nlohmann/json.hpp>

#include "errand/common/text.hpp"
#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::id_of;
using testing::names_of;
using Strings = std::vector<std::string>;

const KnowledgeBase& kb() {
  static const KnowledgeBase loaded = KnowledgeBase::load_default();
  return loaded;
}

std::set<std::string> vocabulary(const std::string& root) {
  std::set<std::string> names;
  for (CategoryId id : kb().descendants(id_of(kb(), root))) names.insert(kb().name(id));
  return names;
}

TEST(DefaultKnowledge, SpaceHierarchyOfTheThesis) {
  EXPECT_TRUE(kb().is_a("point", "space"));
  EXPECT_TRUE(kb().is_a("room", "area"));
  EXPECT_TRUE(kb().is_a("area", "space"));
  EXPECT_TRUE(kb().is_a("corridor", "room"));  // corridors are rooms
  EXPECT_TRUE(kb().is_a("hallway", "room"));
  EXPECT_TRUE(kb().is_a("doorway", "connector"));
  EXPECT_TRUE(kb().is_a("connector", "space"));
  EXPECT_TRUE(kb().is_a("kitchen", "room"));
  EXPECT_FALSE(kb().is_a("doorway", "area"));
}

TEST(DefaultKnowledge, ArtifactHierarchyOfTheThesis) {
  EXPECT_TRUE(kb().is_a("InteractiveArtifact", "artifact"));
  EXPECT_TRUE(kb().is_a("container", "interactive artifact"));
  EXPECT_TRUE(kb().is_a("GrippableObject", "interactive_artifact"));
  EXPECT_TRUE(kb().is_a("non_interactive_artifact", "artifact"));
  EXPECT_TRUE(kb().is_a("SurfaceArtifact", "non interactive artifact"));
  EXPECT_TRUE(kb().is_a("OtherFurniture", "non interactive artifact"));
  EXPECT_FALSE(kb().is_a("container", "non interactive artifact"));
  ASSERT_TRUE(kb().find("person").has_value());
  EXPECT_FALSE(kb().is_a("person", "artifact"));
}

TEST(DefaultKnowledge, HouseholdFurnitureIsPlaced) {
  for (const char* surface : {"table", "dining table", "bedside table", "desk", "counter", "shelf", "tv stand", "bed", "sofa"}) {
    EXPECT_TRUE(kb().is_a(surface, "surface artifact")) << surface;
    EXPECT_TRUE(kb().is_a(surface, "furniture")) << surface;
  }
  for (const char* container : {"cabinet", "refrigerator", "dishwasher", "washing machine", "sink", "trash bin", "wardrobe"}) {
    EXPECT_TRUE(kb().is_a(container, "container")) << container;
  }
  for (const char* other : {"chair", "armchair", "coat rack", "lamp", "television"}) {
    EXPECT_TRUE(kb().is_a(other, "other furniture")) << other;
  }
  EXPECT_TRUE(kb().is_a("cupboard", "furniture"));
  EXPECT_TRUE(kb().is_a("fridge", "appliance"));
  EXPECT_EQ(kb().find("trash bins"), kb().find("trash_bin"));
  EXPECT_EQ(kb().find("nightstand"), kb().find("bedside_table"));
  EXPECT_EQ(kb().find("shelves"), kb().find("shelf"));
  EXPECT_EQ(kb().usual_places(id_of(kb(), "bed")), (Strings{"bedroom"}));
  EXPECT_EQ(*kb().property(id_of(kb(), "sofa"), "has_surface"), PropertyValue(true));
  EXPECT_EQ(*kb().property(id_of(kb(), "cabinet"), "openable"), PropertyValue(true));
  EXPECT_EQ(*kb().property(id_of(kb(), "chair"), "graspable"), PropertyValue(false));
}

TEST(DefaultKnowledge, NoArenaSpecificObjectCategories) {
  for (const char* arena : {"drink", "food", "cleaning supply", "fruit", "snack", "dish", "toy"}) {
    EXPECT_FALSE(kb().find(arena).has_value()) << arena;
  }
}

TEST(DefaultKnowledge, CommandFrameVocabularies) {
  EXPECT_EQ(vocabulary("gesture"),
            (std::set<std::string>{"waving", "raising_left_arm", "raising_right_arm", "pointing_left", "pointing_right"}));
  EXPECT_EQ(vocabulary("pose"), (std::set<std::string>{"sitting", "standing", "lying"}));
  EXPECT_EQ(vocabulary("talk_topic"),
            (std::set<std::string>{"self_introduction", "time", "date_today", "date_tomorrow", "team_name",
                                   "team_country", "team_affiliation", "weekday", "day_of_month"}));
  auto garments = vocabulary("garment");
  for (const char* garment : {"t_shirt", "shirt", "blouse", "sweater", "coat", "jacket"}) {
    EXPECT_EQ(garments.count(garment), 1u) << garment;
  }
  EXPECT_EQ(kb().singular(id_of(kb(), "t_shirt")), "t shirt");
  for (const char* plural : {"t shirts", "shirts", "blouses", "sweaters", "coats", "jackets"}) {
    ASSERT_TRUE(kb().find(plural).has_value()) << plural;
    EXPECT_TRUE(kb().is_a(plural, "garment")) << plural;
  }
}

TEST(DefaultKnowledge, PhrasesPeopleUse) {
  auto means = [](const char* phrase, const char* category) {
    auto found = kb().find(phrase);
    EXPECT_TRUE(found.has_value()) << phrase;
    if (found) {
      EXPECT_EQ(kb().name(*found), category) << phrase;
    }
  };
  means("waving", "waving");
  means("waves", "waving");
  means("waving person", "waving");
  means("raising their left arm", "raising_left_arm");
  means("with the left arm up", "raising_left_arm");
  means("left arm raised", "raising_left_arm");
  means("raising their right arm", "raising_right_arm");
  means("pointing to the left", "pointing_left");
  means("pointing to the right", "pointing_right");
  means("seated", "sitting");
  means("sitting down", "sitting");
  means("lying down", "lying");
  means("standing", "standing");
  means("the time", "time");
  means("what time it is", "time");
  means("what day is tomorrow", "date_tomorrow");
  means("tomorrow's date", "date_tomorrow");
  means("what day is today", "date_today");
  means("where your team is from", "team_country");
  means("which country you come from", "team_country");
  means("your teams affiliation", "team_affiliation");
  means("the day of the week", "weekday");
  means("the day of the month", "day_of_month");
  means("something about yourself", "self_introduction");
  means("grey", "gray");
  means("T-Shirt", "t_shirt");
}

// Every colour word the GPSR commands use is known, under color.
TEST(DefaultKnowledge, EveryColourOfTheGpsrCommands) {
  std::ifstream in(std::string(ERRAND_SOURCE_DIR) + "/../shared/gpsr/dev.jsonl");
  if (!in) in.open("/work/shared/gpsr/dev.jsonl");
  if (!in) GTEST_SKIP() << "gpsr/dev.jsonl not available";
  std::set<std::string> colours;
  std::string line;
  std::function<void(const nlohmann::json&)> collect = [&](const nlohmann::json& node) {
    if (node.is_object()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it.key() == "color" && it->is_string()) colours.insert(it->get<std::string>());
        collect(*it);
      }
    } else if (node.is_array()) {
      for (const auto& item : node) collect(item);
    }
  };
  while (std::getline(in, line)) collect(nlohmann::json::parse(line)["expected"]);
  ASSERT_FALSE(colours.empty());
  for (const auto& colour : colours) {
    ASSERT_TRUE(kb().find(colour).has_value()) << colour;
    EXPECT_TRUE(kb().is_a(colour, "color")) << colour;
  }
  EXPECT_GE(vocabulary("color").size(), colours.size() + 5);
}

TEST(DefaultKnowledge, AllDefaultFilesLoadAndHaveExpectedRoots) {
  auto roots = names_of(kb(), kb().roots());
  std::set<std::string> root_set(roots.begin(), roots.end());
  for (const char* root : {"space", "artifact", "person", "gesture", "pose", "garment", "color", "talk_topic"}) {
    EXPECT_EQ(root_set.count(root), 1u) << root;
  }
}

}  // namespace
}  // namespace errand::knowledge
