// errand generate: every generated command parses back to its own expected frames, on Incheon
// and on a procedural home; the frames file is checked against the shapes; and the checks say no
// to a wrong meaning.
#include "errand/language/generator.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "errand/arena/home_generator.hpp"
#include "errand/arena/robocup_import.hpp"
#include "errand/common/error.hpp"
#include "temp_folders.hpp"
#include "test_support.hpp"

namespace errand::language::testing {
namespace {

std::filesystem::path language_dir() { return source_dir() / "data" / "language"; }
const LanguageFile& english() {
  static LanguageFile language = load_language_file(language_dir() / "en.yaml");
  return language;
}
const ShapeMeanings& meanings() {
  static ShapeMeanings loaded = load_shape_meanings(language_dir() / "en-frames.yaml");
  return loaded;
}

// The commands that do not parse back, each with why.
std::vector<std::string> parse_back(const CommandGenerator& generator, const Parser& parser,
                                    std::size_t count, std::set<std::string>* kinds = nullptr) {
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < count; ++i) {
    auto command = generator.generate(7, i);
    if (kinds) kinds->insert(command.type);
    auto result = parser.parse(command.text);
    std::string why;
    auto expected = nlohmann::json::parse(command.expected.dump());
    if (!result.ok)
      why = "not understood: " + result.error;
    else if (json_matches(expected, steps(result), &why))
      continue;
    failures.push_back(command.type + ": " + command.text + "\n  expected " + expected.dump() +
                       "\n  got      " + steps(result).dump() + "\n  " + why);
  }
  return failures;
}

TEST(Generator, EveryIncheonCommandParsesBackToItsFrames) {
  CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                             english(), meanings());
  std::set<std::string> kinds;
  auto failures = parse_back(generator, incheon(), 3000, &kinds);
  for (std::size_t i = 0; i < failures.size() && i < 20; ++i) ADD_FAILURE() << failures[i];
  EXPECT_EQ(failures.size(), 0u);
  EXPECT_EQ(kinds.size(), 23u) << "every command kind of the shapes is generated";
}

TEST(Generator, EveryProceduralHomeCommandParsesBackToItsFrames) {
  auto folder = std::filesystem::temp_directory_path() / ("errand-generator-test-home-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  arena::GenerateOptions options;
  options.rooms = 40;
  options.seed = 3;
  arena::write_home_world(folder, arena::generate_home(options));
  auto vocabulary = vocabulary_for_world(folder);
  Parser parser(vocabulary, english());
  CommandGenerator generator(vocabulary, english(), meanings());
  auto failures = parse_back(generator, parser, 2000);
  for (std::size_t i = 0; i < failures.size() && i < 20; ++i) ADD_FAILURE() << failures[i];
  EXPECT_EQ(failures.size(), 0u);
  std::filesystem::remove_all(folder);
}

TEST(Generator, SameSeedAndIndexGiveTheSameCommand) {
  CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                             english(), meanings());
  auto a = generator.generate(5, 17);
  auto b = generator.generate(5, 17);
  EXPECT_EQ(a.text, b.text);
  EXPECT_EQ(a.expected, b.expected);
  EXPECT_EQ(a.id, "gen-00018");
  std::set<std::string> texts;
  for (std::size_t i = 0; i < 50; ++i) texts.insert(generator.generate(5, i).text);
  EXPECT_GT(texts.size(), 40u) << "different indexes give different commands";
  EXPECT_NE(generator.generate(6, 17).text, a.text);
}

TEST(Generator, ArticlesAgreeWithTheNextWord) {
  CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                             english(), meanings());
  for (std::size_t i = 0; i < 500; ++i) {
    auto words = tokenize(generator.generate(1, i).text);
    for (std::size_t w = 0; w + 1 < words.size(); ++w) {
      bool vowel = std::string_view("aeiou").find(words[w + 1].front()) != std::string_view::npos;
      if (words[w] == "an") {
        EXPECT_TRUE(vowel) << generator.generate(1, i).text;
      }
    }
  }
}

TEST(Generator, KindsNarrowWhatIsGenerated) {
  GeneratorOptions options;
  options.kinds = {"countObjOnPlcmt", "goToLoc"};
  CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                             english(), meanings(), options);
  for (std::size_t i = 0; i < 100; ++i) {
    auto type = generator.generate(2, i).type;
    EXPECT_TRUE(type == "countObjOnPlcmt" || type == "goToLoc") << type;
  }
  options.kinds = {"flyToTheMoon"};
  EXPECT_THROW(CommandGenerator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                                english(), meanings(), options),
               std::invalid_argument);
}

