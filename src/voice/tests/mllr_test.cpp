// Reading speaker adaptations (MLLR transforms): what sphinxtrain writes is read, and anything
// else is refused with the line of what is wrong, before pocketsphinx could read past it.
#include "errand/voice/mllr.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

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
  auto transform = parse_mllr("1\n1\n2\n1.5 -0.25\n0.5 1\n0.1 -0.2\n1 1\n", "two.mllr");
  EXPECT_EQ(transform.classes, 1U);
  ASSERT_EQ(transform.streams.size(), 1U);
  EXPECT_EQ(transform.stream_lengths(), std::vector<std::size_t>{2});
  EXPECT_EQ(transform.streams[0].matrices[0], (std::vector<double>{1.5, -0.25, 0.5, 1}));
  EXPECT_EQ(transform.streams[0].offsets[0], (std::vector<double>{0.1, -0.2}));
  EXPECT_EQ(transform.streams[0].scales[0], (std::vector<double>{1, 1}));
  auto model = parse_mllr(identity(3, 13, 2), "identity.mllr");
  EXPECT_EQ(model.classes, 2U);
  EXPECT_EQ(model.stream_lengths(), (std::vector<std::size_t>{13, 13, 13}));
}

TEST(Mllr, RefusesAnythingElseWithItsLine) {
  EXPECT_EQ(refusal("garbage"),
            "adapted.mllr:1: MLLR transform: the number of classes must be a whole number from 1 to 64, got "
            "'garbage'");
  EXPECT_EQ(refusal("1\n1\n2\n1 0\n0 1\n0 0\n"),
            "adapted.mllr:7: MLLR transform: the file ends where a value of the "
            "variance scale h should be");
  EXPECT_EQ(refusal("1\n1\n2\n1 0\n0 nan\n0 0\n1 1\n"),
            "adapted.mllr:5: MLLR transform: a value of the matrix A must be a finite number, got 'nan'");
  EXPECT_EQ(refusal("1\n1\n1\n1\n0\n1\n2\n"),
            "adapted.mllr:7: MLLR transform: unexpected text after the transform: '2'");
  for (const char* bad :
       {"0\n1\n1\n1 0 1\n", "65\n1\n", "1\n0\n", "1\n17\n", "1\n1\n0\n", "1\n1\n257\n", "1.5\n1\n", "-1\n1\n",
        "1\n1\n1\n1 0\n", "1\n1\n1\ninf 0 1\n", "1\n1\n1\n1x 0 1\n", ""})
    EXPECT_FALSE(refusal(bad).empty()) << bad;
}

TEST(Mllr, AFileThatCannotBeReadSaysSo) {
  try {
    (void)read_mllr("/nonexistent/adapted.mllr");
    ADD_FAILURE() << "read a file that is not there";
  } catch (const LoadError& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/adapted.mllr: cannot read the MLLR transform");
  }
}

TEST(Mllr, TheModelsStreamsComeFromItsFeatureParameters) {
  auto folder = std::filesystem::temp_directory_path() / ("errand_mllr_model_" + std::to_string(::getpid()));
  errand::testing::remove_at_exit(folder);
  std::filesystem::create_directories(folder);
  // No feat.params: the one stream of 39 values errand's models have without -svspec.
  EXPECT_EQ(model_stream_lengths(folder), std::vector<std::size_t>{39});
  std::ofstream(folder / "feat.params") << "-feat 1s_c_d_dd\n-svspec 0-12/13-25/26-38\n-cmn batch\n";
  EXPECT_EQ(model_stream_lengths(folder), (std::vector<std::size_t>{13, 13, 13}));
  std::ofstream(folder / "feat.params") << "-svspec 0-4,8,10-12/13-38\n";
  EXPECT_EQ(model_stream_lengths(folder), (std::vector<std::size_t>{9, 26}));
  for (const char* bad : {"-svspec 12-0\n", "-svspec a-b\n", "-svspec 0-12//13-25\n"}) {
    std::ofstream(folder / "feat.params") << bad;
    EXPECT_THROW((void)model_stream_lengths(folder), LoadError) << bad;
  }
}

}  // namespace
}  // namespace errand::voice
