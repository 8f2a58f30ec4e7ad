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

CLI::App& subcommand_group(CLI::App& root, const std::string& name, const std::string& description) {
  for (CLI::App* existing : root.get_subcommands({})) {
    if (existing->get_name() == name) return *existing;
  }
  CLI::App* group = root.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

CLI::App& eval_group(CLI::App& root) {
  return subcommand_group(root, "eval", "Measure how well errand understands and carries out commands");
}

void setup_all_commands(CLI::App& root, int& exit_code) {
  for (const auto& [name, setup] : registry()) setup(root, exit_code);
}

}  // namespace errand::app
