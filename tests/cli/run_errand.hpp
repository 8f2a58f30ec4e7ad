#pragma once
// Runs the real `errand` executable for end-to-end tests and captures what it prints.

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "temp_folders.hpp"

namespace errand::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

inline std::string shell_quote(const std::string& word) {
  std::string quoted = "'";
  for (char c : word) {
    if (c == '\'') quoted += "'\\''";
    else quoted += c;
  }
  return quoted + "'";
}

// run_errand({"world", "info", "--json", dir}) runs `errand world info --json dir`.
// stdin_text, when given, is fed to the process's standard input.
inline CommandResult run_errand(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  static int counter = 0;
  auto folder = std::filesystem::temp_directory_path();
  auto tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  auto out_file = folder / ("errand_cli_out_" + tag);
  auto err_file = folder / ("errand_cli_err_" + tag);
  auto in_file = folder / ("errand_cli_in_" + tag);
  {
    std::FILE* in = std::fopen(in_file.c_str(), "wb");
    if (in != nullptr) {
      std::fwrite(stdin_text.data(), 1, stdin_text.size(), in);
      std::fclose(in);
    }
  }
  std::string command = shell_quote(ERRAND_EXECUTABLE);
  for (const auto& arg : args) command += " " + shell_quote(arg);
  command += " <" + shell_quote(in_file) + " >" + shell_quote(out_file) + " 2>" + shell_quote(err_file);
  int status = std::system(command.c_str());
  auto slurp = [](const std::filesystem::path& path) {
    std::string text;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) return text;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), file)) > 0) text.append(buffer.data(), n);
    std::fclose(file);
    return text;
  };
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = slurp(out_file);
  result.err = slurp(err_file);
  std::filesystem::remove(out_file);
  std::filesystem::remove(err_file);
  std::filesystem::remove(in_file);
  return result;
}

// Runs `errand ARGS...` with a pseudo-terminal as its standard error (script(1)), standard
// output thrown away, and returns what the terminal showed (the progress line, redrawn in place).
// The command must succeed: a test that only looks for text to be absent must not pass because
// errand failed.
inline std::string errand_on_a_terminal(const std::vector<std::string>& args) {
  static int runs = 0;
  const auto log = std::filesystem::temp_directory_path() /
                   ("errand_terminal_" + std::to_string(::getpid()) + "_" + std::to_string(runs++) + ".log");
  std::string command = shell_quote(ERRAND_EXECUTABLE);
  for (const auto& arg : args) command += " " + shell_quote(arg);
  command += " >/dev/null";
  const std::string line =
      "script -qec " + shell_quote(command) + " " + shell_quote(log.string()) + " </dev/null >/dev/null 2>&1";
  const int status = std::system(line.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "errand failed on a terminal: " << command;
  std::ifstream in(log, std::ios::binary);
  std::string shown((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::filesystem::remove(log);
  return shown;
}

// The JSON lines of a command's standard output; a line that is not JSON fails the test.
inline std::vector<nlohmann::json> json_lines_of(const std::string& out) {
  std::vector<nlohmann::json> records;
  std::size_t start = 0;
  while (start < out.size()) {
    auto end = out.find('\n', start);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(start, end - start);
    if (!line.empty()) {
      auto record = nlohmann::json::parse(line, nullptr, false);
      EXPECT_FALSE(record.is_discarded()) << "not a JSON line: " << line;
      records.push_back(std::move(record));
    }
    start = end + 1;
  }
  return records;
}

}  // namespace errand::testing
