// Reading speaker adaptations (MLLR transforms): what sphinxtrain writes is read, and anything
// else is refused with the line of what is wrong, before pocketsphinx could read past it.
#include "errand/voice/mllr.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "errand/common/error.hpp"
#include "temp_folders.hpp"

namespace errand::voice {
namespace {

// An identity transform (A = I, b = 0, h = 1) of `streams` streams of `length` values.
std::string identity(std::size_t streams, std::size_t length, std::size_t classes = 1) {
  std::string text = std::to_string(classes) + "\n" + std::to_string(streams) + "\n";
  for (std::size_t s = 0; s < streams; ++s) {
    text += std::to_string(length) + "\n";
    for (std::size_t c = 0; c < classes; ++c) {
      for (std::size_t i = 0; i < length; ++i) {
        for (std::size_t j = 0; j < length; ++j) text += i == j ? "1.000000 " : "0.000000 ";
        text += "\n";
      }
      for (std::size_t i = 0; i < length; ++i) text += "0.000000 ";
      text += "\n";
      for (std::size_t i = 0; i < length; ++i) text += "1.000000 ";
      text += "\n";
    }
  }
  return text;
}

std::string refusal(const std::string& text) {
  try {
    (void)parse_mllr(text, "adapted.mllr");
  } catch (const LoadError& error) {
    return error.what();
  }
  ADD_FAILURE() << "taken: " << text.substr(0, 60);
  return {};
}

TEST(Mllr, ReadsWhatSphinxtrainWrites) {
  auto transform = parse_mllr("1\n1\n2\n1.5 -0.25\n0.5 1\n0.1 -2e-1\n1 1\n", "two.mllr");
  EXPECT_EQ(transform.classes, 1U);
  ASSERT_EQ(transform.streams.size(), 1U);
  EXPECT_EQ(transform.stream_lengths(), std::vector<std::size_t>{2});
  EXPECT_EQ(transform.streams[0].matrices[0], (std::vector<double>{1.5, -0.25, 0.5, 1}));
  EXPECT_EQ(transform.streams[0].offsets[0], (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(transform.streams[0].scales[0], (std::vector<double>{1, 1}));
  // Windows line ends are white space too.
  auto model = parse_mllr(identity(3, 13), "identity.mllr");
  EXPECT_EQ(model.stream_lengths(), (std::vector<std::size_t>{13, 13, 13}));
  EXPECT_EQ(parse_mllr("1\r\n1\r\n1\r\n1\r\n0\r\n1\r\n", "crlf.mllr").stream_lengths(),
            std::vector<std::size_t>{1});
}

TEST(Mllr, RefusesAnythingElseWithItsLine) {
  EXPECT_EQ(refusal("garbage"),
            "adapted.mllr:1: MLLR transform: the number of classes must be 1, got 'garbage'");
  // pocketsphinx applies only a transform's first class.
  EXPECT_EQ(refusal(identity(1, 2, 2)),
            "adapted.mllr:1: MLLR transform: the number of classes must be 1, got '2'");
  EXPECT_EQ(refusal("1\n1\n2\n1 0\n0 1\n0 0\n"),
            "adapted.mllr:6: MLLR transform: the file ends where a value of the variance scale h should be");
  EXPECT_EQ(refusal("1\n1\n2\n1 0\n0 nan\n0 0\n1 1\n"),
            "adapted.mllr:5: MLLR transform: a value of the matrix A must be a decimal number no larger than "
            "1e6, got "
            "'nan'");
  EXPECT_EQ(refusal("1\n1\n1\n1\n1e300\n1\n"),
            "adapted.mllr:5: MLLR transform: a value of the offset b must be a decimal number no larger than "
            "1e6, got "
            "'1e300'");
  EXPECT_EQ(refusal("1\n1\n1\n1\n0\n-1\n"),
            "adapted.mllr:6: MLLR transform: a variance scale h must be above 0, got -1.000000");
  EXPECT_EQ(refusal("1\n1\n1\n1\n0\n1\n2\n"),
            "adapted.mllr:7: MLLR transform: unexpected text after the transform: '2'");
  // A binary file given by mistake is shown as escaped bytes, not written to the terminal.
  EXPECT_EQ(refusal(std::string("\x7f"
                                "ELF\x02\x01",
                                6)),
            "adapted.mllr:1: MLLR transform: the number of classes must be 1, got '\\x7fELF\\x02\\x01'");
  for (const char* bad : {"0\n1\n1\n1 0 1\n", "1\n0\n", "1\n17\n", "1\n1\n0\n", "1\n1\n257\n", "1.5\n1\n",
                          "-1\n1\n", "1\n1\n1\n1 0\n", "1\n1\n1\ninf 0 1\n", "1\n1\n1\n1x 0 1\n",
                          "1\n1\n1\n0x10 0 1\n", "1\n1\n1\n1 0 0\n", ""})
    EXPECT_FALSE(refusal(bad).empty()) << bad;
}

TEST(Mllr, AFileThatIsNoTransformSaysSo) {
  auto refused = [](const char* file) {
    try {
      (void)read_mllr(file);
      ADD_FAILURE() << "read " << file;
    } catch (const LoadError& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(refused("/nonexistent/adapted.mllr"),
            "/nonexistent/adapted.mllr: cannot read the MLLR transform: no such file");
  // A device would be read forever, a folder not at all.
  EXPECT_EQ(refused("/dev/zero"), "/dev/zero: is no MLLR transform: not a regular file");
  EXPECT_EQ(refused("/tmp"), "/tmp: is no MLLR transform: not a regular file");
}

// The streams a transform must fit are pocketsphinx's own: those of the model's Gaussian means.
TEST(Mllr, TheModelsStreamsComeFromItsMeans) {
  EXPECT_EQ(model_stream_lengths("/usr/share/pocketsphinx/model/en-us/en-us"),
            (std::vector<std::size_t>{13, 13, 13}));
  auto folder = std::filesystem::temp_directory_path() / ("errand_mllr_model_" + std::to_string(::getpid()));
  errand::testing::remove_at_exit(folder);
  std::filesystem::create_directories(folder);
  EXPECT_THROW((void)model_stream_lengths(folder), LoadError);  // no means at all
  auto means = [&](const std::string& header, const std::vector<std::uint32_t>& words) {
    std::ofstream out(folder / "means", std::ios::binary);
    out << header;
    for (auto word : words) out.write(reinterpret_cast<const char*>(&word), 4);
  };
  means("s3\nversion 1.0\nendhdr\n", {0x11223344, 42, 4, 128, 12, 24, 3, 12});
  EXPECT_EQ(model_stream_lengths(folder), (std::vector<std::size_t>{12, 24, 3, 12}));
  means("s3\nversion 1.0\nendhdr\n", {__builtin_bswap32(0x11223344), __builtin_bswap32(1),
                                      __builtin_bswap32(1), __builtin_bswap32(8), __builtin_bswap32(39)});
  EXPECT_EQ(model_stream_lengths(folder), std::vector<std::size_t>{39});
  means("s3\nversion 1.0\n", {0x11223344, 1, 1, 8, 39});
  EXPECT_THROW((void)model_stream_lengths(folder), LoadError);  // no end of header
  means("s3\nendhdr\n", {0x12345678, 1, 1, 8, 39});
  EXPECT_THROW((void)model_stream_lengths(folder), LoadError);  // no byte-order mark
  means("s3\nendhdr\n", {0x11223344, 1, 3, 8, 13});
  EXPECT_THROW((void)model_stream_lengths(folder), LoadError);  // ends inside the stream lengths
}

}  // namespace
}  // namespace errand::voice
