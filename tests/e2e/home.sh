#!/usr/bin/env bash
# The browser test of a new home: a world made from the small house's recorded map and the
# Incheon 2026 arena files (`world import-robocup --map --segment`), turned in the studio into a
# named kitchen with a table and a cup on it, then commanded with `errand run`.
#
#   tests/e2e/home.sh [BUILD_DIR]
#   HOME_SCREENSHOTS=docs/images tests/e2e/home.sh   also writes docs/your-own-home.md's pictures
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$build/errand" world import-robocup "$root/data/arenas/incheon2026" --map "$root/data/maps/aws_small_house/map.yaml" \
  --segment --out "$work/small_house" >"$work/import.out" 2>"$work/import.err" || {
  cat "$work/import.err" >&2
  exit 1
}
STUDIO_WORLD="$work/small_house" STUDIO_E2E_SCRIPT=home.e2e.mjs "$root/tests/e2e/run.sh" "$build"
