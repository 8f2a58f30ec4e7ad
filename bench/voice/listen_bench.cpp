// Recognition speed on one core: the real-time factor over a handful of commands synthesized by
// espeak-ng (the goal is <= 0.1): the default (spoken shapes, phone loop, word confidences, the
// language model with its n-best list when the shapes do not fit), without confidences, with the
// clause grammar only, for reworded commands, and for generator, reworded and everyday commands
// in each voice errand is measured in (en-us, en-gb, en-us+f3); and the time to build the command
// grammar of a world. Figures go into
// docs/performance.md ("Voice").
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "errand/language/language_file.hpp"
#include "errand/language/world_vocabulary.hpp"
#include "errand/voice/listener.hpp"
#include "errand/voice/synthesizer.hpp"

namespace {

const std::string root = ERRAND_SOURCE_DIR;

const errand::language::Vocabulary& vocabulary() {
  static const auto instance = errand::language::vocabulary_for_world(root + "/data/worlds/incheon2026");
  return instance;
}
const errand::language::LanguageFile& language() {
  static const auto instance = errand::language::load_language_file(root + "/data/language/en.yaml");
  return instance;
}

std::vector<errand::voice::Audio> synthesize(const std::vector<const char*>& texts, const std::string& voice = "en-us") {
  std::vector<errand::voice::Audio> spoken;
  errand::voice::Synthesizer synthesizer;
  errand::voice::VoiceSettings settings;
  settings.voice = voice;
  for (const char* text : texts) spoken.push_back(synthesizer.synthesize(text, settings));
  return spoken;
}

// Generator commands, reworded commands and everyday requests in one voice: what a robot hears
// in a GPSR test, for the real-time factor of every voice errand is measured in.
const std::vector<errand::voice::Audio>& mixed_commands(const std::string& voice) {
  static std::map<std::string, std::vector<errand::voice::Audio>> by_voice;
  auto& audio = by_voice[voice];
  if (audio.empty())
    audio = synthesize({"Take a plate from the tv stand and deliver it to Robin in the bedroom",
                        "Tell me how many fabrics there are on the dinner table",
                        "Meet Angel at the dishwasher then look for them in the laundry",
                        "Could you please take a plate from the tv stand and give it to Robin who is in the bedroom",
                        "Hey robot, follow the person who is waving in the kitchen",
                        "Once you are in the kitchen, grab a spoon and bring it to me",
                        "Where is the sponge?",
                        "Wait for me at the entrance, then bring me a coke"},
                       voice);
  return audio;
}

const std::vector<errand::voice::Audio>& commands() {
  static const auto audio = synthesize({"Take a plate from the tv stand and deliver it to Robin in the bedroom",
                                        "Tell me how many fabrics there are on the dinner table",
                                        "Lead the person wearing a white t shirt from the laundry trash bin to the counter",
                                        "Go to the bedroom then find a mangostane and get it and deliver it to me",
                                        "Meet Angel at the dishwasher then look for them in the laundry"});
  return audio;
}

const std::vector<errand::voice::Audio>& reworded_commands() {
  static const auto audio = synthesize({"Could you please take a plate from the tv stand and deliver it to Robin in the bedroom",
                                        "Please take the plate from the tv stand and then give it to Robin who is in the bedroom",
                                        "Hey robot, follow the person who is waving in the kitchen"});
  return audio;
}

enum class Setup { defaults, no_confidence, clauses_only };

errand::voice::Listener& listener(Setup setup) {
  static std::unique_ptr<errand::voice::Listener> slots[3];
  auto& slot = slots[static_cast<int>(setup)];
  if (!slot) {
    errand::voice::ListenerOptions options;
    options.recognizer.word_confidence = setup != Setup::no_confidence;
    options.grammar.shapes = setup != Setup::clauses_only;
    options.rewordings = root + "/data/corpora/rewordings.jsonl";
    slot = std::make_unique<errand::voice::Listener>(vocabulary(), language(), options);
  }
  return *slot;
}

void recognise(benchmark::State& state, Setup setup, const std::vector<errand::voice::Audio>& spoken) {
  auto& ear = listener(setup);
  double cpu = 0, audio = 0;
  for (auto _ : state) {
    for (const auto& command : spoken) {
      auto understanding = ear.listen(command);
      cpu += understanding.hearing.cpu_seconds;
      audio += understanding.hearing.audio_seconds;
      benchmark::DoNotOptimize(understanding.parse.ok);
    }
  }
  state.counters["real_time_factor"] = audio > 0 ? cpu / audio : 0.0;
  state.counters["audio_seconds_per_command"] = audio / static_cast<double>(state.iterations() * spoken.size());
}

void BM_RecogniseCommands(benchmark::State& state) { recognise(state, Setup::defaults, commands()); }
void BM_RecogniseCommandsWithoutConfidence(benchmark::State& state) { recognise(state, Setup::no_confidence, commands()); }
void BM_RecogniseCommandsClauseGrammarOnly(benchmark::State& state) { recognise(state, Setup::clauses_only, commands()); }
void BM_RecogniseRewordedCommands(benchmark::State& state) { recognise(state, Setup::defaults, reworded_commands()); }
BENCHMARK(BM_RecogniseCommands)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RecogniseCommandsWithoutConfidence)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RecogniseCommandsClauseGrammarOnly)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_RecogniseRewordedCommands)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RecogniseEveryVoice(benchmark::State& state, const char* voice) {
  recognise(state, Setup::defaults, mixed_commands(voice));
}
BENCHMARK_CAPTURE(BM_RecogniseEveryVoice, en_us, "en-us")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_RecogniseEveryVoice, en_gb, "en-gb")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(BM_RecogniseEveryVoice, en_us_f3, "en-us+f3")->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_MakeGrammar(benchmark::State& state) {
  for (auto _ : state) {
    auto grammar = errand::voice::make_speech_grammar(vocabulary(), language());
    benchmark::DoNotOptimize(grammar.key);
  }
}
BENCHMARK(BM_MakeGrammar)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
