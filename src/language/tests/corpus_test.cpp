// Accuracy on the corpora: the GPSR generator's commands for Incheon 2026 and for the second
// arena, and hand-written rewordings. Every failing command is printed.
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace errand::language::testing {
namespace {

struct Score {
  std::size_t total = 0;
  std::size_t passed = 0;
  std::map<std::string, std::size_t> types;
};

Score run_corpus(const Parser& parser, const std::filesystem::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << "cannot read " << file;
  Score score;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto record = nlohmann::json::parse(line);
    ++score.total;
    ++score.types[record.value("type", "")];
    auto result = parser.parse(record["text"].get<std::string>());
    std::string why;
    bool pass = result.ok && json_matches(record["expected"], steps(result), &why);
    if (pass) {
      ++score.passed;
    } else {
      ADD_FAILURE() << record.value("id", "") << " [" << record.value("type", "") << "] " << record["text"].get<std::string>()
                    << "\n  expected: " << record["expected"].dump() << "\n  got:      " << steps(result).dump()
                    << "\n  why:      " << (result.ok ? why : result.error);
    }
  }
  return score;
}

TEST(GpsrCorpus, EveryIncheonDevCommandParses) {
  auto score = run_corpus(incheon(), corpora() / "gpsr-incheon2026-dev.jsonl");
  EXPECT_EQ(score.total, 1964u);
  EXPECT_EQ(score.passed, score.total);
  EXPECT_EQ(score.types.size(), 23u) << "all 23 generator command types are in the corpus";
}

TEST(GpsrCorpus, EverySecondArenaCommandParses) {
  auto score = run_corpus(parser_for("oakridge_care_home"), corpora() / "gpsr-oakridge_care_home.jsonl");
  EXPECT_EQ(score.total, 1964u);
  EXPECT_EQ(score.passed, score.total);
}

TEST(RewordingsCorpus, EveryRewordingMeansTheSameFrames) {
  auto score = run_corpus(incheon(), corpora() / "rewordings.jsonl");
  EXPECT_GE(score.total, 150u);
  EXPECT_GE(score.types.size(), 23u) << "rewordings of every command type";
  EXPECT_EQ(score.passed, score.total);
}

}  // namespace
}  // namespace errand::language::testing
