// Reading the YAML format, writing it back, and loading several files in order.
#include <gtest/gtest.h>

#include "errand/common/atomic_file.hpp"
#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::id_of;
using Strings = std::vector<std::string>;

TEST(KnowledgeYaml, ReadsEveryField) {
  auto specs = parse_knowledge_yaml(
      "version: 1\n"
      "categories:\n"
      "  - name: shelf\n"
      "    singular: shelf\n"
      "    plural: shelves\n"
      "    synonyms: [rack, shelving]\n"
      "    parents: furniture\n"
      "    properties:\n"
      "      flag: true\n"
      "      count: -3\n"
      "      height: 1.5\n"
      "      big: 1e3\n"
      "      word: hello\n"
      "      quoted_flag: 'true'\n"
      "      quoted_number: \"42\"\n"
      "      places: [kitchen, living room]\n"
      "      no_places: []\n",
      "shelf.yaml");
  ASSERT_EQ(specs.size(), 1u);
  const auto& s = specs.front();
  EXPECT_EQ(s.name, "shelf");
  EXPECT_EQ(s.plural, "shelves");
  EXPECT_EQ(s.synonyms, (Strings{"rack", "shelving"}));
  EXPECT_EQ(s.parents, (Strings{"furniture"}));
  EXPECT_EQ(s.where.file, "shelf.yaml");
  EXPECT_EQ(s.where.line, 3u);
  EXPECT_EQ(s.properties.at("flag"), PropertyValue(true));
  EXPECT_EQ(s.properties.at("count"), PropertyValue(std::int64_t{-3}));
  EXPECT_EQ(s.properties.at("height"), PropertyValue(1.5));
  EXPECT_EQ(s.properties.at("big"), PropertyValue(1000.0));
  EXPECT_EQ(s.properties.at("word"), PropertyValue(std::string("hello")));
  EXPECT_EQ(s.properties.at("quoted_flag"), PropertyValue(std::string("true")));
  EXPECT_EQ(s.properties.at("quoted_number"), PropertyValue(std::string("42")));
  EXPECT_EQ(s.properties.at("places"), PropertyValue(Strings{"kitchen", "living room"}));
  EXPECT_EQ(s.properties.at("no_places"), PropertyValue(Strings{}));
}

TEST(KnowledgeYaml, RepeatedSynonymsAndParentsCountOnce) {
  auto specs = parse_knowledge_yaml("categories:\n  - {name: a, synonyms: [x, x, y], parents: [p, p]}\n", "a.yaml");
  EXPECT_EQ(specs.front().synonyms, (Strings{"x", "y"}));
  EXPECT_EQ(specs.front().parents, (Strings{"p"}));
}

std::vector<CategorySpec> tricky_specs() {
  CategorySpec root;
  root.name = "root";
  root.properties = {
      {"yes_word", std::string("true")},    {"number_word", std::string("12")},
      {"float_word", std::string("1.5")},   {"null_word", std::string("null")},
      {"tilde", std::string("~")},          {"empty", std::string("")},
      {"colon", std::string("a: b")},       {"hash", std::string("#ff0000")},
      {"quote", std::string("it's \"x\"")}, {"spaces", std::string("  padded  ")},
      {"newline", std::string("two\nlines")}, {"whole_double", 2.0},
      {"small", 1e-300},                    {"pi", 3.141592653589793},
      {"huge", std::int64_t{9223372036854775807LL}}, {"negative", std::int64_t{-1}},
      {"flag", false},                      {"list", Strings{"null", "", "a, b", "- x", "[y]"}},
      {"unicode", std::string("caf\xc3\xa9")},
  };
  root.synonyms = {"null", "true", "- dash", "[bracket]", "a: colon"};
  CategorySpec child;
  child.name = "child thing";
  child.singular = "kid";
  child.plural = "kids";
  child.parents = {"root"};
  CategorySpec second;
  second.name = "yes";
  second.parents = {"child thing", "root"};
  return {root, child, second};
}

