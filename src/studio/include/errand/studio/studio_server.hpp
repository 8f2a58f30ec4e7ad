#pragma once
// errand studio: an HTTP server with a JSON API and a web page for annotating a world's semantic
// map and watching the robot carry out commands (docs/api.md, docs/studio.md).
//
//   StudioOptions options;
//   options.world_dir = "data/worlds/incheon2026";
//   StudioServer server(options, make_simulated_command_service(4.0));
//   int port = server.bind();   // throws StudioError when the address is refused or taken
//   server.run();               // until another thread calls server.stop()

#include <cstddef>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "errand/studio/command_service.hpp"

namespace errand::studio {

// A server that cannot start as asked: an address that needs a token, a port in use, a world
// that does not load.
class StudioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StudioOptions {
  std::filesystem::path world_dir;   // the world folder to edit; saves go back into it
  std::string host = "127.0.0.1";    // loopback by default; others need a token
  int port = 8080;                   // 0: any free port (bind() says which)
  std::string token;                 // when set, every /api request needs "Authorization: Bearer <token>"
  std::filesystem::path static_dir;  // the built front end (index.html, studio.js, ...)
  std::size_t max_body_bytes = std::size_t{4} << 20;  // larger request bodies get 413
  std::size_t threads = 16;          // connections served at once (live event streams hold one each)
  std::size_t max_event_streams = 8; // live event streams at once; more get 503
};

// True for addresses only this machine can reach: 127.0.0.0/8, ::1 and "localhost".
[[nodiscard]] bool is_loopback_host(const std::string& host);

class StudioServer {
 public:
  // Loads the world folder (throws LoadError when it does not parse). `commands` may be null:
  // the command routes then answer 503.
  StudioServer(StudioOptions options, std::unique_ptr<CommandService> commands);
  ~StudioServer();
  StudioServer(const StudioServer&) = delete;
  StudioServer& operator=(const StudioServer&) = delete;

  // Binds the listening socket and returns the port. Throws StudioError when a non-loopback
  // host has no token or the address cannot be bound.
  int bind();
  // Serves until stop(); bind() first.
  void run();
  // Ends run() and every live event stream; safe to call from any thread, and more than once.
  void stop();

  [[nodiscard]] int port() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace errand::studio
