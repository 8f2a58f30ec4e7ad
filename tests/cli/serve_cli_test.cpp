// `errand serve` as a user starts it: the real executable on a free loopback port, spoken to with
// plain HTTP over a socket, stopped with SIGTERM.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "run_errand.hpp"

extern char** environ;

namespace {

std::filesystem::path small_world() {
  static int counter = 0;
  auto folder = std::filesystem::temp_directory_path() /
                ("errand_serve_cli_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  errand::testing::remove_at_exit(folder);
  std::ofstream(folder / "semantic.yaml") << "version: 1\n"
                                             "name: cli home\n"
                                             "rooms:\n"
                                             "  - id: kitchen\n"
                                             "    name: kitchen\n"
                                             "    category: kitchen\n"
                                             "    outline: [[0, 0], [4, 0], [4, 3], [0, 3]]\n";
  return folder;
}

// A running `errand serve`; its first line of output says where it listens.
class ServeProcess {
 public:
  explicit ServeProcess(const std::vector<std::string>& args) {
    int out_pipe[2];
    if (pipe(out_pipe) != 0) return;
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out_pipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, out_pipe[0]);
    std::vector<std::string> words = {ERRAND_EXECUTABLE, "serve"};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& word : words) argv.push_back(word.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, ERRAND_EXECUTABLE, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    close(out_pipe[1]);
    out_ = out_pipe[0];
  }
  ~ServeProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) close(out_);
  }

  // Reads output until a line matches or the process ends; bounded by a count of polls.
  std::string read_until(const std::string& marker) {
    for (int attempt = 0; attempt < 300 && output_.find(marker) == std::string::npos; ++attempt) {
      pollfd fd{out_, POLLIN, 0};
      if (poll(&fd, 1, 100) <= 0) continue;
      char buffer[512];
      ssize_t n = read(out_, buffer, sizeof buffer);
      if (n <= 0) break;
      output_.append(buffer, static_cast<std::size_t>(n));
    }
    return output_;
  }

  int port() {
    std::smatch match;
    std::string text = read_until("\n");
    if (std::regex_search(text, match, std::regex(R"(http://127\.0\.0\.1:(\d+)/)"))) return std::stoi(match[1]);
    return -1;
  }

  int stop() {
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    exited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  bool exited_ = false;
  std::string output_;
};

struct HttpAnswer {
  int status = 0;
  std::string body;
};

HttpAnswer http_get(int port, const std::string& path, const std::string& extra_headers = "") {
  HttpAnswer answer;
  int sock = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &address.sin_addr);
  if (connect(sock, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(sock);
    return answer;
  }
  std::string request = "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
                        "\r\nConnection: close\r\n" + extra_headers + "\r\n";
  if (send(sock, request.data(), request.size(), 0) < 0) {
    close(sock);
    return answer;
  }
  std::string response;
  char buffer[4096];
  for (ssize_t n; (n = recv(sock, buffer, sizeof buffer, 0)) > 0;) response.append(buffer, static_cast<std::size_t>(n));
  close(sock);
  if (response.rfind("HTTP/1.1 ", 0) == 0) answer.status = std::stoi(response.substr(9, 3));
  auto body = response.find("\r\n\r\n");
  if (body != std::string::npos) answer.body = response.substr(body + 4);
  return answer;
}

TEST(ErrandServe, ServesTheWorldOnAFreePortAndStopsOnSigterm) {
  auto world = small_world();
  ServeProcess serve({"--world", world.string(), "--listen", "127.0.0.1:0"});
  int port = serve.port();
  ASSERT_GT(port, 0) << serve.read_until("\n");
  auto answer = http_get(port, "/api/world");
  EXPECT_EQ(answer.status, 200);
  auto body = nlohmann::json::parse(answer.body, nullptr, false);
  ASSERT_TRUE(body.is_object()) << answer.body;
  EXPECT_EQ(body["name"], "cli home");
  EXPECT_EQ(body["rooms"][0]["id"], "kitchen");
  EXPECT_EQ(body["revision"], 1);
  EXPECT_EQ(http_get(port, "/../semantic.yaml").status, 404);
  EXPECT_EQ(serve.stop(), 0);
}

TEST(ErrandServe, TokenFromTheEnvironmentGuardsTheApi) {
  auto world = small_world();
  setenv("ERRAND_TOKEN", "cli-token", 1);
  ServeProcess serve({"--world", world.string(), "--listen", "127.0.0.1:0"});
  unsetenv("ERRAND_TOKEN");
  int port = serve.port();
  ASSERT_GT(port, 0);
  EXPECT_EQ(http_get(port, "/api/world").status, 401);
  EXPECT_EQ(http_get(port, "/api/world", "Authorization: Bearer cli-token\r\n").status, 200);
  EXPECT_EQ(serve.stop(), 0);
}

TEST(ErrandServe, RefusesANonLoopbackAddressWithoutToken) {
  auto world = small_world();
  auto result = errand::testing::run_errand({"serve", "--world", world.string(), "--listen", "0.0.0.0:0"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("token"), std::string::npos) << result.err;
}

TEST(ErrandServe, BadListenAddressOrWorldIsAUsageError) {
  auto world = small_world();
  auto no_port = errand::testing::run_errand({"serve", "--world", world.string(), "--listen", "127.0.0.1"});
  EXPECT_EQ(no_port.exit_code, 2);
  EXPECT_NE(no_port.err.find("HOST:PORT"), std::string::npos) << no_port.err;
  auto big_port = errand::testing::run_errand({"serve", "--world", world.string(), "--listen", "127.0.0.1:99999"});
  EXPECT_EQ(big_port.exit_code, 2);
  auto missing = errand::testing::run_errand({"serve", "--world", (world / "nope").string()});
  EXPECT_EQ(missing.exit_code, 2);
  std::ofstream(world / "semantic.yaml") << "rooms: [[[\n";
  auto broken = errand::testing::run_errand({"serve", "--world", world.string(), "--listen", "127.0.0.1:0"});
  EXPECT_EQ(broken.exit_code, 2);
  EXPECT_NE(broken.err.find("semantic.yaml"), std::string::npos) << broken.err;
}

}  // namespace
