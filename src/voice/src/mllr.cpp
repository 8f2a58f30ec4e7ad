// Reading MLLR transforms (sphinxtrain's text format) and the feature streams they must fit.
#include "errand/voice/mllr.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "errand/common/error.hpp"

namespace errand::voice {

namespace {

// Counts beyond these are no transform sphinxtrain makes for a model errand can load.
constexpr std::size_t most_classes = 64;
constexpr std::size_t most_streams = 16;
constexpr std::size_t longest_stream = 256;

// The white-space separated numbers of a text, with the line each one is on.
class Numbers {
 public:
  Numbers(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  [[nodiscard]] std::size_t count(const char* what, std::size_t most) {
    auto [word, line] = next(what);
    std::size_t value = 0;
    auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (error != std::errc{} || end != word.data() + word.size() || value == 0 || value > most)
      fail(line, std::string(what) + " must be a whole number from 1 to " + std::to_string(most) + ", got '" +
                     std::string(word) + "'");
    return value;
  }

  [[nodiscard]] double value(const char* what) {
    auto [word, line] = next(what);
    // strtod rather than from_chars: sphinxtrain writes "%f", and old libstdc++ lacks double from_chars.
    std::string copy(word);
    char* end = nullptr;
    double number = std::strtod(copy.c_str(), &end);
    if (end != copy.c_str() + copy.size() || !std::isfinite(number))
      fail(line, std::string(what) + " must be a finite number, got '" + copy + "'");
    return number;
  }

  void expect_end() {
    skip_space();
    if (at_ < text_.size())
      fail(line_, "unexpected text after the transform: '" + std::string(word_at()) + "'");
  }

 private:
  [[noreturn]] void fail(std::size_t line, const std::string& reason) const {
    throw LoadError({source_, line, 0}, "MLLR transform: " + reason);
  }

  void skip_space() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) != 0) {
      if (text_[at_] == '\n') ++line_;
      ++at_;
    }
  }

  [[nodiscard]] std::string_view word_at() const {
    std::size_t end = at_;
    while (end < text_.size() && std::isspace(static_cast<unsigned char>(text_[end])) == 0 && end - at_ < 40)
      ++end;
    return text_.substr(at_, end - at_);
  }

  std::pair<std::string_view, std::size_t> next(const char* what) {
    skip_space();
    if (at_ >= text_.size()) fail(line_, std::string("the file ends where ") + what + " should be");
    std::size_t begin = at_;
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_])) == 0) ++at_;
    return {text_.substr(begin, at_ - begin), line_};
  }

  std::string_view text_;
  std::string source_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

std::vector<double> values(Numbers& numbers, std::size_t how_many, const char* what) {
  std::vector<double> read;
  for (std::size_t i = 0; i < how_many; ++i) read.push_back(numbers.value(what));
  return read;
}

// One -svspec group ("0-12" or "0-4,8,10-12"): how many feature dimensions it takes.
std::size_t group_length(const std::string& group, const std::string& source) {
  std::size_t length = 0;
  std::istringstream in(group);
  for (std::string range; std::getline(in, range, ',');) {
    auto dash = range.find('-');
    auto number = [&](std::string_view text) {
      std::size_t value = 0;
      auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (error != std::errc{} || end != text.data() + text.size() || value > 10000)
        throw LoadError({source, 0, 0}, "-svspec: '" + group + "' is not a list of feature ranges");
      return value;
    };
    std::size_t first = number(std::string_view(range).substr(0, dash));
    std::size_t last = dash == std::string::npos ? first : number(std::string_view(range).substr(dash + 1));
    if (last < first) throw LoadError({source, 0, 0}, "-svspec: the range '" + range + "' runs backwards");
    length += last - first + 1;
  }
  if (length == 0) throw LoadError({source, 0, 0}, "-svspec: an empty stream in '" + group + "'");
  return length;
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
    }
    transform.streams.push_back(std::move(stream));
  }
  numbers.expect_end();
  return transform;
}

MllrTransform read_mllr(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw LoadError({file.string(), 0, 0}, "cannot read the MLLR transform");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_mllr(text.str(), file.string());
}

std::vector<std::size_t> model_stream_lengths(const std::filesystem::path& acoustic_model) {
  auto params = acoustic_model / "feat.params";
  std::ifstream in(params);
  std::string flag, value;
  while (in >> flag) {
    if (flag == "-svspec" && in >> value) {
      std::vector<std::size_t> lengths;
      std::istringstream groups(value);
      for (std::string group; std::getline(groups, group, '/');)
        lengths.push_back(group_length(group, params.string()));
      return lengths;
    }
  }
  return {39};
}

}  // namespace errand::voice