TEST(Generator, AWorldWithoutNamesLeavesOutTheKindsThatNeedThem) {
  auto vocabulary = vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026");
  vocabulary.people.clear();
  CommandGenerator generator(vocabulary, english(), meanings());
  auto kinds = generator.kinds();
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), "greetNameInRm"), 0);
  EXPECT_EQ(std::count(kinds.begin(), kinds.end(), "goToLoc"), 1);
  Parser parser(vocabulary, english());
  EXPECT_EQ(parse_back(generator, parser, 300).size(), 0u);
}

// A file of this test's own: tests run in parallel processes, and two test runs may share /tmp.
std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  auto file = std::filesystem::temp_directory_path() /
              (std::string(test->name()) + "-" + std::to_string(::getpid()) + "-" + name);
  errand::testing::remove_at_exit(file);
  std::ofstream(file) << text;
  return file;
}

std::string load_error(const std::string& frames_file_text) {
  auto file = write("errand-generator-frames.yaml", frames_file_text);
  try {
    auto loaded = load_shape_meanings(file);
    CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                               english(), loaded);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

TEST(ShapeMeanings, RefusesAMeaningForAShapeThatIsNotThere) {
  std::ifstream in(language_dir() / "en-frames.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto why =
      load_error(text + "\nthere_next:\n  \"{v_find} the unicorn\": {frames: [{task: find_object}]}\n");
  EXPECT_NE(why.find("no shape '{v_find} the unicorn'"), std::string::npos) << why;
}

TEST(ShapeMeanings, RefusesAShapeWithoutMeaning) {
  auto why = load_error("a:\n  pick_by_next_word: vowel\n");
  EXPECT_NE(why.find("has no meaning"), std::string::npos) << why;
}

TEST(ShapeMeanings, RefusesATemplateNamingNoReference) {
  std::ifstream in(language_dir() / "en-frames.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto at = text.find("frames: [{task: navigate, to: \"{place}\"}");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("frames: [{task: navigate, to: \"{place}\"}").size(),
               "frames: [{task: navigate, to: \"{room}\"}");
  auto why = load_error(text);
  EXPECT_NE(why.find("{room} is neither a reference"), std::string::npos) << why;
  EXPECT_NE(why.find("errand-generator-frames.yaml:"), std::string::npos)
      << "names the file and line: " << why;
}

TEST(ShapeMeanings, RefusesBadFiles) {
  EXPECT_THROW((void)load_shape_meanings(write("errand-frames-bad.yaml", "command: [1, 2")), LoadError);
  EXPECT_THROW((void)load_shape_meanings(
                   write("errand-frames-bad.yaml", "command:\n  \"x\": {frames: [], value: a}\n")),
               LoadError);
  EXPECT_THROW(
      (void)load_shape_meanings(write("errand-frames-bad.yaml", "command:\n  \"x\": {flames: []}\n")),
      LoadError);
  EXPECT_THROW((void)load_shape_meanings("/nonexistent/frames.yaml"), LoadError);
}

// The parse-back check itself says no when a meaning is wrong: a frames file that swaps "from"
// for "to" gives commands that do not parse back.
TEST(ShapeMeanings, AWrongMeaningIsCaughtByTheParseBack) {
  std::ifstream in(language_dir() / "en-frames.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto at = text.find("{task: grab, object: \"{object}\", from: \"{placement}\"}");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("{task: grab, object: \"{object}\", from: \"{placement}\"}").size(),
               "{task: grab, object: \"{object}\", to: \"{placement}\"}");
  auto wrong = load_shape_meanings(write("errand-frames-wrong.yaml", text));
  GeneratorOptions options;
  options.kinds = {"bringMeObjFromPlcmt"};
  CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                             english(), wrong, options);
  EXPECT_EQ(parse_back(generator, incheon(), 50).size(), 50u);
}

}  // namespace
}  // namespace errand::language::testing

namespace errand::language::testing {
namespace {

TEST(Generator, RefusesSpokenRulesThatReferToThemselves) {
  auto language = english();
  language.spoken["there_next"].push_back("{v_find} {a} {thing} and {there_next}");
  auto frames_file = meanings();
  ShapeMeaning endless;
  endless.frames =
      nlohmann::ordered_json::parse(R"([{"task": "find_object", "<<": "{thing}"}, "{there_next}"])");
  frames_file.rules["there_next"]["{v_find} {a} {thing} and {there_next}"] = endless;
  try {
    CommandGenerator generator(vocabulary_for_world(source_dir() / "data" / "worlds" / "incheon2026"),
                               language, frames_file);
    FAIL() << "a rule that refers to itself must be refused";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("refers to itself"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace errand::language::testing
