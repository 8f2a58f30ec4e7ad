// espeak-ng through its C library in synchronous mode: espeak_Synth returns once every sample has
// been handed to the callback, which appends them to the buffer of the call in progress.

#include "errand/voice/synthesizer.hpp"

#include <espeak-ng/speak_lib.h>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <stdexcept>
#include <string>

namespace errand::voice {
namespace {

// espeak-ng keeps its state in globals; this mutex guards every call into it.
std::mutex& espeak_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The samples of the synthesis in progress (only touched with espeak_mutex held).
std::vector<std::int16_t>* current_buffer = nullptr;
int espeak_sample_rate = 0;  // 0: not initialised yet

int collect_samples(short* samples, int count, espeak_EVENT* /*events*/) {
  if (samples != nullptr && count > 0 && current_buffer != nullptr) {
    current_buffer->insert(current_buffer->end(), samples, samples + count);
  }
  return 0;  // 0: go on synthesising
}

// Called with espeak_mutex held.
void initialise_espeak() {
  if (espeak_sample_rate > 0) return;
  // DONT_EXIT: without it espeak-ng calls exit() when its data is missing.
  const int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_DONT_EXIT);
  if (rate <= 0) {
    throw SpeechError("espeak-ng could not be initialised (is espeak-ng-data installed? ESPEAK_DATA_PATH points to it)");
  }
  espeak_SetSynthCallback(collect_samples);
  espeak_sample_rate = rate;
}

struct VoiceName {
  std::string language;    // what errand users type: "en-gb"
  std::string identifier;  // what espeak_SetVoiceByName loads: "gmw/en"
};

// Every language of every installed voice (called with espeak_mutex held). espeak-ng's
// SetVoiceByName knows voices by file identifier or display name, not always by language
// ("en-gb" is the file "gmw/en"), so errand maps the language names to identifiers itself.
std::vector<VoiceName> installed_voices(bool english_only) {
  std::vector<VoiceName> names;
  const espeak_VOICE** voices = espeak_ListVoices(nullptr);
  for (; voices != nullptr && *voices != nullptr; ++voices) {
    if ((*voices)->identifier == nullptr) continue;
    // languages: (priority byte, NUL-terminated name) pairs, ended by a zero priority byte.
    const char* entry = (*voices)->languages;
    while (entry != nullptr && *entry != 0) {
      const std::string language(entry + 1);
      if (!english_only || language == "en" || language.rfind("en-", 0) == 0) {
        names.push_back({language, (*voices)->identifier});
      }
      entry += 1 + language.size() + 1;
    }
  }
  // The first voice listed for a language wins, as in espeak-ng's own language lookup.
  std::stable_sort(names.begin(), names.end(), [](const VoiceName& a, const VoiceName& b) { return a.language < b.language; });
  names.erase(std::unique(names.begin(), names.end(),
                          [](const VoiceName& a, const VoiceName& b) { return a.language == b.language; }),
              names.end());
  return names;
}

std::vector<std::string> voice_languages(bool english_only) {
  std::vector<std::string> languages;
  for (const auto& voice : installed_voices(english_only)) languages.push_back(voice.language);
  return languages;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

bool is_blank(std::string_view text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

void check_settings(const VoiceSettings& settings) {
  if (settings.words_per_minute < espeakRATE_MINIMUM || settings.words_per_minute > espeakRATE_MAXIMUM) {
    throw std::invalid_argument("speech rate " + std::to_string(settings.words_per_minute) +
                                " words per minute is outside espeak-ng's 80 to 450");
  }
  if (settings.pitch < 0 || settings.pitch > 100) {
    throw std::invalid_argument("pitch " + std::to_string(settings.pitch) + " is outside 0 to 100");
  }
  if (settings.voice.empty()) throw SpeechError("no voice given; English voices: " + joined(voice_languages(true)));
}

// Selects the voice by language ("en-gb"), identifier ("gmw/en") or display name, with an
// optional "+variant"; called with espeak_mutex held.
void select_voice(const std::string& voice) {
  const auto plus = voice.find('+');
  const std::string base = voice.substr(0, plus);
  const std::string variant = plus == std::string::npos ? "" : voice.substr(plus);
  std::string identifier = base;
  for (const auto& known : installed_voices(false)) {
    if (known.language == base) identifier = known.identifier;
  }
  if (espeak_SetVoiceByName((identifier + variant).c_str()) != EE_OK) {
    throw SpeechError("espeak-ng has no voice '" + voice + "'; English voices: " + joined(voice_languages(true)));
  }
}

}  // namespace

Synthesizer::Synthesizer() {
  const std::lock_guard lock(espeak_mutex());
  initialise_espeak();
}

Audio Synthesizer::synthesize(std::string_view text, const VoiceSettings& settings) {
  check_settings(settings);
  const std::lock_guard lock(espeak_mutex());
  initialise_espeak();
  select_voice(settings.voice);
  espeak_SetParameter(espeakRATE, settings.words_per_minute, 0);
  espeak_SetParameter(espeakPITCH, settings.pitch, 0);

  Audio native;
  native.sample_rate = espeak_sample_rate;
  if (is_blank(text)) return Audio{};
  const std::string terminated(text);  // espeak-ng wants a NUL-terminated string
  current_buffer = &native.samples;
  const espeak_ERROR result = espeak_Synth(terminated.c_str(), terminated.size() + 1, 0, POS_CHARACTER, 0,
                                           espeakCHARS_UTF8, nullptr, nullptr);
  espeak_Synchronize();
  current_buffer = nullptr;
  if (result != EE_OK) throw SpeechError("espeak-ng failed to synthesise \"" + terminated + "\"");
  if (native.sample_rate == recognition_sample_rate) return native;
  return resample(native, recognition_sample_rate);
}

void Synthesizer::check(const VoiceSettings& settings) {
  check_settings(settings);
  const std::lock_guard lock(espeak_mutex());
  initialise_espeak();
  select_voice(settings.voice);
}

std::vector<std::string> Synthesizer::english_voices() {
  const std::lock_guard lock(espeak_mutex());
  initialise_espeak();
  return voice_languages(true);
}

}  // namespace errand::voice
