// `errand eval mutate`: a corpus whose expected frames differ from what each text says in one
// slot (object, person, place, category, info). `errand eval run` on it measures how often the
// referee says "no" to a misunderstanding carried out perfectly (docs/evaluation.md).
//
//   errand eval mutate --corpus dev.jsonl --out dev-mutated.jsonl
#include <spdlog/spdlog.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "command_registry.hpp"
#include "errand/common/error.hpp"
#include "errand/common/corpus.hpp"
#include "errand/frames/json.hpp"
#include "errand/language/json.hpp"
#include "errand/referee/corpus.hpp"
#include "errand/referee/mutate.hpp"
#include "errand/world/world_folder.hpp"
#include "simulation_run.hpp"

namespace {

struct MutateOptions {
  std::string corpus;
  std::string out = "-";
  std::string world;
  std::uint64_t seed = 1;
};

MutateOptions& options() {
  static MutateOptions shared;
  return shared;
}

int mutate_corpus(const MutateOptions& o) {
  // eval run's lines, with the frames to change required; checked before the world is loaded.
  auto shape = errand::referee::CorpusEvaluator::line_shape();
  for (auto& field : shape.fields)
    if (field.name == "expected") field.required = true;
  const auto corpus = errand::read_corpus(o.corpus, shape);
  auto folder = o.world.empty() ? errand::app::default_world_folder() : std::filesystem::path(o.world);
  auto loaded = errand::world::load_world(folder);
  std::FILE* out = o.out == "-" ? stdout : std::fopen(o.out.c_str(), "wb");
  if (out == nullptr) throw errand::LoadError({o.out, 0, 0}, "cannot write the mutated corpus");
  std::mt19937_64 random(o.seed);
  std::size_t written = 0, skipped = 0;
  for (const auto& line : corpus.lines) {
    auto entry = line.entry;
    auto frames = errand::frames::frames_from_json(entry["expected"]);
    auto mutation = errand::referee::mutate_one_slot(frames, loaded.world, random);
    if (!mutation) {
      ++skipped;
      continue;
    }
    auto expected = nlohmann::ordered_json::array();
    for (const auto& frame : mutation->frames) expected.push_back(errand::language::to_json(frame));
    entry["expected"] = expected;
    entry["mutation"] = {{"slot", mutation->slot}, {"from", mutation->from}, {"to", mutation->to}};
    std::fprintf(out, "%s\n", entry.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
    ++written;
  }
  if (out != stdout) std::fclose(out);
  spdlog::info("{} lines mutated, {} without a slot to change", written, skipped);
  return 0;
}

void setup(CLI::App& root, int& exit_code) {
  auto& o = options();
  auto& group = errand::app::eval_group(root);
  auto* command = group.add_subcommand(
      "mutate", "Write a corpus whose expected frames differ from each text in one slot");
  command->add_option("--corpus", o.corpus, "JSON lines with text and expected frames")->required();
  command->add_option("--out", o.out, "Where to write it (default: standard output)");
  command->add_option("--world", o.world,
                      "World folder whose names the changed slots take (default: data/worlds/incheon2026)");
  command->add_option("--seed", o.seed, "Seed of which slot changes to what");
  command->callback([&exit_code] { exit_code = mutate_corpus(options()); });
}

}  // namespace

ERRAND_COMMAND(eval_mutate, setup);
