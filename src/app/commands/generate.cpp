// `errand generate`: GPSR commands for any world, with their expected frames, as JSON lines
// (docs/gpsr-test.md). The shapes come from the language file, their meanings from the frames
// file, the names from the world and its knowledge base.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>
#include <string>

#include "command_registry.hpp"
#include "errand/common/error.hpp"
#include "errand/language/generator.hpp"
#include "errand/language/world_vocabulary.hpp"

namespace {

struct GenerateOptions {
  std::string world;
  std::string language;
  std::string frames;
  std::size_t count = 10;
  std::uint64_t seed = 1;
  std::string kinds = "gpsr";
  std::string out = "-";
};

GenerateOptions& options() {
  static GenerateOptions o;
  return o;
}

// "gpsr" is every kind of the GPSR generator's shapes; otherwise a comma-separated list of kinds.
std::set<std::string> kinds_from(const std::string& text) {
  std::set<std::string> kinds;
  if (text == "gpsr" || text.empty()) return kinds;
  std::stringstream list(text);
  for (std::string kind; std::getline(list, kind, ',');)
    if (!kind.empty()) kinds.insert(kind);
  return kinds;
}

int run() {
  const auto& o = options();
  try {
    auto world = o.world.empty() ? errand::language::default_world_dir() : std::filesystem::path(o.world);
    auto language = errand::language::load_language_file(
        o.language.empty() ? errand::language::default_language_file() : std::filesystem::path(o.language));
    auto meanings = errand::language::load_shape_meanings(
        o.frames.empty() ? errand::language::default_shape_meanings_file() : std::filesystem::path(o.frames));
    errand::language::GeneratorOptions generator_options;
    generator_options.kinds = kinds_from(o.kinds);
    errand::language::CommandGenerator generator(errand::language::vocabulary_for_world(world), language,
                                                 meanings, generator_options);
    std::FILE* out = o.out == "-" ? stdout : std::fopen(o.out.c_str(), "wb");
    if (out == nullptr) {
      spdlog::error("error: cannot write {}", o.out);
      return 2;
    }
    std::string line;
    for (std::size_t i = 0; i < o.count; ++i) {
      line = errand::language::to_json(generator.generate(o.seed, i)).dump();
      line += '\n';
      std::fwrite(line.data(), 1, line.size(), out);
    }
    bool written = std::fflush(out) == 0;
    if (out != stdout) written = std::fclose(out) == 0 && written;
    if (!written) {
      spdlog::error("error: could not write all of {}", o.out);
      return 2;
    }
    return 0;
  } catch (const errand::LoadError& e) {
    spdlog::error("error: {}", e.what());
  } catch (const std::invalid_argument& e) {
    spdlog::error("error: {}", e.what());
  }
  return 2;
}

void setup(CLI::App& root, int& exit_code) {
  auto* command = root.add_subcommand(
      "generate",
      "Write GPSR commands for a world with their expected frames, as JSON lines {id, text, type, expected}");
  auto& o = options();
  command->add_option("--world", o.world,
                      "World folder (default: data/worlds/incheon2026) or a vocabulary YAML file");
  command->add_option("--count", o.count, "Number of commands")
      ->check(CLI::Range(std::size_t{0}, std::size_t{10000000}));
  command->add_option("--seed", o.seed, "Seed; the same seed gives the same commands");
  command->add_option("--kinds", o.kinds,
                      "'gpsr' (every GPSR command kind) or a comma-separated list of kinds (goToLoc,...)");
  command->add_option("--language", o.language,
                      "Language file with the spoken shapes (default: data/language/en.yaml)");
  command->add_option("--frames", o.frames, "What each shape means (default: data/language/en-frames.yaml)");
  command->add_option("--out", o.out, "Output file (default: standard output)");
  command->callback([&exit_code] { exit_code = run(); });
}

}  // namespace

ERRAND_COMMAND(generate, setup);
