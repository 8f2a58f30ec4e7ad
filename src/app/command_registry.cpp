#include "command_registry.hpp"

#include <map>
#include <string>

namespace errand::app {

namespace {
std::map<std::string, CommandSetup>& registry() {
  static std::map<std::string, CommandSetup> commands;  // sorted: help lists them in order
  return commands;
}
}  // namespace

bool register_command(const char* name, CommandSetup setup) {
  registry().emplace(name, setup);
  return true;
}

void setup_all_commands(CLI::App& root, int& exit_code) {
  for (const auto& [name, setup] : registry()) setup(root, exit_code);
}

}  // namespace errand::app
