// `errand serve`: the studio, a web page and JSON API for annotating a world's semantic map and
// watching the simulated robot carry out commands (docs/studio.md, docs/api.md).
#include <pthread.h>
#include <signal.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "command_registry.hpp"
#include "errand/studio/studio_server.hpp"

namespace {

struct ServeOptions {
  std::string world;
  std::string listen = "127.0.0.1:8080";
  std::string token;
  std::string web;
  double speed = 4.0;
  std::size_t max_body = std::size_t{4} << 20;
};

// "127.0.0.1:8080", "[::1]:8080", "localhost:0" -> host and port; throws on anything else.
void split_listen_address(const std::string& text, std::string& host, int& port) {
  auto colon = text.rfind(':');
  if (colon == std::string::npos || colon + 1 == text.size()) {
    throw CLI::ValidationError("--listen", "expected HOST:PORT (e.g. 127.0.0.1:8080), got \"" + text + "\"");
  }
  host = text.substr(0, colon);
  if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host.empty()) throw CLI::ValidationError("--listen", "the host is missing in \"" + text + "\"");
  const std::string digits = text.substr(colon + 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 5 || std::stoi(digits) > 65535) {
    throw CLI::ValidationError("--listen", "the port must be a number from 0 to 65535, got \"" + digits + "\"");
  }
  port = std::stoi(digits);
}

int serve(const ServeOptions& options) {
  errand::studio::StudioOptions studio;
  studio.world_dir = options.world;
  split_listen_address(options.listen, studio.host, studio.port);
  studio.token = options.token;
  if (studio.token.empty()) {
    if (const char* from_environment = std::getenv("ERRAND_TOKEN")) studio.token = from_environment;
  }
  studio.static_dir = options.web.empty() ? std::filesystem::path(ERRAND_STUDIO_WEB_DIR) : std::filesystem::path(options.web);
  studio.max_body_bytes = options.max_body;
  if (!std::filesystem::is_regular_file(studio.static_dir / "index.html")) {
    spdlog::warn(
        "errand serve: warning: no page in {} (build the errand_studio_web target); the API still works",
        studio.static_dir.string());
  }

  // Ctrl-C and SIGTERM stop the server cleanly: the signals are blocked in every thread and one
  // thread waits for them, so no work happens inside a signal handler.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  errand::studio::StudioServer server(studio, errand::studio::make_simulated_command_service(options.speed));
  int port = 0;
  try {
    port = server.bind();
  } catch (const errand::studio::StudioError& error) {
    spdlog::error("errand serve: {}", error.what());
    return 2;
  }
  const bool ipv6 = studio.host.find(':') != std::string::npos;
  std::printf("errand studio: serving %s at http://%s%s%s:%d/%s\n", options.world.c_str(), ipv6 ? "[" : "",
              studio.host.c_str(), ipv6 ? "]" : "", port, studio.token.empty() ? "" : " (token required)");
  std::fflush(stdout);

  std::thread waiter([&server, stop_signals] {
    int received = 0;
    sigwait(&stop_signals, &received);
    server.stop();
  });
  server.run();
  // run() can also end without a signal (the socket failed): wake the waiter so it exits.
  pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  std::printf("errand studio: stopped\n");
  return 0;
}

void setup(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<ServeOptions>();
  auto* command = root.add_subcommand("serve", "Serve the studio: edit a world's semantic map in a browser and run commands");
  command->add_option("--world", options->world, "World folder to edit (semantic.yaml, map.yaml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  command->add_option("--listen", options->listen, "Address and port to listen on; port 0 picks a free one")
      ->capture_default_str();
  command->add_option("--token", options->token,
                      "Every API request must send \"Authorization: Bearer TOKEN\" (default: $ERRAND_TOKEN); "
                      "required for any non-loopback address");
  command->add_option("--web", options->web, "Folder of the built page (default: the build tree's web/)");
  command->add_option("--speed", options->speed, "How many times faster than real time the robot runs (0: at once)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1000.0));
  command->add_option("--max-body", options->max_body, "Largest request body in bytes")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30));
  command->callback([options, &exit_code] { exit_code = serve(*options); });
}

}  // namespace

ERRAND_COMMAND(serve, setup);
