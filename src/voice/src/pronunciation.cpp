// Pronunciations for the recogniser's dictionary: the CMU dictionary first, espeak-ng's
// letter-to-sound rules for the rest.
#include "errand/voice/pronunciation.hpp"

#include <espeak-ng/speak_lib.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>

#include "errand/common/error.hpp"

namespace errand::voice {

PronunciationDictionary::PronunciationDictionary(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string(), 0, 0}, "cannot read the pronunciation dictionary");
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line.starts_with(";;;")) continue;
    auto space = line.find_first_of(" \t");
    if (space == std::string::npos || space == 0)
      throw LoadError({file.string(), number, 0}, "expected a word followed by its phones");
    std::string word = line.substr(0, space);
    if (auto paren = word.find('('); paren != std::string::npos && paren > 0) word.resize(paren);
    auto phones_begin = line.find_first_not_of(" \t", space);
    if (phones_begin == std::string::npos)
      throw LoadError({file.string(), number, space + 1}, "no phones for '" + word + "'");
    std::string phones = line.substr(phones_begin);
    // Some entries carry a trailing comment ("# place, casual"); it is no phone.
    if (auto hash = phones.find('#'); hash != std::string::npos) phones.resize(hash);
    while (!phones.empty() && (phones.back() == ' ' || phones.back() == '\t')) phones.pop_back();
    if (phones.empty()) throw LoadError({file.string(), number, space + 1}, "no phones for '" + word + "'");
    entries_[word].push_back(phones);
  }
}

const std::vector<std::string>* PronunciationDictionary::find(std::string_view word) const {
  auto found = entries_.find(std::string(word));
  return found == entries_.end() ? nullptr : &found->second;
}

std::filesystem::path default_acoustic_model() {
  if (const char* model = std::getenv("ERRAND_SPEECH_MODEL"); model != nullptr && *model != '\0')
    return model;
  return std::filesystem::path(ERRAND_POCKETSPHINX_MODEL_DIR) / "en-us" / "en-us";
}

std::filesystem::path default_pronunciation_dictionary() {
  auto model = default_acoustic_model();
  auto beside = model.parent_path() / "cmudict-en-us.dict";
  if (std::filesystem::exists(beside)) return beside;
  return std::filesystem::path(ERRAND_POCKETSPHINX_MODEL_DIR) / "en-us" / "cmudict-en-us.dict";
}

