// Reading MLLR transforms (sphinxtrain's text format) and the feature streams they must fit.
#include "errand/voice/mllr.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <utility>

#include "errand/common/atomic_file.hpp"
#include "errand/common/error.hpp"

namespace errand::voice {

namespace {

// One class: pocketsphinx 5prealpha applies the first class of a transform to every Gaussian and
// ignores the others (gauden_mllr_transform), so a transform of several would apply in part.
constexpr std::size_t most_classes = 1;
// Counts beyond these are no transform sphinxtrain makes for a model errand can load.
constexpr std::size_t most_streams = 16;
constexpr std::size_t longest_stream = 256;
// Means are tens at most; pocketsphinx reads every value into a 32-bit float, where a mean moved
// by 1e300 becomes infinite.
constexpr double largest_value = 1e6;
// A transform of 16 streams of 256 values written with "%f" is about 7 MB (errand's model's is
// 5 KB); a larger file is no transform (a device, or the wrong file).
constexpr std::uintmax_t largest_file = 16 * 1024 * 1024;

// A word of the input as it may be shown in a message: at most 40 characters, and bytes that are
// no printable ASCII as \xNN (a binary file given by mistake).
std::string shown(std::string_view word) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string text;
  for (unsigned char c : word.substr(0, 40)) {
    if (c >= 0x20 && c < 0x7f) {
      text += static_cast<char>(c);
    } else {
      text += "\\x";
      text += hex[c >> 4];
      text += hex[c & 0xf];
    }
  }
  return word.size() > 40 ? text + "..." : text;
}

// The white-space separated numbers of a text, with the line each one is on.
class Numbers {
 public:
  Numbers(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  [[nodiscard]] std::size_t count(const char* what, std::size_t most) {
    auto word = next(what);
    std::size_t value = 0;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc{} || end != word.data() + word.size() || value == 0 || value > most)
      fail(std::string(what) + " must be " +
           (most == 1 ? std::string("1") : "a whole number from 1 to " + std::to_string(most)) + ", got '" +
           shown(word) + "'");
    return value;
  }

  // A decimal number ("-0.25", "1.5e-3"): no hexadecimal, infinity or NaN, and small enough for a
  // 32-bit float. strtod rather than from_chars: libstdc++ 12's double from_chars is new.
  [[nodiscard]] double value(const char* what) {
    auto word = next(what);
    std::string copy(word);
    char* end = nullptr;
    double number = std::strtod(copy.c_str(), &end);
    bool decimal = copy.find_first_not_of("0123456789+-.eE") == std::string::npos;
    if (!decimal || end != copy.c_str() + copy.size() || !std::isfinite(number) ||
        std::abs(number) > largest_value)
      fail(std::string(what) + " must be a decimal number no larger than 1e6, got '" + shown(word) + "'");
    return number;
  }

  // Fails at the line of the last word read.
  [[noreturn]] void fail(const std::string& reason) const {
    throw LoadError({source_, last_line_, 0}, "MLLR transform: " + reason);
  }

  void expect_end() {
    skip_space();
    if (at_ >= text_.size()) return;
    last_line_ = line_;
    auto rest = text_.substr(at_);
    fail("unexpected text after the transform: '" + shown(rest.substr(0, rest.find_first_of(" \t\r\n"))) +
         "'");
  }

 private:
  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) != 0) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
  }

  std::string_view next(const char* what) {
    skip_space();
    if (at_ >= text_.size()) fail(std::string("the file ends where ") + what + " should be");
    last_line_ = line_;
    std::size_t begin = at_;
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) == 0) ++at_;
    return text_.substr(begin, at_ - begin);
  }

  std::string_view text_;
  std::string source_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;       // of the next character
  std::size_t last_line_ = 1;  // of the last word read
};

std::vector<double> values(Numbers& numbers, std::size_t how_many, const char* what) {
  std::vector<double> read;
  for (std::size_t i = 0; i < how_many; ++i) read.push_back(numbers.value(what));
  return read;
}

}  // namespace

std::vector<std::size_t> MllrTransform::stream_lengths() const {
  std::vector<std::size_t> lengths;
  for (const auto& stream : streams) lengths.push_back(stream.length);
  return lengths;
}

MllrTransform parse_mllr(std::string_view text, const std::string& source) {
  Numbers numbers(text, source);
  MllrTransform transform;
  transform.classes = numbers.count("the number of classes", most_classes);
  auto stream_count = numbers.count("the number of feature streams", most_streams);
  for (std::size_t s = 0; s < stream_count; ++s) {
    MllrStream stream;
    stream.length = numbers.count("a stream's length", longest_stream);
    for (std::size_t c = 0; c < transform.classes; ++c) {
      stream.matrices.push_back(values(numbers, stream.length * stream.length, "a value of the matrix A"));
      stream.offsets.push_back(values(numbers, stream.length, "a value of the offset b"));
      stream.scales.push_back(values(numbers, stream.length, "a value of the variance scale h"));
      // h scales the variances: mllr_solve writes 1, and none may be 0 or below.
      for (double scale : stream.scales.back())
        if (scale <= 0) numbers.fail("a variance scale h must be above 0, got " + std::to_string(scale));
    }
    transform.streams.push_back(std::move(stream));
  }
  numbers.expect_end();
  return transform;
}

MllrTransform read_mllr(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error))
    throw LoadError({file.string(), 0, 0}, "cannot read the MLLR transform: no such file");
  if (!std::filesystem::is_regular_file(file, error))
    throw LoadError({file.string(), 0, 0}, "is no MLLR transform: not a regular file");
  if (std::filesystem::file_size(file, error) > largest_file)
    throw LoadError({file.string(), 0, 0},
                    "is no MLLR transform: larger than " + std::to_string(largest_file) + " bytes");
  return parse_mllr(read_file(file), file.string());
}

std::vector<std::size_t> model_stream_lengths(const std::filesystem::path& acoustic_model) {
  // Where pocketsphinx itself takes the streams from: the header of the Gaussian means. After
  // sphinxbase's text lines and byte-order mark come the number of codebooks, of streams and of
  // densities, then each stream's length, as 32-bit integers.
  auto means = acoustic_model / "means";
  std::ifstream in(means, std::ios::binary);
  if (!in) throw LoadError({means.string(), 0, 0}, "cannot read the acoustic model's means");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  auto unreadable = [&] {
    return LoadError({means.string(), 0, 0}, "is no pocketsphinx means file: its header cannot be read");
  };
  constexpr std::string_view end_of_header = "endhdr\n";
  auto at = head.find(end_of_header);
  if (at == std::string::npos) throw unreadable();
  at += end_of_header.size();
  auto word = [&](std::size_t index, bool swapped) {
    std::uint32_t value = 0;
    if (at + 4 * (index + 1) > head.size()) throw unreadable();
    std::memcpy(&value, head.data() + at + 4 * index, 4);
    return swapped ? __builtin_bswap32(value) : value;
  };
  constexpr std::uint32_t byte_order_mark = 0x11223344;
  const bool swapped = word(0, false) != byte_order_mark;
  if (swapped && word(0, true) != byte_order_mark) throw unreadable();
  const std::uint32_t streams = word(2, swapped);
  if (streams == 0 || streams > most_streams) throw unreadable();
  std::vector<std::size_t> lengths;
  for (std::uint32_t s = 0; s < streams; ++s) lengths.push_back(word(4 + s, swapped));
  return lengths;
}

}  // namespace errand::voice
