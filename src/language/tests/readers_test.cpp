// One place per task type (issue 13), for the parser: a clause is read by the reader of its
// verb class (src/language/src/readers/), and what a later clause may read of a step ("bring
// it" after a grab) is declared with the step's type there. The parser's shared files name no
// verb class and no task type; a literal in them would be knowledge outside the reader's file.

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "../src/readers/reader.hpp"
#include "temp_folders.hpp"
#include "test_support.hpp"

namespace errand::language {
namespace {

std::string source(const std::string& path) {
  std::ifstream in(testing::source_dir() / path);
  std::stringstream read;
  read << in.rdbuf();
  return read.str();
}

// Every name a reader declares: its verb classes and the task types of its frames.
std::set<std::string> declared_names() {
  std::set<std::string> names;
  for (const auto& reading : reading::readings()) {
    for (const auto& verb : reading.verbs) names.insert(verb.name);
    for (const auto& frame : reading.frames) names.insert(frame.type);
  }
  return names;
}

// parser.cpp says "place" for what a place task lacks ("missing place in ..."): a noun of its
// message, not the type.
TEST(Readers, TheParsersSharedFilesNameNoVerbClassAndNoTaskType) {
  const std::map<std::string, std::set<std::string>> files{
      {"src/language/src/parser.cpp", {"place"}},        {"src/language/src/readers/reader.hpp", {}},
      {"src/language/src/readers/clause.hpp", {}},       {"src/language/src/readers/readers.cpp", {}},
      {"src/language/src/language_file.cpp", {}},       {"src/language/src/lexicon.cpp", {}},
  };
  const auto names = declared_names();
  ASSERT_GT(names.size(), 20U);
  for (const auto& [path, allowed] : files) {
    const auto text = source(path);
    ASSERT_FALSE(text.empty()) << path;
    for (const auto& name : names) {
      if (allowed.contains(name)) continue;
      EXPECT_EQ(text.find("\"" + name + "\""), std::string::npos) << path << " names \"" << name << "\"";
    }
  }
}

TEST(Readers, EveryVerbClassOfTheLanguageFileHasOneReader) {
  auto language = load_language_file(testing::source_dir() / "data" / "language" / "en.yaml");
  ASSERT_FALSE(language.verbs.empty());
  for (const auto& [name, phrases] : language.verbs) {
    const auto* verb = reading::verb_class(name);
    ASSERT_NE(verb, nullptr) << name;
    EXPECT_NE(verb->read, nullptr) << name;
  }
  std::set<std::string> verbs, frames;
  for (const auto& reading : reading::readings()) {
    for (const auto& verb : reading.verbs)
      EXPECT_TRUE(verbs.insert(verb.name).second) << "two readers of " << verb.name;
    for (const auto& frame : reading.frames)
      EXPECT_TRUE(frames.insert(frame.type).second) << frame.type << " declared twice";
  }
  EXPECT_EQ(verb_class_names().size(), verbs.size());
  EXPECT_EQ(reading::verb_class("fly"), nullptr);
  EXPECT_FALSE(reading::frame_kind("learn").holds);  // a simple task declares nothing
}

// The verb classes a language file may use are the readers' names: one with no reader is
// refused where it is written, and a reader's name is taken.
TEST(Readers, TheLanguageFileTakesTheReadersVerbClassesAndNoOther) {
  auto dir = std::filesystem::temp_directory_path() / ("errand_readers_test_" + std::to_string(::getpid()));
  errand::testing::remove_at_exit(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "fly.yaml") << "verbs:\n  navigate: [go]\n  fly: [soar]\n";
    std::ofstream(dir / "all.yaml") << [] {
      std::string text = "verbs:\n";
      for (const auto& name : verb_class_names()) text += "  " + name + ": [" + name + "x]\n";
      return text;
    }();
  }
  try {
    (void)load_language_file(dir / "fly.yaml");
    ADD_FAILURE() << "a verb class without a reader was taken";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("fly"), std::string::npos) << error.what();
  }
  EXPECT_EQ(load_language_file(dir / "all.yaml").verbs.size(), verb_class_names().size());
}

// A verb of two classes is read by the one its arguments are about: "take" the cup is a grab,
// "take" Jane to the kitchen is guiding her, and the other way round for "bring".
TEST(Readers, AVerbOfTwoClassesIsReadByTheOneItsArgumentsAreAbout) {
  const auto& parser = testing::incheon();
  auto take_person = parser.parse("take Jane to the kitchen");
  ASSERT_TRUE(take_person.ok) << take_person.error;
  ASSERT_EQ(take_person.steps.size(), 1U);
  EXPECT_EQ(take_person.steps[0].task, "guide");
  auto take_thing = parser.parse("take the cup to the kitchen");
  ASSERT_TRUE(take_thing.ok) << take_thing.error;
  ASSERT_EQ(take_thing.steps.size(), 2U);
  EXPECT_EQ(take_thing.steps[0].task, "grab");
  EXPECT_EQ(take_thing.steps[1].task, "deliver");
  auto lead_thing = parser.parse("lead the cup");
  EXPECT_NE(lead_thing.steps.empty() ? "" : lead_thing.steps[0].task, "grab") << "lead has no grab class";
}

// What a step declares is what a later clause reads: after a grab, "bring it" delivers what is
// held; after a find, "bring it" grabs it first; "but not the milk" goes to the step that chooses.
TEST(Readers, ALaterClauseReadsWhatTheStepBeforeDeclares) {
  const auto& parser = testing::incheon();
  auto held = parser.parse("grab the cup and bring it to me");
  ASSERT_TRUE(held.ok) << held.error;
  ASSERT_EQ(held.steps.size(), 2U);
  EXPECT_EQ(held.steps[1].task, "deliver");
  auto found = parser.parse("find the cup and bring it to me");
  ASSERT_TRUE(found.ok) << found.error;
  ASSERT_EQ(found.steps.size(), 3U);
  EXPECT_EQ(found.steps[1].task, "grab");
  auto except = parser.parse("bring me a drink, but not the milk");
  ASSERT_TRUE(except.ok) << except.error;
  ASSERT_FALSE(except.steps.empty());
  EXPECT_EQ(except.steps[0].task, "grab");
  EXPECT_EQ(except.steps[0].except, "milk");
  auto retold = parser.parse("find out the name of the person at the sink and tell it to Jane");
  ASSERT_TRUE(retold.ok) << retold.error;
  ASSERT_EQ(retold.steps.size(), 1U) << "the report is retargeted, not a new talk";
  EXPECT_EQ(retold.steps[0].task, "tell_info");
}

}  // namespace
}  // namespace errand::language
