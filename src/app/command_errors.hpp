#pragma once
// How an `errand` command turns an error into its message and exit code: a LoadError names its
// file and line, anything else says what went wrong; both exit 2 (bad input), never a crash.

#include <cstdio>
#include <exception>

#include "errand/common/error.hpp"

namespace errand::app {

// Runs body (which returns the exit code) and stores its exit code, or 2 after printing the error.
template <typename Body>
void guarded(int& exit_code, Body body) {
  try {
    exit_code = body();
  } catch (const LoadError& error) {
    std::fprintf(stderr, "error: %s: %s\n", error.where().to_string().c_str(), error.reason().c_str());
    exit_code = 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    exit_code = 2;
  }
}

}  // namespace errand::app
