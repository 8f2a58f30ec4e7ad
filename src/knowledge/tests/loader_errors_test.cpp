// Every way a knowledge file can be wrong is reported with file, line and reason.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace errand::knowledge {
namespace {

using testing::load_error;

LoadError error_of(const std::string& yaml) {
  return load_error([&] { (void)KnowledgeBase::load_from_string(yaml, "test.yaml"); });
}

void expect_error(const std::string& yaml, std::size_t line, const std::string& reason_part) {
  auto error = error_of(yaml);
  EXPECT_EQ(error.where().file, "test.yaml");
  EXPECT_EQ(error.where().line, line) << error.what();
  EXPECT_NE(error.reason().find(reason_part), std::string::npos) << error.what();
}

TEST(KnowledgeLoaderErrors, InvalidYamlSyntax) {
  expect_error("categories:\n  - name: a\n    parents: [b\n", 4, "not valid YAML");
}

TEST(KnowledgeLoaderErrors, TopLevelMustBeAMapping) {
  expect_error("- name: a\n", 1, "expected a mapping");
  expect_error("categories: 3\n", 1, "must be a list");
  expect_error("version: 1\ncolors: []\n", 2, "unknown key 'colors'");
  expect_error("version: 2\ncategories: []\n", 1, "unsupported knowledge format version");
}

TEST(KnowledgeLoaderErrors, CycleNamesTheCategoriesOnIt) {
  expect_error(
      "categories:\n"
      "  - name: root\n"
      "  - name: a\n"
      "    parents: [root, c]\n"
      "  - name: b\n"
      "    parents: [a]\n"
      "  - name: c\n"
      "    parents: [b]\n",
      3, "cycle: a -> c -> b -> a");
}

TEST(KnowledgeLoaderErrors, SelfParentIsACycle) {
  expect_error("categories:\n  - name: a\n  - name: b\n    parents: [b]\n", 3, "cycle: b -> b");
}

TEST(KnowledgeLoaderErrors, UnknownParent) {
  expect_error("categories:\n  - name: a\n  - name: b\n    parents: [a, nowhere]\n", 3, "unknown parent 'nowhere'");
}

TEST(KnowledgeLoaderErrors, DuplicateNamesAlsoWhenSpelledDifferently) {
  auto error = error_of("categories:\n  - name: trash_bin\n  - name: x\n  - name: Trash Bin\n");
  EXPECT_EQ(error.where().line, 4u);
  EXPECT_NE(error.reason().find("declared twice (first at test.yaml:2"), std::string::npos) << error.what();
}

TEST(KnowledgeLoaderErrors, SynonymThatIsAnotherCategorysName) {
  expect_error("categories:\n  - name: cup\n  - name: mug\n    synonyms: [beaker, Cup]\n", 3,
               "synonym 'Cup' is the name of another category (declared at test.yaml:2");
}

TEST(KnowledgeLoaderErrors, DeclaredPluralOrSingularThatIsAnotherCategorysName) {
  expect_error("categories:\n  - name: people\n  - name: person\n    plural: people\n", 3, "plural 'people'");
  expect_error("categories:\n  - name: a\n  - name: b\n    singular: a\n", 3, "singular 'a'");
}

TEST(KnowledgeLoaderErrors, SharedSynonymsAndDerivedPluralsAreFine) {
  auto kb = KnowledgeBase::load_from_string(
      "categories:\n"
      "  - {name: glass}\n"
      "  - {name: glasses, plural: glasses, synonyms: [specs]}\n"
      "  - {name: goggles, synonyms: [specs, Goggles]}\n",
      "test.yaml");
  EXPECT_EQ(kb.size(), 3u);
}

TEST(KnowledgeLoaderErrors, MissingOrEmptyName) {
  expect_error("categories:\n  - parents: [a]\n", 2, "without a 'name'");
  expect_error("categories:\n  - name:\n", 2, "name has no value");
  expect_error("categories:\n  - name: ' _ '\n", 2, "non-empty name");
}

TEST(KnowledgeLoaderErrors, UnknownAndRepeatedKeys) {
  expect_error("categories:\n  - name: a\n    parent: [b]\n", 3, "unknown key 'parent'");
  expect_error("categories:\n  - name: a\n    synonyms: [x]\n    synonyms: [y]\n", 4, "given twice");
  expect_error("categories:\n  - name: a\n    properties:\n      k: 1\n      k: 2\n", 5, "property 'k' is given twice");
}

TEST(KnowledgeLoaderErrors, MalformedValues) {
  expect_error("categories:\n  - name: [a, b]\n", 2, "single word or phrase");
  expect_error("categories:\n  - a\n", 2, "must be a mapping");
  expect_error("categories:\n  - name: a\n    synonyms: {x: y}\n", 3, "synonyms must be a list of strings");
  expect_error("categories:\n  - name: a\n    parents: [[b]]\n", 3, "parents must be a list of strings");
  expect_error("categories:\n  - name: a\n    synonyms: ['']\n", 2, "empty synonym");
  expect_error("categories:\n  - name: a\n    properties: [x]\n", 3, "must be a mapping of key: value");
  expect_error("categories:\n  - name: a\n    properties:\n      size:\n", 4, "property 'size' has no value");
  expect_error("categories:\n  - name: a\n    properties:\n      size: {w: 1}\n", 4, "bool, number, string or list");
  expect_error("categories:\n  - name: a\n    properties:\n      tags: [x, [y]]\n", 4, "must be a list of strings");
  expect_error("categories:\n  - name: a\n    properties:\n      n: !!binary aGk=\n", 4, "unsupported tag");
  expect_error("categories:\n  - name: a\n    properties:\n      usual_places: kitchen\n", 2,
               "usual_places' must be a list");
}

TEST(KnowledgeLoaderErrors, ErrorsInALaterFileNameThatFile) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_kb_errors_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "base.yaml") << "categories:\n  - name: thing\n";
  std::ofstream(folder / "world.yaml") << "categories:\n  - name: drink\n    parents: [thing]\n  - name: food\n    parents: [stuff]\n";
  auto error = load_error([&] { (void)KnowledgeBase::load({folder / "base.yaml", folder / "world.yaml"}); });
  EXPECT_EQ(error.where().file, (folder / "world.yaml").string());
  EXPECT_EQ(error.where().line, 4u);
  auto missing = load_error([&] { (void)KnowledgeBase::load({folder / "absent.yaml"}); });
  EXPECT_EQ(missing.where().file, (folder / "absent.yaml").string());
  std::filesystem::remove_all(folder);
}

