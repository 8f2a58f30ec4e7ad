#pragma once
// errand's command generator (`errand generate`): sentences in the shapes of the RoboCup@Home GPSR
// command generator, for any world, each with the task frames it means. The shapes are the
// language file's `spoken` section (the same ones the robot listens for first); what each shape
// means is a frame template per shape in data/language/en-frames.yaml; the names come from the
// world's vocabulary. No phrase is in code: another language file or world gives other commands.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "errand/language/language_file.hpp"
#include "errand/language/vocabulary.hpp"

namespace errand::language {

// What the alternatives of the spoken rules mean, as loaded from a frames file.
struct ShapeMeaning {
  std::string type;               // the command kind (command alternatives only)
  nlohmann::ordered_json let;     // names for the rules after this one's references (object or null)
  nlohmann::ordered_json frames;  // a list of frame templates, or null
  nlohmann::ordered_json value;   // what the alternative stands for, or null
  std::size_t line = 0;           // where in the frames file, for messages
};

struct ShapeMeanings {
  std::filesystem::path file;
  // rule -> shape text -> meaning
  std::map<std::string, std::map<std::string, ShapeMeaning>> rules;
  // rule -> "vowel": its first alternative before a consonant, the second before a vowel
  std::map<std::string, std::string> pick_by_next_word;
};

// Reads a frames file. Throws errand::LoadError with file and line for a bad shape or template.
[[nodiscard]] ShapeMeanings load_shape_meanings(const std::filesystem::path& file);
// data_dir()/language/en-frames.yaml
[[nodiscard]] std::filesystem::path default_shape_meanings_file();

struct GeneratedCommand {
  std::string id;
  std::string text;
  std::string type;
  nlohmann::ordered_json expected;  // a list of frames as docs/command-frames.md's JSON
};

struct GeneratorOptions {
  // The first phrases of each word list of the language file a command may use (verbs,
  // prepositions, ...); 0: all. The language file lists the usual words first.
  std::size_t phrases_per_list = 2;
  // Command kinds to generate ("goToLoc", ...); empty: every kind.
  std::set<std::string> kinds;
  std::string id_prefix = "gen";
};

class CommandGenerator {
 public:
  // Checks that every spoken shape the commands can reach has a meaning and every meaning a
  // shape; throws errand::LoadError (the frames file and line, or the rule) when not, and
  // std::invalid_argument for a kind no command shape has.
  CommandGenerator(const Vocabulary& vocabulary, const LanguageFile& language, const ShapeMeanings& meanings,
                   GeneratorOptions options = {});
  ~CommandGenerator();
  CommandGenerator(CommandGenerator&&) noexcept;
  CommandGenerator& operator=(CommandGenerator&&) noexcept;

  // The command numbered `index` of the sequence for `seed`: the same seed and index always
  // give the same command.
  [[nodiscard]] GeneratedCommand generate(std::uint64_t seed, std::size_t index) const;
  // The kinds this world can say (a world without person names has no "meetPrsAtBeac").
  [[nodiscard]] std::vector<std::string> kinds() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A generated command as one JSON line: {"id", "text", "type", "expected"}.
[[nodiscard]] nlohmann::ordered_json to_json(const GeneratedCommand& command);

}  // namespace errand::language
