#pragma once
// Shared by the DDS transport's tests: every test runs on loopback only (the shipped
// config/cyclonedds-loopback.xml) and on a domain of its own, so tests run in parallel without
// hearing each other and without sending anything off the machine.

#include <unistd.h>

#include <cstdlib>
#include <string>
#include <thread>
#include <chrono>
#include <functional>

namespace errand::transport::dds::testing {

inline void use_loopback_config() {
  std::string uri = std::string("file://") + ERRAND_DDS_LOOPBACK_CONFIG;
  ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
}

// The namespace with this test program's pid: two runs at once (two build folders) never share a
// robot, even on one domain.
inline std::string unique_namespace(const std::string& ns) { return ns + "_" + std::to_string(::getpid()); }

// Polls `done` until it holds or `limit` passes; DDS delivers asynchronously, so a test waits for
// what it expects but never longer than the limit (a failure, not a hang).
inline bool eventually(const std::function<bool()>& done, std::chrono::milliseconds limit = std::chrono::seconds(10)) {
  auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

}  // namespace errand::transport::dds::testing