TEST(KnowledgeLoaderErrors, SpecErrorsPointAtTheSpecsLocation) {
  auto spec = testing::spec("b", {"missing"});
  spec.where = {"arena/objects.md", 12};
  auto error = load_error([&] { (void)KnowledgeBase::from_specs({spec}); });
  EXPECT_EQ(error.where().file, "arena/objects.md");
  EXPECT_EQ(error.where().line, 12u);
  EXPECT_NE(error.reason().find("category 'b': unknown parent 'missing'"), std::string::npos);
  auto nan = load_error([] {
    (void)KnowledgeBase::from_specs({testing::spec("x", {}, {{"w", std::numeric_limits<double>::quiet_NaN()}})});
  });
  EXPECT_NE(nan.reason().find("not a finite number"), std::string::npos);
}

TEST(KnowledgeLoaderErrors, TextMustBeUtf8) {
  auto error = error_of("categories:\n  - name: caf\xc3\xa9\n  - name: ove\xff\xffr\n");
  EXPECT_EQ(error.where().line, 3u);
  EXPECT_EQ(error.where().column, 14u);
  EXPECT_NE(error.reason().find("UTF-8"), std::string::npos);
  auto overlong = error_of("categories:\n  - name: \xc0\xafx\n");
  EXPECT_EQ(overlong.where().line, 2u);
  auto from_specs = load_error([] { (void)KnowledgeBase::from_specs({testing::spec("bad\xed\xa0\x80")}); });
  EXPECT_NE(from_specs.reason().find("UTF-8"), std::string::npos);
  EXPECT_EQ(KnowledgeBase::load_from_string("categories:\n  - name: \xe2\x82\xac\xf0\x9f\x8d\xb5\n", "ok.yaml").size(), 1u);
}

TEST(KnowledgeLoaderErrors, EmptyDocumentsDeclareNothing) {
  EXPECT_EQ(KnowledgeBase::load_from_string("", "empty.yaml").size(), 0u);
  EXPECT_EQ(KnowledgeBase::load_from_string("# nothing yet\n", "empty.yaml").size(), 0u);
  EXPECT_EQ(KnowledgeBase::load_from_string("categories:\n", "empty.yaml").size(), 0u);
}

}  // namespace
}  // namespace errand::knowledge
