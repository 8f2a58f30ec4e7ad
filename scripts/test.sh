#!/usr/bin/env bash
# The whole errand test suite: the release build's tests, then every test again built with
# clang under AddressSanitizer and UndefinedBehaviorSanitizer, with the libFuzzer targets run
# for a bounded number of iterations. Exits non-zero when anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

./scripts/setup.sh
ctest --test-dir build --output-on-failure -j"$jobs"
# The web studio driven in headless Chromium (playwright-core), against the release build.
./tests/e2e/run.sh build
# A new home: from a recorded map and the arena files to the first command, in the studio.
./tests/e2e/home.sh build
# Evaluation reports and comparisons opened from disk in headless Chromium.
./tests/e2e/report.sh build

cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-gline-tables-only -O1" \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DERRAND_SANITIZE=ON -DERRAND_FUZZ=ON -DERRAND_BENCH=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs"
