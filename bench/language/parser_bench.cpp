// Parser speed: commands per second over the GPSR dev corpus (one core), the time to build the
// lexicon for the Incheon vocabulary, and the frames' JSON. Figures go into docs/performance.md.
#include <benchmark/benchmark.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "errand/language/json.hpp"
#include "errand/language/language_file.hpp"
#include "errand/language/parser.hpp"

namespace {

const std::string root = ERRAND_SOURCE_DIR;

const errand::language::Vocabulary& vocabulary() {
  static const auto instance = errand::language::load_vocabulary(root + "/data/corpora/vocabularies/incheon2026.yaml");
  return instance;
}
const errand::language::LanguageFile& language() {
  static const auto instance = errand::language::load_language_file(root + "/data/language/en.yaml");
  return instance;
}

std::vector<std::string> corpus(const std::string& file) {
  std::vector<std::string> texts;
  std::ifstream in(root + "/data/corpora/" + file);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) texts.push_back(nlohmann::json::parse(line)["text"].get<std::string>());
  return texts;
}

void BM_BuildLexicon(benchmark::State& state) {
  for (auto _ : state) {
    errand::language::Lexicon lexicon(vocabulary(), language());
    benchmark::DoNotOptimize(lexicon.phrase_count());
  }
}
BENCHMARK(BM_BuildLexicon)->Unit(benchmark::kMillisecond);

void BM_LoadLanguageFileAndBuild(benchmark::State& state) {
  for (auto _ : state) {
    auto file = errand::language::load_language_file(root + "/data/language/en.yaml");
    errand::language::Lexicon lexicon(vocabulary(), file);
    benchmark::DoNotOptimize(lexicon.phrase_count());
  }
}
BENCHMARK(BM_LoadLanguageFileAndBuild)->Unit(benchmark::kMillisecond);

void parse_corpus(benchmark::State& state, const std::string& file, bool json) {
  static const errand::language::Parser parser(vocabulary(), language());
  const auto texts = corpus(file);
  std::size_t i = 0;
  for (auto _ : state) {
    auto result = parser.parse(texts[i++ % texts.size()]);
    if (json) {
      auto text = errand::language::to_json(result).dump();
      benchmark::DoNotOptimize(text.data());
    }
    benchmark::DoNotOptimize(result.steps.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_ParseDevCorpus(benchmark::State& state) { parse_corpus(state, "gpsr-incheon2026-dev.jsonl", false); }
BENCHMARK(BM_ParseDevCorpus);
void BM_ParseDevCorpusToJson(benchmark::State& state) { parse_corpus(state, "gpsr-incheon2026-dev.jsonl", true); }
BENCHMARK(BM_ParseDevCorpusToJson);
void BM_ParseRewordings(benchmark::State& state) { parse_corpus(state, "rewordings.jsonl", false); }
BENCHMARK(BM_ParseRewordings);

void BM_ParseLongGarbage(benchmark::State& state) {
  static const errand::language::Parser parser(vocabulary(), language());
  std::string text;
  for (int i = 0; i < 390; ++i) text += "blorf ";
  for (auto _ : state) benchmark::DoNotOptimize(parser.parse(text).ok);
}
BENCHMARK(BM_ParseLongGarbage)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
