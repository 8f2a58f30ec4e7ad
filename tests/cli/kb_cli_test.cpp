// `errand kb ...` end to end: tables, --json, exit codes and extra knowledge files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_errand.hpp"

namespace {

using errand::testing::run_errand;
using Json = nlohmann::json;

class KbCommandLine : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("errand_kb_cli_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(folder_ / "world");
    std::ofstream(folder_ / "world" / "knowledge.yaml") << "categories:\n"
                                                           "  - name: drink\n"
                                                           "    parents: [grippable_object]\n"
                                                           "    synonyms: [beverage]\n"
                                                           "    properties: {usual_places: [cabinet]}\n"
                                                           "  - name: cola\n"
                                                           "    parents: [drink]\n";
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string world() const { return (folder_ / "world").string(); }
  std::filesystem::path folder_;
};

TEST_F(KbCommandLine, ShowPrintsATableAndJson) {
  auto table = run_errand({"kb", "show", "cupboard"});
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("cabinet"), std::string::npos);
  EXPECT_NE(table.out.find("openable"), std::string::npos);
  EXPECT_NE(table.out.find("container"), std::string::npos);

  auto json = run_errand({"kb", "show", "cabinet", "--json"});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  auto parsed = Json::parse(json.out);
  EXPECT_EQ(parsed["name"], "cabinet");
  EXPECT_EQ(parsed["parents"], Json::array({"container", "furniture"}));
  EXPECT_EQ(parsed["properties"]["openable"]["value"], true);
  EXPECT_EQ(parsed["properties"]["openable"]["from"], "cabinet");
  EXPECT_EQ(parsed["properties"]["interactive"]["from"], "interactive_artifact");
}

