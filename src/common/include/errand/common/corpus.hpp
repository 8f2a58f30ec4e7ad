#pragma once
// A corpus: JSON lines, one object a line. Every corpus errand reads comes through here: the
// GPSR and everyday-request corpora of `eval run`, `eval parse`, `eval mutate`, `eval gpsr` and
// `eval listen`, the texts of `parse --jsonl`, the WAV lists of `listen --jsonl`, the rewordings
// a language model is built from, and the studio's uploaded evaluations.
//
// One policy for all of them (docs/evaluation.md, "Corpus files"):
// - a corpus is read and checked whole before any of its lines is used;
// - a line that is not a JSON object, is nested deeper than any command needs, lacks a field
//   the reader needs, has a field of the wrong kind, or fails the reader's own check is refused:
//   read_corpus throws a LoadError naming the file, the line (and for bad JSON the column) and
//   what is wrong;
// - blank lines are skipped, and nothing else is.
// So no figure is ever computed from part of a corpus, a typo is never counted as the robot's
// failure, and no line is dropped without a word.
//
//   auto corpus = errand::read_corpus(path, {.fields = {{"text", errand::FieldKind::string, true}}});
//   for (const auto& line : corpus.lines) use(line.entry["text"]);

#include <cstddef>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "errand/common/error.hpp"

namespace errand {

enum class FieldKind {
  string,
  text /* a string with more than blanks */,
  boolean,
  number,
  array,
  object,
  any
};

// A field a reader knows. Present, it must be of its kind; required, it must be present.
struct CorpusField {
  std::string name;
  FieldKind kind = FieldKind::any;
  bool required = false;
};

struct CorpusShape {
  std::vector<CorpusField> fields = {};
  // A reader's own check of a line whose fields are as declared (the frames of "expected" are
  // frames, a line to be refused needs no frames, ...). It throws any std::exception whose
  // what() says what is wrong; the line is refused with it.
  std::function<void(const nlohmann::ordered_json& entry)> check = nullptr;
  // Read only the first `limit` non-blank lines (0: all of them); the rest is not looked at.
  std::size_t limit = 0;
};

struct CorpusLine {
  std::size_t number = 0;        // 1-based line of the file
  nlohmann::ordered_json entry;  // a JSON object, as written (its keys in their order)

  // The string field `name`, or `otherwise` when the line has none.
  [[nodiscard]] std::string string(const std::string& name, const std::string& otherwise = "") const;
};

struct Corpus {
  std::string name;  // the file (or, for a text, the name it was given)
  std::vector<CorpusLine> lines;

  [[nodiscard]] SourceLocation where(const CorpusLine& line) const { return {name, line.number, 0}; }
};

// Deeper than any command line needs: refused before it is copied or dumped (both recurse).
inline constexpr int max_corpus_line_depth = 64;

// The corpus in `file`. Throws LoadError when the file cannot be read or a line is refused.
[[nodiscard]] Corpus read_corpus(const std::filesystem::path& file, const CorpusShape& shape);

// The corpus written in `text` (an upload, a test), named `name` in its errors.
[[nodiscard]] Corpus read_corpus_text(std::string name, std::string_view text, const CorpusShape& shape);

}  // namespace errand