TEST(KnowledgeYaml, ANameErrandCannotWriteBackIsRefused) {
  EXPECT_THROW((void)KnowledgeBase::load_from_string("categories:\n  - {name: \"#\\ufdd0\"}\n", "x.yaml"), LoadError);
  EXPECT_NO_THROW((void)KnowledgeBase::load_from_string("categories:\n  - {name: \"caf\\u00e9\"}\n", "x.yaml"));
}

TEST(KnowledgeYaml, RoundTripPreservesEverySpec) {
  auto specs = tricky_specs();
  auto yaml = to_yaml(specs);
  auto back = parse_knowledge_yaml(yaml, "written.yaml");
  ASSERT_EQ(back.size(), specs.size()) << yaml;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    EXPECT_EQ(back[i], specs[i]) << "spec " << i << " in\n" << yaml;
    for (const auto& [key, value] : specs[i].properties) {
      EXPECT_EQ(back[i].properties.at(key), value) << key << " in\n" << yaml;
    }
  }
}

TEST(KnowledgeYaml, DefaultKnowledgeBaseRoundTripsIdentically) {
  auto kb = KnowledgeBase::load_default();
  auto again = KnowledgeBase::load_from_string(to_yaml(kb.specs()), "again.yaml");
  ASSERT_EQ(again.size(), kb.size());
  EXPECT_EQ(again.specs(), kb.specs());
  for (CategoryId id = 0; id < kb.size(); ++id) {
    EXPECT_EQ(again.singular(id), kb.singular(id));
    EXPECT_EQ(again.plural(id), kb.plural(id));
    EXPECT_EQ(again.parents(id), kb.parents(id));
    EXPECT_EQ(again.properties(id), kb.properties(id));
  }
}

TEST(KnowledgeYaml, WorldFileOnTopOfTheDefault) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_kb_world_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  write_file_atomically(folder / "knowledge.yaml",
                        "categories:\n"
                        "  - name: drink\n"
                        "    parents: [grippable_object]\n"
                        "    synonyms: [beverage]\n"
                        "    properties: {usual_places: [cabinet]}\n"
                        "  - name: cola\n"
                        "    parents: [drink]\n");
  auto base = KnowledgeBase::load_default();
  auto kb = base.extended(std::vector<std::filesystem::path>{folder / "knowledge.yaml"});
  EXPECT_EQ(kb.size(), base.size() + 2);
  EXPECT_TRUE(kb.is_a("cola", "grippable object"));
  EXPECT_TRUE(kb.is_a("beverages", "artifact"));
  EXPECT_EQ(kb.usual_places(id_of(kb, "cola")), (Strings{"cabinet"}));
  EXPECT_FALSE(base.find("cola").has_value());  // the base is unchanged
  // Alone, its parents are unknown.
  EXPECT_THROW((void)KnowledgeBase::load({folder / "knowledge.yaml"}), LoadError);
  std::filesystem::remove_all(folder);
}

TEST(KnowledgeYaml, ParentsMayBeDeclaredLaterOrInAnotherFile) {
  auto kb = KnowledgeBase::load_from_string("categories:\n  - {name: cup, parents: [dish]}\n  - {name: dish}\n", "x.yaml");
  EXPECT_TRUE(kb.is_a("cup", "dish"));
}

TEST(KnowledgeYaml, ExtendingWithSpecsAndWritingBack) {
  auto base = KnowledgeBase::load_default();
  CategorySpec food;
  food.name = "food";
  food.parents = {"grippable_object"};
  food.properties = {{"usual_places", Strings{"kitchen", "counter"}}};
  CategorySpec snack = testing::spec("snack", {"food"});
  auto kb = base.extended(std::vector<CategorySpec>{food, snack});
  EXPECT_TRUE(kb.is_a("snacks", "interactive artifact"));
  EXPECT_EQ(kb.usual_places(id_of(kb, "snack")), (Strings{"kitchen", "counter"}));
  auto reloaded = KnowledgeBase::load_default().extended(parse_knowledge_yaml(to_yaml({food, snack}), "k.yaml"));
  EXPECT_EQ(reloaded.specs(), kb.specs());
}

}  // namespace
}  // namespace errand::knowledge