TEST_F(KbCommandLine, IsAExitCodes) {
  auto yes = run_errand({"kb", "is-a", "fridge", "container"});
  EXPECT_EQ(yes.exit_code, 0);
  EXPECT_NE(yes.out.find("yes"), std::string::npos);
  auto no = run_errand({"kb", "is-a", "sofa", "container"});
  EXPECT_EQ(no.exit_code, 1);
  EXPECT_NE(no.out.find("no"), std::string::npos);
  auto json = run_errand({"kb", "is-a", "corridor", "room", "--json"});
  EXPECT_EQ(Json::parse(json.out)["is_a"], true);
  auto unknown = run_errand({"kb", "is-a", "unicorn", "room"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown category 'unicorn'"), std::string::npos);
  auto usage = run_errand({"kb", "is-a", "room"});
  EXPECT_EQ(usage.exit_code, 2);
}

TEST_F(KbCommandLine, AncestorsDescendantsAndLca) {
  auto up = run_errand({"kb", "ancestors", "cabinet", "--json"});
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(Json::parse(up.out)["ancestors"],
            Json::array({"container", "furniture", "interactive_artifact", "artifact"}));
  auto down = run_errand({"kb", "descendants", "gesture", "--json"});
  EXPECT_EQ(Json::parse(down.out)["descendants"],
            Json::array({"waving", "raising_left_arm", "raising_right_arm", "pointing_left", "pointing_right"}));
  auto table = run_errand({"kb", "descendants", "pose"});
  EXPECT_NE(table.out.find("sitting"), std::string::npos);
  EXPECT_NE(table.out.find("depth"), std::string::npos);
  auto lca = run_errand({"kb", "lca", "cabinet", "table", "--json"});
  EXPECT_EQ(Json::parse(lca.out)["lowest_common_ancestors"], Json::array({"furniture"}));
  auto none = run_errand({"kb", "lca", "waving", "table"});
  EXPECT_EQ(none.exit_code, 1);
}

TEST_F(KbCommandLine, PropertyAndWhereWithAWorld) {
  auto prop = run_errand({"kb", "property", "cola", "graspable", "--world", world(), "--json"});
  ASSERT_EQ(prop.exit_code, 0) << prop.err;
  auto parsed = Json::parse(prop.out);
  EXPECT_EQ(parsed["value"], true);
  EXPECT_EQ(parsed["from"], "grippable_object");
  auto unset = run_errand({"kb", "property", "cola", "colour", "--world", world()});
  EXPECT_EQ(unset.exit_code, 1);
  auto where = run_errand({"kb", "where", "cola", "--world", world(), "--json"});
  ASSERT_EQ(where.exit_code, 0) << where.err;
  EXPECT_EQ(Json::parse(where.out)["usual_places"], Json::array({"cabinet"}));
  auto table = run_errand({"kb", "where", "beverages", "--world", world()});
  EXPECT_NE(table.out.find("cabinet"), std::string::npos);
  auto without_world = run_errand({"kb", "where", "cola"});
  EXPECT_EQ(without_world.exit_code, 2);
  auto same_with_kb = run_errand({"kb", "where", "cola", "--kb", world() + "/knowledge.yaml"});
  EXPECT_EQ(same_with_kb.exit_code, 0);
  auto missing_world = run_errand({"kb", "where", "cola", "--world", world() + "/nope"});
  EXPECT_EQ(missing_world.exit_code, 2);
}

TEST_F(KbCommandLine, FindListsEveryMeaning) {
  auto found = run_errand({"kb", "find", "Fridges", "--json"});
  ASSERT_EQ(found.exit_code, 0) << found.err;
  EXPECT_EQ(Json::parse(found.out)["categories"], Json::array({"refrigerator"}));
  EXPECT_EQ(run_errand({"kb", "find", "unicorn"}).exit_code, 1);
}

TEST_F(KbCommandLine, CheckReportsErrorsWithFileAndLine) {
  auto good = run_errand({"kb", "check", world() + "/knowledge.yaml"});
  EXPECT_EQ(good.exit_code, 0) << good.out << good.err;
  EXPECT_NE(good.out.find("ok: 2 categories"), std::string::npos);

  auto bad_file = folder_ / "bad.yaml";
  std::ofstream(bad_file) << "categories:\n  - name: soda\n    parents: [drinkz]\n";
  auto bad = run_errand({"kb", "check", bad_file.string(), "--json"});
  EXPECT_EQ(bad.exit_code, 1);
  auto parsed = Json::parse(bad.out);
  EXPECT_EQ(parsed["ok"], false);
  ASSERT_EQ(parsed["errors"].size(), 1u);
  EXPECT_EQ(parsed["errors"][0]["file"], bad_file.string());
  EXPECT_EQ(parsed["errors"][0]["line"], 2);
  EXPECT_NE(parsed["errors"][0]["reason"].get<std::string>().find("unknown parent 'drinkz'"), std::string::npos);

  auto broken = folder_ / "broken.yaml";
  std::ofstream(broken) << "categories: [\n";
  auto both = run_errand({"kb", "check", broken.string(), bad_file.string()});
  EXPECT_EQ(both.exit_code, 1);
  EXPECT_NE(both.out.find("broken.yaml:"), std::string::npos);
}

TEST_F(KbCommandLine, ImportWordNetWritesLoadableYaml) {
  std::filesystem::create_directories(folder_ / "wn");
  std::ofstream(folder_ / "wn" / "data.noun")
      << "  1 licence header\n"
         "00001740 03 n 01 entity 0 000 | the root\n"
         "00002000 03 n 02 animal 0 beast 0 001 @ 00001740 n 0000 | an animal\n"
         "00004000 05 n 01 dog 0 001 @ 00002000 n 0000 | a dog\n";
  auto out = (folder_ / "wordnet.yaml").string();
  auto imported = run_errand({"kb", "import-wordnet", "--wordnet", (folder_ / "wn").string(), "--out", out});
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_NE(imported.out.find("wrote 3"), std::string::npos);
  auto is_a = run_errand({"kb", "is-a", "dog", "beast", "--no-default", "--kb", out});
  EXPECT_EQ(is_a.exit_code, 0) << is_a.err;
  auto missing = run_errand({"kb", "import-wordnet", "--wordnet", (folder_ / "none").string(), "--out", out});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("data.noun"), std::string::npos);
}

}  // namespace
