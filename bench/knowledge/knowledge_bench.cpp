// Knowledge base speed: is_a queries and loading, on a generated 100 000-category DAG, on
// WordNet's noun hierarchy (/usr/share/wordnet) and on errand's default knowledge base.
// Goals: is_a at most 50 ns; loading 100 000 categories under 2 s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <algorithm>

#include "errand/knowledge/knowledge_base.hpp"
#include "errand/knowledge/wordnet.hpp"

namespace {

using errand::knowledge::CategoryId;
using errand::knowledge::CategorySpec;
using errand::knowledge::KnowledgeBase;

// A random recursive DAG, the usual model of a large taxonomy: each category's primary parent
// is a uniformly chosen earlier category (depth grows like ln n, about 12 on average here, as
// in WordNet), 5 % of the categories get one or two extra parents anywhere earlier, every
// seventh has a synonym and every tenth a property.
// With window > 0 the primary parent is one of the window most recent categories instead: a
// deliberately unrealistic, very deep hierarchy (mean depth in the thousands) that shows the
// cost of the interval index when DAG links cross long chains.
std::vector<CategorySpec> generated_specs(std::size_t size, std::size_t window = 0) {
  std::mt19937 random(42);
  std::vector<CategorySpec> specs(size);
  for (std::size_t i = 0; i < size; ++i) {
    auto& spec = specs[i];
    spec.name = "category_" + std::to_string(i);
    if (i % 7 == 0) spec.synonyms = {"word " + std::to_string(i)};
    if (i % 10 == 0) spec.properties["weight"] = static_cast<std::int64_t>(i);
    if (i == 0) continue;
    std::vector<std::size_t> parents{window == 0 ? random() % i : i - 1 - random() % std::min(i, window)};
    if (random() % 100 < 5) {
      for (std::size_t extra = 1 + random() % 2; extra > 0; --extra) {
        auto p = random() % i;
        if (std::find(parents.begin(), parents.end(), p) == parents.end()) parents.push_back(p);
      }
    }
    for (auto p : parents) spec.parents.push_back("category_" + std::to_string(p));
  }
  return specs;
}

const std::vector<CategorySpec>& generated() {
  static const auto specs = generated_specs(100000);
  return specs;
}

const std::string& generated_yaml() {
  static const auto yaml = errand::knowledge::to_yaml(generated());
  return yaml;
}

const KnowledgeBase& generated_kb() {
  static const auto kb = KnowledgeBase::from_specs(generated());
  return kb;
}

bool have_wordnet() { return std::filesystem::exists(errand::knowledge::default_wordnet_dir() / "data.noun"); }

const std::vector<CategorySpec>& wordnet_specs() {
  static const auto specs = errand::knowledge::import_wordnet_nouns(errand::knowledge::default_wordnet_dir());
  return specs;
}

// Random query pairs, half of them true (b an ancestor of a), so branch prediction cannot learn.
std::vector<std::pair<CategoryId, CategoryId>> query_pairs(const KnowledgeBase& kb) {
  std::mt19937 random(7);
  std::vector<std::pair<CategoryId, CategoryId>> pairs;
  for (int i = 0; i < 4096; ++i) {
    auto a = static_cast<CategoryId>(random() % kb.size());
    auto up = kb.ancestors(a);
    CategoryId b = (i % 2 == 0 && !up.empty()) ? up[random() % up.size()] : static_cast<CategoryId>(random() % kb.size());
    pairs.emplace_back(a, b);
  }
  return pairs;
}

void run_is_a(benchmark::State& state, const KnowledgeBase& kb) {
  auto pairs = query_pairs(kb);
  std::size_t next = 0;
  std::size_t yes = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[next++ & 4095];
    bool answer = kb.is_a(a, b);
    benchmark::DoNotOptimize(answer);
    yes += answer ? 1 : 0;
  }
  state.counters["true_share"] = static_cast<double>(yes) / static_cast<double>(state.iterations());
  state.counters["categories"] = static_cast<double>(kb.size());
  state.counters["extra_intervals"] = static_cast<double>(kb.index_stats().extra_intervals);
  double depth = 0;
  for (CategoryId id = 0; id < kb.size(); ++id) depth += static_cast<double>(kb.depth(id));
  state.counters["mean_depth"] = depth / static_cast<double>(kb.size());
}

void BM_IsA_Generated100k(benchmark::State& state) { run_is_a(state, generated_kb()); }
BENCHMARK(BM_IsA_Generated100k);

