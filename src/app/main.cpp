// errand: tell a service robot what to do, in words.

#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <system_error>

#include "command_registry.hpp"
#include "errand/common/diagnostics.hpp"
#include "errand/common/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"errand: a service robot does what it is told.\n"
               "Parse commands into task frames, ground them in a semantic map and carry them out."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "errand 0.1.0");
  int exit_code = 0;
  errand::app::setup_all_commands(app, exit_code);
  errand::print_diagnostics_to_stderr();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  } catch (const errand::LoadError& error) {
    spdlog::error("errand: {}", error.what());
    return 2;
  } catch (const std::system_error& error) {
    spdlog::error("errand: {}", error.what());
    return 2;
  } catch (const std::exception& error) {
    spdlog::error("errand: {}", error.what());
    return 2;
  }
  return exit_code;
}
