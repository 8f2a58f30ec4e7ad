// WordNet data.noun reader. One line per synset (see wndb(5)):
//   offset lex_filenum ss_type w_cnt word lex_id [word lex_id...] p_cnt [ptr...] | gloss
// w_cnt is two hex digits, lex_id one hex digit, p_cnt three decimal digits, each pointer
// "symbol offset pos source/target". Lines starting with two spaces are the licence header.
#include "errand/knowledge/wordnet.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <unordered_map>

namespace errand::knowledge {

namespace {

struct Synset {
  std::string offset;
  std::vector<std::string> lemmas;
  std::vector<std::string> parent_offsets;
  std::string gloss;
  std::size_t line = 0;
};

class LineReader {
 public:
  LineReader(std::string_view line, const std::string& file, std::size_t number)
      : line_(line), file_(file), number_(number) {}

  std::string_view word(const char* what) {
    while (at_ < line_.size() && line_[at_] == ' ') ++at_;
    std::size_t start = at_;
    while (at_ < line_.size() && line_[at_] != ' ') ++at_;
    if (start == at_) fail(std::string("missing ") + what);
    return line_.substr(start, at_ - start);
  }

  std::size_t number(const char* what, int base) {
    auto text = word(what);
    std::size_t value = 0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
    if (error != std::errc() || ptr != text.data() + text.size()) {
      fail(std::string("bad ") + what + " '" + std::string(text) + "'");
    }
    return value;
  }

  std::string_view rest() {
    auto bar = line_.find('|', at_);
    if (bar == std::string_view::npos) return {};
    auto gloss = line_.substr(bar + 1);
    while (!gloss.empty() && gloss.front() == ' ') gloss.remove_prefix(1);
    while (!gloss.empty() && (gloss.back() == ' ' || gloss.back() == '\r')) gloss.remove_suffix(1);
    return gloss;
  }

  [[noreturn]] void fail(const std::string& reason) const {
    throw LoadError({file_, number_}, "malformed WordNet synset line: " + reason);
  }

 private:
  std::string_view line_;
  const std::string& file_;
  std::size_t number_;
  std::size_t at_ = 0;
};

bool is_offset(std::string_view text) {
  return text.size() == 8 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Synset read_synset(std::string_view line, const std::string& file, std::size_t number) {
  LineReader reader(line, file, number);
  Synset synset;
  synset.line = number;
  synset.offset = std::string(reader.word("synset offset"));
  if (!is_offset(synset.offset)) reader.fail("synset offset '" + synset.offset + "' is not 8 digits");
  reader.number("lexicographer file number", 10);
  auto type = reader.word("synset type");
  if (type != "n") reader.fail("synset type '" + std::string(type) + "' is not a noun (n)");
  std::size_t word_count = reader.number("word count", 16);
  if (word_count == 0) reader.fail("a synset without words");
  for (std::size_t i = 0; i < word_count; ++i) {
    std::string lemma(reader.word("word"));
    for (char& c : lemma) {
      if (c == '_') c = ' ';
    }
    synset.lemmas.push_back(std::move(lemma));
    reader.number("lex_id", 16);
  }
  std::size_t pointer_count = reader.number("pointer count", 10);
  for (std::size_t i = 0; i < pointer_count; ++i) {
    auto symbol = reader.word("pointer symbol");
    auto target = reader.word("pointer offset");
    auto pos = reader.word("pointer part of speech");
    reader.word("pointer source/target");
    if ((symbol == "@" || symbol == "@i") && pos == "n") {
      if (!is_offset(target)) reader.fail("pointer offset '" + std::string(target) + "' is not 8 digits");
      synset.parent_offsets.emplace_back(target);
    }
  }
  synset.gloss = std::string(reader.rest());
  return synset;
}

}  // namespace

std::filesystem::path default_wordnet_dir() { return "/usr/share/wordnet"; }

std::vector<CategorySpec> import_wordnet_nouns(const std::filesystem::path& wordnet_dir, const WordNetOptions& options) {
  auto file = wordnet_dir / "data.noun";
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string()}, "cannot open WordNet noun data (is wordnet-base installed?)");
  const std::string file_name = file.string();

  std::vector<Synset> synsets;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line.front() == ' ') continue;  // licence header
    synsets.push_back(read_synset(line, file_name, number));
  }
  if (in.bad()) throw LoadError({file_name}, "cannot read file");

  std::unordered_map<std::string, std::string> name_of_offset;
  name_of_offset.reserve(synsets.size());
  for (const auto& synset : synsets) {
    std::string name = synset.lemmas.front() + "_" + synset.offset;
    for (char& c : name) {
      if (c == ' ') c = '_';
    }
    if (!name_of_offset.emplace(synset.offset, name).second) {
      throw LoadError({file_name, synset.line}, "synset " + synset.offset + " appears twice");
    }
  }

  std::vector<CategorySpec> specs;
  specs.reserve(synsets.size());
  for (auto& synset : synsets) {
    CategorySpec spec;
    spec.name = name_of_offset[synset.offset];
    spec.singular = synset.lemmas.front();
    for (std::size_t i = 1; i < synset.lemmas.size(); ++i) {
      const auto& lemma = synset.lemmas[i];
      if (lemma != spec.singular && std::find(spec.synonyms.begin(), spec.synonyms.end(), lemma) == spec.synonyms.end()) {
        spec.synonyms.push_back(lemma);
      }
    }
    for (const auto& offset : synset.parent_offsets) {
      auto parent = name_of_offset.find(offset);
      if (parent == name_of_offset.end()) {
        throw LoadError({file_name, synset.line}, "synset " + synset.offset + " points to hypernym " + offset +
                                                      ", which is not in the file");
      }
      if (std::find(spec.parents.begin(), spec.parents.end(), parent->second) == spec.parents.end()) {
        spec.parents.push_back(parent->second);
      }
    }
    if (options.glosses && !synset.gloss.empty()) spec.properties.emplace("gloss", std::move(synset.gloss));
    spec.where = {file_name, synset.line};
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace errand::knowledge
