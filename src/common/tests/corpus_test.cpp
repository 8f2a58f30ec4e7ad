// A corpus is read and checked whole: a bad line is refused where it is, never skipped, never
// counted as a command (corpus.hpp).
#include "errand/common/corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace errand {
namespace {

const CorpusShape commands{.fields = {{"id", FieldKind::string},
                                      {"text", FieldKind::text, true},
                                      {"ok", FieldKind::boolean},
                                      {"expected", FieldKind::array}}};

// The error read_corpus_text gives, or "" when it reads the text.
std::string refusal(std::string_view text, const CorpusShape& shape = commands) {
  try {
    (void)read_corpus_text("c.jsonl", text, shape);
  } catch (const LoadError& error) {
    return error.where().to_string() + ": " + error.reason();
  }
  return "";
}

TEST(Corpus, ReadsEveryObjectLineAndSkipsOnlyBlankOnes) {
  auto corpus = read_corpus_text("c.jsonl",
                                 "{\"text\":\"go to the kitchen\",\"id\":\"a\"}\r\n"
                                 "\n   \t\r\n"
                                 "{\"text\":\"bring me a cup\",\"ok\":false}",
                                 commands);
  ASSERT_EQ(corpus.lines.size(), 2U);
  EXPECT_EQ(corpus.lines[0].number, 1U);
  EXPECT_EQ(corpus.lines[1].number, 4U);
  EXPECT_EQ(corpus.lines[0].string("id"), "a");
  EXPECT_EQ(corpus.lines[1].string("id", "line-4"), "line-4");
  EXPECT_EQ(corpus.lines[0].entry.begin().key(), "text");  // keys as written, for copying through
  EXPECT_EQ(corpus.where(corpus.lines[1]).to_string(), "c.jsonl:4");
}

TEST(Corpus, RefusesALineThatIsNotJsonAtItsLineAndColumn) {
  EXPECT_EQ(refusal("{\"text\":\"a\"}\n{\"text\": go}"),
            "c.jsonl:2:10: not valid JSON: syntax error while parsing value - invalid literal; last read: "
            "'\"text\": g'");
  EXPECT_NE(refusal("{\"text\":\"a\"}\n\n{\"text\":\"b\"").find("c.jsonl:3:"), std::string::npos);
  EXPECT_NE(refusal("{\"text\":\"caf\xff\"}").find("c.jsonl:1:"), std::string::npos);  // not UTF-8
  // The parser's other refusal: a number no double holds (found by fuzz_gpsr_corpus).
  EXPECT_EQ(refusal("{\"text\":\"a\"}\n{\"text\":\"b\",\"n\":1e99999}"),
            "c.jsonl:2: not valid JSON: number overflow parsing '1e99999'");
}

TEST(Corpus, RefusesALineThatIsNotAnObject) {
  EXPECT_EQ(refusal("[\"go to the kitchen\"]"), "c.jsonl:1: a JSON array, not an object {\"text\": ...}");
  EXPECT_EQ(refusal("\"go to the kitchen\""), "c.jsonl:1: a JSON string, not an object {\"text\": ...}");
}

TEST(Corpus, RefusesALineNestedDeeperThanAnyCommand) {
  std::string deep = "{\"text\":\"a\",\"expected\":" + std::string(200, '[') + std::string(200, ']') + "}";
  EXPECT_EQ(refusal(deep), "c.jsonl:1: nested deeper than 64 levels");
}

TEST(Corpus, RefusesAMissingFieldOrOneOfTheWrongKind) {
  EXPECT_EQ(refusal("{\"id\":\"a\"}"), "c.jsonl:1: no \"text\" field");
  EXPECT_EQ(refusal("{\"text\":\"  \"}"),
            "c.jsonl:1: \"text\" must be a string with words, not a blank string");
  EXPECT_EQ(refusal("{\"text\":3}"), "c.jsonl:1: \"text\" must be a string with words, not a number");
  EXPECT_EQ(refusal("{\"text\":\"a\",\"ok\":\"no\"}"),
            "c.jsonl:1: \"ok\" must be true or false, not a string");
  EXPECT_EQ(refusal("{\"text\":\"a\",\"id\":7}"), "c.jsonl:1: \"id\" must be a string, not a number");
  EXPECT_EQ(refusal("{\"text\":\"a\",\"expected\":{}}"),
            "c.jsonl:1: \"expected\" must be a list, not an object");
  EXPECT_EQ(refusal("{\"text\":\"a\",\"expected\":[],\"other\":{}}"),
            "");  // fields it does not know are kept
}

TEST(Corpus, RefusesALineItsReadersOwnCheckRefuses) {
  CorpusShape shape = commands;
  shape.check = [](const nlohmann::ordered_json& entry) {
    if (!entry.contains("expected") && entry.value("ok", true))
      throw std::invalid_argument("no \"expected\" frames, and not a request to refuse (\"ok\": false)");
  };
  EXPECT_EQ(refusal("{\"text\":\"a\",\"ok\":false}\n{\"text\":\"b\"}", shape),
            "c.jsonl:2: no \"expected\" frames, and not a request to refuse (\"ok\": false)");
}

TEST(Corpus, ALimitReadsOnlyTheFirstLines) {
  CorpusShape shape = commands;
  shape.limit = 2;
  auto corpus = read_corpus_text("c.jsonl", "{\"text\":\"a\"}\n\n{\"text\":\"b\"}\nnot read", shape);
  EXPECT_EQ(corpus.lines.size(), 2U);
  shape.limit = 3;
  EXPECT_EQ(refusal("{\"text\":\"a\"}\n\n{\"text\":\"b\"}\nnot read", shape).substr(0, 10), "c.jsonl:4:");
}

TEST(Corpus, AFileIsReadWholeAndAMissingOneIsAnError) {
  auto path = std::filesystem::temp_directory_path() / "errand_corpus_test.jsonl";
  std::ofstream(path, std::ios::binary) << "{\"text\":\"go to the kitchen\"}\n{\"text\":\"find a cup\"}\n";
  auto corpus = read_corpus(path, commands);
  EXPECT_EQ(corpus.name, path.string());
  EXPECT_EQ(corpus.lines.size(), 2U);
  std::filesystem::remove(path);
  try {
    (void)read_corpus(path, commands);
    FAIL() << "a missing corpus was read";
  } catch (const LoadError& error) {
    EXPECT_EQ(error.where().file, path.string());
    EXPECT_EQ(error.reason(), "cannot read the corpus");
  }
}

}  // namespace
}  // namespace errand
