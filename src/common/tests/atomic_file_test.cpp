#include "errand/common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "errand/common/error.hpp"

namespace errand {
namespace {

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("errand_atomic_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path folder_;
};

TEST_F(AtomicFileTest, ReplacesContentAndLeavesNoTemporaryFile) {
  auto target = folder_ / "world.yaml";
  write_file_atomically(target, "first");
  write_file_atomically(target, "second");
  EXPECT_EQ(read_file(target), "second");
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder_)) ++files;
  EXPECT_EQ(files, 1);
}

TEST_F(AtomicFileTest, FailedWriteKeepsTheOldFile) {
  auto target = folder_ / "world.yaml";
  write_file_atomically(target, "kept");
  EXPECT_THROW(write_file_atomically(folder_ / "missing" / "world.yaml", "x"), std::system_error);
  EXPECT_EQ(read_file(target), "kept");
}

TEST_F(AtomicFileTest, ReadingAMissingFileNamesIt) {
  try {
    (void)read_file(folder_ / "nothing.yaml");
    FAIL() << "expected LoadError";
  } catch (const LoadError& error) {
    EXPECT_NE(std::string(error.what()).find("nothing.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace errand