namespace {

// espeak-ng's English phoneme mnemonics and the CMU phones nearest to them. Longest symbols are
// tried first, so the table lists "aI@" before "aI" before "a".
struct PhoneMapping {
  std::string_view espeak;
  std::string_view cmu;
};
constexpr std::array phone_mappings{
    PhoneMapping{"aI@", "AY ER"}, PhoneMapping{"aU@", "AW ER"}, PhoneMapping{"i@3", "IY ER"},
    PhoneMapping{"aI3", "AY ER"}, PhoneMapping{"aI", "AY"},     PhoneMapping{"aU", "AW"},
    PhoneMapping{"a#", "AH"},     PhoneMapping{"A:", "AA"},     PhoneMapping{"A@", "AA R"},
    PhoneMapping{"aa", "AE"},     PhoneMapping{"@L", "AH L"},   PhoneMapping{"@-", "AH"},
    PhoneMapping{"3:", "ER"},     PhoneMapping{"e@", "EH R"},   PhoneMapping{"eI", "EY"},
    PhoneMapping{"i@", "IH R"},   PhoneMapping{"i:", "IY"},     PhoneMapping{"I#", "IH"},
    PhoneMapping{"I2", "IH"},     PhoneMapping{"O:", "AO"},     PhoneMapping{"O@", "AO R"},
    PhoneMapping{"o@", "AO R"},   PhoneMapping{"OI", "OY"},     PhoneMapping{"oU", "OW"},
    PhoneMapping{"u:", "UW"},     PhoneMapping{"U@", "UH R"},   PhoneMapping{"0#", "AA"},
    PhoneMapping{"tS", "CH"},     PhoneMapping{"dZ", "JH"},     PhoneMapping{"t#", "T"},
    PhoneMapping{"d#", "D"},      PhoneMapping{"n-", "N"},      PhoneMapping{"l-", "L"},
    PhoneMapping{"r-", "R"},      PhoneMapping{"@", "AH"},      PhoneMapping{"3", "ER"},
    PhoneMapping{"a", "AE"},      PhoneMapping{"e", "EH"},      PhoneMapping{"E", "EH"},
    PhoneMapping{"i", "IY"},      PhoneMapping{"I", "IH"},      PhoneMapping{"0", "AA"},
    PhoneMapping{"O", "AO"},      PhoneMapping{"o", "OW"},      PhoneMapping{"u", "UW"},
    PhoneMapping{"U", "UH"},      PhoneMapping{"V", "AH"},      PhoneMapping{"p", "P"},
    PhoneMapping{"b", "B"},       PhoneMapping{"t", "T"},       PhoneMapping{"d", "D"},
    PhoneMapping{"k", "K"},       PhoneMapping{"g", "G"},       PhoneMapping{"f", "F"},
    PhoneMapping{"v", "V"},       PhoneMapping{"T", "TH"},      PhoneMapping{"D", "DH"},
    PhoneMapping{"s", "S"},       PhoneMapping{"z", "Z"},       PhoneMapping{"S", "SH"},
    PhoneMapping{"Z", "ZH"},      PhoneMapping{"h", "HH"},      PhoneMapping{"x", "HH"},
    PhoneMapping{"m", "M"},       PhoneMapping{"n", "N"},       PhoneMapping{"N", "NG"},
    PhoneMapping{"l", "L"},       PhoneMapping{"r", "R"},       PhoneMapping{"w", "W"},
    PhoneMapping{"j", "Y"},       PhoneMapping{"W", "W"},       PhoneMapping{"c", "K"},
    PhoneMapping{"C", "HH"},      PhoneMapping{"y", "IY"},      PhoneMapping{"Y", "UW"},
};

std::mutex& espeak_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::string espeak_to_cmu(std::string_view phonemes) {
  std::string out;
  std::size_t pos = 0;
  while (pos < phonemes.size()) {
    bool matched = false;
    for (const auto& mapping : phone_mappings) {
      if (phonemes.substr(pos, mapping.espeak.size()) == mapping.espeak) {
        if (!out.empty()) out += ' ';
        out += mapping.cmu;
        pos += mapping.espeak.size();
        matched = true;
        break;
      }
    }
    // Stress marks (' ,), length and syllable marks, pauses and anything unknown carry no phone.
    if (!matched) ++pos;
  }
  return out;
}

std::string espeak_pronunciation(std::string_view word) {
  std::lock_guard lock(espeak_mutex());
  static bool initialised = [] {
    return espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr, espeakINITIALIZE_DONT_EXIT) > 0 &&
           espeak_SetVoiceByName("en-us") == EE_OK;
  }();
  if (!initialised) return {};
  std::string text(word);
  const void* cursor = text.c_str();
  std::string phonemes;
  // espeak_TextToPhonemes returns one clause at a time and moves the cursor past it.
  while (cursor != nullptr) {
    const char* clause = espeak_TextToPhonemes(&cursor, espeakCHARS_UTF8, 0);
    if (clause == nullptr) break;
    phonemes += clause;
    phonemes += ' ';
  }
  return espeak_to_cmu(phonemes);
}

std::string pronunciation_entries(const std::vector<std::string>& words, const PronunciationDictionary& known,
                                  std::vector<std::string>* missing) {
  std::ostringstream out;
  for (const auto& word : words) {
    if (const auto* phones = known.find(word)) {
      for (std::size_t i = 0; i < phones->size(); ++i) {
        out << word;
        if (i > 0) out << '(' << i + 1 << ')';
        out << ' ' << (*phones)[i] << '\n';
      }
      continue;
    }
    auto phones = espeak_pronunciation(word);
    if (phones.empty()) {
      if (missing != nullptr) missing->push_back(word);
      continue;
    }
    out << word << ' ' << phones << '\n';
  }
  return out.str();
}

}  // namespace errand::voice