void BM_IsA_DeepGenerated100k(benchmark::State& state) {
  static const auto kb = KnowledgeBase::from_specs(generated_specs(100000, 50));
  run_is_a(state, kb);
}
BENCHMARK(BM_IsA_DeepGenerated100k);

void BM_Load_DeepGenerated100k_FromSpecs(benchmark::State& state) {
  static const auto deep = generated_specs(100000, 50);
  for (auto _ : state) {
    auto specs = deep;
    auto kb = KnowledgeBase::from_specs(std::move(specs));
    benchmark::DoNotOptimize(kb.size());
  }
}
BENCHMARK(BM_Load_DeepGenerated100k_FromSpecs)->Unit(benchmark::kMillisecond);

void BM_Load_Generated100k_FromSpecs(benchmark::State& state) {
  for (auto _ : state) {
    auto specs = generated();  // the copy is part of what a caller pays
    auto kb = KnowledgeBase::from_specs(std::move(specs));
    benchmark::DoNotOptimize(kb.size());
  }
}
BENCHMARK(BM_Load_Generated100k_FromSpecs)->Unit(benchmark::kMillisecond);

void BM_Load_Generated100k_FromYaml(benchmark::State& state) {
  const auto& yaml = generated_yaml();
  for (auto _ : state) {
    auto kb = KnowledgeBase::load_from_string(yaml, "generated.yaml");
    benchmark::DoNotOptimize(kb.size());
  }
  state.counters["yaml_bytes"] = static_cast<double>(yaml.size());
}
BENCHMARK(BM_Load_Generated100k_FromYaml)->Unit(benchmark::kMillisecond);

void BM_IsA_WordNet(benchmark::State& state) {
  if (!have_wordnet()) {
    state.SkipWithError("wordnet-base not installed");
    return;
  }
  static const auto kb = KnowledgeBase::from_specs(wordnet_specs());
  run_is_a(state, kb);
}
BENCHMARK(BM_IsA_WordNet);

void BM_Import_WordNet_DataNoun(benchmark::State& state) {
  if (!have_wordnet()) {
    state.SkipWithError("wordnet-base not installed");
    return;
  }
  for (auto _ : state) {
    auto specs = errand::knowledge::import_wordnet_nouns(errand::knowledge::default_wordnet_dir());
    benchmark::DoNotOptimize(specs.size());
  }
}
BENCHMARK(BM_Import_WordNet_DataNoun)->Unit(benchmark::kMillisecond);

void BM_Load_WordNet_FromSpecs(benchmark::State& state) {
  if (!have_wordnet()) {
    state.SkipWithError("wordnet-base not installed");
    return;
  }
  for (auto _ : state) {
    auto specs = wordnet_specs();
    auto kb = KnowledgeBase::from_specs(std::move(specs));
    benchmark::DoNotOptimize(kb.size());
  }
}
BENCHMARK(BM_Load_WordNet_FromSpecs)->Unit(benchmark::kMillisecond);

void BM_Load_WordNet_FromYaml(benchmark::State& state) {
  if (!have_wordnet()) {
    state.SkipWithError("wordnet-base not installed");
    return;
  }
  static const auto yaml = errand::knowledge::to_yaml(wordnet_specs());
  for (auto _ : state) {
    auto kb = KnowledgeBase::load_from_string(yaml, "wordnet.yaml");
    benchmark::DoNotOptimize(kb.size());
  }
  state.counters["yaml_bytes"] = static_cast<double>(yaml.size());
}
BENCHMARK(BM_Load_WordNet_FromYaml)->Unit(benchmark::kMillisecond);

void BM_Load_Default(benchmark::State& state) {
  for (auto _ : state) {
    auto kb = KnowledgeBase::load_default();
    benchmark::DoNotOptimize(kb.size());
  }
}
BENCHMARK(BM_Load_Default)->Unit(benchmark::kMillisecond);

void BM_Find_Default(benchmark::State& state) {
  static const auto kb = KnowledgeBase::load_default();
  const char* words[] = {"raising their left arm", "Fridges", "t shirts", "what day is tomorrow", "unicorn"};
  std::size_t next = 0;
  for (auto _ : state) benchmark::DoNotOptimize(kb.find(words[next++ % 5]));
}
BENCHMARK(BM_Find_Default);

}  // namespace

BENCHMARK_MAIN();
