#pragma once
// Runs the real `errand` executable for end-to-end tests and captures what it prints.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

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

}  // namespace errand::testing
