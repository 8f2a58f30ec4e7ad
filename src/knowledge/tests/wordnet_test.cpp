// Importing WordNet noun data (wndb(5) format) into categories.
#include <gtest/gtest.h>

#include "errand/common/atomic_file.hpp"
#include "errand/knowledge/wordnet.hpp"
#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::load_error;
using testing::names_of;

class WordNetFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("errand_wordnet_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  void write(const std::string& data) { write_file_atomically(folder_ / "data.noun", data); }

  std::filesystem::path folder_;
};

// Licence header lines start with two spaces; "entity" is the root; "dog" has two hypernyms
// (a DAG); "Rex" is an instance (@i); other pointers (~ hyponym, + derivation, verb targets) are
// not hierarchy links.
const char* const small_data =
    "  1 This software and database is being provided to you, the LICENSEE, by  \n"
    "  2 Princeton University under the following license.  \n"
    "00001740 03 n 01 entity 0 002 ~ 00002000 n 0000 ~ 00003000 n 0000 | that which is perceived  \n"
    "00002000 03 n 02 animal 0 animate_being 0 002 @ 00001740 n 0000 ~ 00004000 n 0000 | a living organism  \n"
    "00003000 05 n 01 pet 0 001 @ 00001740 n 0000 | a domesticated animal kept for companionship  \n"
    "00004000 05 n 03 dog 0 domestic_dog 0 Canis_familiaris 0 004 @ 00002000 n 0000 @ 00003000 n 0000 + 01234567 v 0101 ~ 00005000 n 0000 | a member of the genus Canis  \n"
    "00005000 18 n 01 Rex 0 001 @i 00004000 n 0000 | a famous dog  \n";

TEST_F(WordNetFolder, ImportsSynsetsAsCategories) {
  write(small_data);
  auto specs = import_wordnet_nouns(folder_);
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[3].name, "dog_00004000");
  EXPECT_EQ(specs[3].singular, "dog");
  EXPECT_EQ(specs[3].synonyms, (std::vector<std::string>{"domestic dog", "Canis familiaris"}));
  EXPECT_EQ(specs[3].parents, (std::vector<std::string>{"animal_00002000", "pet_00003000"}));
  EXPECT_EQ(specs[3].where.line, 6u);
  EXPECT_TRUE(specs[3].properties.empty());

  auto kb = KnowledgeBase::from_specs(specs);
  EXPECT_TRUE(kb.is_a("dog", "pet"));
  EXPECT_TRUE(kb.is_a("domestic dogs", "animate being"));
  EXPECT_TRUE(kb.is_a("Rex", "entity"));  // instance hypernym
  EXPECT_FALSE(kb.is_a("pet", "animal"));
  EXPECT_EQ(names_of(kb, kb.roots()), (std::vector<std::string>{"entity_00001740"}));
  EXPECT_EQ(names_of(kb, kb.lowest_common_ancestors(*kb.find("animal"), *kb.find("pet"))),
            (std::vector<std::string>{"entity_00001740"}));
}

TEST_F(WordNetFolder, GlossesOnRequest) {
  write(small_data);
  auto specs = import_wordnet_nouns(folder_, {.glosses = true});
  EXPECT_EQ(specs[2].properties.at("gloss"), PropertyValue(std::string("a domesticated animal kept for companionship")));
}

TEST_F(WordNetFolder, WrittenYamlLoadsBackIdentically) {
  write(small_data);
  auto specs = import_wordnet_nouns(folder_, {.glosses = true});
  auto kb = KnowledgeBase::from_specs(specs);
  auto again = KnowledgeBase::load_from_string(to_yaml(kb.specs()), "wordnet.yaml");
  EXPECT_EQ(again.specs(), kb.specs());
}

TEST_F(WordNetFolder, MalformedLinesNameFileAndLine) {
  write(std::string(small_data) + "00006000 03 n zz cat 0 000 | bad word count\n");
  auto error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_EQ(error.where().file, (folder_ / "data.noun").string());
  EXPECT_EQ(error.where().line, 8u);
  EXPECT_NE(error.reason().find("word count"), std::string::npos) << error.what();

  write("00006000 03 n 01 cat 0 002 @ 00001740 n 0000\n");
  error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_EQ(error.where().line, 1u);
  EXPECT_NE(error.reason().find("missing pointer"), std::string::npos) << error.what();

  write("00006000 03 v 01 run 0 000 | a verb\n");
  error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_NE(error.reason().find("not a noun"), std::string::npos) << error.what();

  write("12 03 n 01 run 0 000 | short offset\n");
  error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_NE(error.reason().find("not 8 digits"), std::string::npos) << error.what();
}

TEST_F(WordNetFolder, DanglingHypernymAndDuplicateSynset) {
  write("00006000 03 n 01 cat 0 001 @ 09999999 n 0000 | a cat\n");
  auto error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_EQ(error.where().line, 1u);
  EXPECT_NE(error.reason().find("09999999"), std::string::npos);

  write("00006000 03 n 01 cat 0 000 | a cat\n00006000 03 n 01 cat 0 000 | again\n");
  error = load_error([&] { (void)import_wordnet_nouns(folder_); });
  EXPECT_EQ(error.where().line, 2u);
}

TEST_F(WordNetFolder, MissingFolder) {
  auto error = load_error([&] { (void)import_wordnet_nouns(folder_ / "nowhere"); });
  EXPECT_NE(error.reason().find("cannot open"), std::string::npos);
}

TEST(WordNetInstalled, ImportsTheWholeNounHierarchy) {
  if (!std::filesystem::exists(default_wordnet_dir() / "data.noun")) GTEST_SKIP() << "wordnet-base not installed";
  auto kb = KnowledgeBase::from_specs(import_wordnet_nouns(default_wordnet_dir()));
  EXPECT_GT(kb.size(), 80000u);
  auto dog = kb.find_by_name("dog_02084071");
  auto animal = kb.find_by_name("animal_00015388");
  auto entity = kb.find_by_name("entity_00001740");
  ASSERT_TRUE(dog && animal && entity);
  EXPECT_TRUE(kb.is_a(*dog, *animal));
  EXPECT_TRUE(kb.is_a(*dog, *entity));
  EXPECT_FALSE(kb.is_a(*animal, *dog));
  EXPECT_EQ(names_of(kb, kb.roots()), (std::vector<std::string>{"entity_00001740"}));
  // Synsets with several hypernyms make it a DAG.
  std::size_t multi = 0;
  for (CategoryId id = 0; id < kb.size(); ++id) multi += kb.parents(id).size() > 1 ? 1 : 0;
  EXPECT_GT(multi, 1000u);
}

}  // namespace
}  // namespace errand::knowledge
