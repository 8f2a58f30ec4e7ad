#pragma once
// A speaker adaptation of the acoustic model: an MLLR transform of its Gaussian means, as
// sphinxtrain's mllr_solve writes it and pocketsphinx applies it (-mllr). A team makes one from
// recordings of its operator or its microphone (scripts/voice/adapt_voice.sh, docs/voice.md);
// errand reads it first, because pocketsphinx reads it with fscanf and neither says which number
// is wrong nor checks it against the model, and a transform for other streams reads past them.
//
// The text format: the number of classes, the number of feature streams, then per stream its
// length n followed, per class, by the n x n matrix A, the n-vector b and the n-vector of
// variance scales h. Numbers are separated by white space. errand takes one class, the only one
// pocketsphinx 5prealpha applies.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace errand::voice {

struct MllrStream {
  std::size_t length = 0;
  // Per class: A (length x length, row by row), b and h (length each).
  std::vector<std::vector<double>> matrices, offsets, scales;
};

struct MllrTransform {
  std::size_t classes = 0;
  std::vector<MllrStream> streams;
  // The stream lengths, in order ({13, 13, 13} for errand's model).
  [[nodiscard]] std::vector<std::size_t> stream_lengths() const;
};

// Throws LoadError naming the source and the line of what is wrong: a count that is no whole
// number or out of range, a value that is no decimal number or larger than 1e6, a variance scale
// of 0 or below, too few values or anything after them; read_mllr also for a file that is not a
// regular file or is larger than any transform.
[[nodiscard]] MllrTransform parse_mllr(std::string_view text, const std::string& source);
[[nodiscard]] MllrTransform read_mllr(const std::filesystem::path& file);

// The feature streams' lengths of a pocketsphinx acoustic model ({13, 13, 13} for Debian's en-us),
// from the header of its Gaussian means, as pocketsphinx reads them. Throws LoadError for a
// means file it cannot read.
[[nodiscard]] std::vector<std::size_t> model_stream_lengths(const std::filesystem::path& acoustic_model);

}  // namespace errand::voice
