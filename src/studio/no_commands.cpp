// Built when errand has no planner and simulator: the studio edits worlds but runs no commands.
#include "errand/studio/command_service.hpp"

namespace errand::studio {

std::unique_ptr<CommandService> make_simulated_command_service(double /*speed*/) { return nullptr; }

}  // namespace errand::studio
