#pragma once
// The `errand` command line is assembled from command files under src/app/commands/: each file
// registers its subcommands with ERRAND_COMMAND, so adding a command touches no other file.

#include <CLI/CLI.hpp>

namespace errand::app {

// Sets up one subcommand (or a group of them) on the root app. The callbacks store the process
// exit code in exit_code: 0 success, 1 "ran but the answer is no" (a check found errors, a
// command was not carried out), 2 bad usage or bad input.
using CommandSetup = void (*)(CLI::App& root, int& exit_code);

bool register_command(const char* name, CommandSetup setup);

// The subcommand group `name` (e.g. "world", "eval", "kb"), created on first use, so that
// several command files can add subcommands to one group without knowing about each other.
CLI::App& subcommand_group(CLI::App& root, const std::string& name, const std::string& description);
// The "eval" group, with one description whichever eval command registers first.
CLI::App& eval_group(CLI::App& root);
void setup_all_commands(CLI::App& root, int& exit_code);

}  // namespace errand::app

#define ERRAND_COMMAND_CONCAT_(a, b) a##b
#define ERRAND_COMMAND_CONCAT(a, b) ERRAND_COMMAND_CONCAT_(a, b)
// ERRAND_COMMAND(world, setup_world_commands) in a file under src/app/commands/.
#define ERRAND_COMMAND(name, setup)                                              \
  [[maybe_unused]] static const bool ERRAND_COMMAND_CONCAT(errand_command_, name) = \
      ::errand::app::register_command(#name, setup)
