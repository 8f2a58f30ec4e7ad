#include "errand/common/diagnostics.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace errand {

void print_diagnostics_to_stderr() {
  auto logger = spdlog::get("errand");
  if (!logger) logger = spdlog::stderr_logger_mt("errand");
  logger->set_pattern("%v");
  logger->set_level(spdlog::level::info);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace errand
