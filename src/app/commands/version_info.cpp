// `errand data-dir`: where errand reads its knowledge base, language files and worlds from.
#include <cstdio>

#include "command_registry.hpp"
#include "errand/common/data_dir.hpp"

namespace {
void setup(CLI::App& root, int& /*exit_code*/) {
  auto* command = root.add_subcommand("data-dir", "Print the folder errand reads its shipped data from");
  command->callback([] { std::printf("%s\n", errand::data_dir().string().c_str()); });
}
}  // namespace

ERRAND_COMMAND(data_dir, setup);
