#pragma once
// How each word the recogniser may hear is pronounced, in the CMU phone set of pocketsphinx's
// en-us acoustic model: from the CMU pronouncing dictionary that ships with the model when the
// word is in it, and from espeak-ng's English letter-to-sound rules (mapped to CMU phones) when it
// is not (arena names such as "mangostane"), so that any world's names can be listened for.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace errand::voice {

class PronunciationDictionary {
 public:
  // Reads a dictionary in CMU format ("word PH1 PH2 ...", alternatives as "word(2) ..."). Throws
  // errand::LoadError naming the file and line of a malformed entry.
  explicit PronunciationDictionary(const std::filesystem::path& file);

  // Every pronunciation the dictionary gives for a lower-case word; empty when it has none.
  [[nodiscard]] const std::vector<std::string>* find(std::string_view word) const;
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  std::unordered_map<std::string, std::vector<std::string>> entries_;
};

// The CMU dictionary of the acoustic model errand uses (cmudict-en-us.dict beside it).
[[nodiscard]] std::filesystem::path default_pronunciation_dictionary();
// The pocketsphinx en-us acoustic model folder (ERRAND_SPEECH_MODEL overrides the packaged one).
[[nodiscard]] std::filesystem::path default_acoustic_model();

// espeak-ng's pronunciation of a word as CMU phones ("mangostane" -> "M AE NG G AH S T EY N").
// Empty when espeak-ng gives nothing that maps. espeak-ng is process-global; this holds errand's
// espeak mutex while it runs.
[[nodiscard]] std::string espeak_pronunciation(std::string_view word);

// espeak-ng's ASCII phoneme mnemonics ("m'aNg@st,eIn") to CMU phones; unknown symbols are skipped.
[[nodiscard]] std::string espeak_to_cmu(std::string_view espeak_phonemes);

// A dictionary in CMU format for exactly these words: entries from `known` where it has them,
// espeak-ng's otherwise. Words nobody can pronounce are left out and listed in *missing.
[[nodiscard]] std::string pronunciation_entries(const std::vector<std::string>& words,
                                                const PronunciationDictionary& known,
                                                std::vector<std::string>* missing = nullptr);

}  // namespace errand::voice
