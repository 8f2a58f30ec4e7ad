#!/usr/bin/env bash
# The evaluation report's browser tests: errand writes reports of real runs (eval run over the
# shipped dev corpus, twice, and their comparison) and of made-up gpsr, listen and cut-short
# runs; headless Chromium opens each from disk with playwright-core and checks that the charts
# are drawn and the failing commands listed. Bounded in time; prints "N passed, N failed".
#
#   tests/e2e/report.sh [BUILD_DIR]                     BUILD_DIR defaults to build/
#   REPORT_SCREENSHOTS=1 tests/e2e/report.sh            also writes docs/images/report*.png
#   REPORT_FIGURES=1 tests/e2e/report.sh                also measures a 10 000-command report
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
errand="$build/errand"
chromium="${CHROMIUM:-/usr/bin/chromium}"
corpus="$root/data/corpora/gpsr-incheon2026-dev.jsonl"

for needed in "$errand" "$chromium" "$root/web/node_modules/playwright-core" "$corpus"; do
  if [ ! -e "$needed" ]; then
    echo "report e2e: missing $needed (build errand; npm ci in web/; apt-get install chromium)" >&2
    exit 2
  fi
done

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
limit="${REPORT_COMMANDS:-80}"
# A: the expected frames on a faultless robot; B: the parser's frames on a robot with faults.
"$errand" eval run --corpus "$corpus" --limit "$limit" --from-expected --json --quiet >"$work/a.jsonl"
"$errand" eval run --corpus "$corpus" --limit "$limit" --faults default --json --quiet --report "$work/run.html" >"$work/b.jsonl"
"$errand" eval compare "$work/a.jsonl" "$work/b.jsonl" --report "$work/compare.html" >"$work/compare.txt"
# A real GPSR test run, with its report written by eval gpsr itself and again from its JSON lines.
"$errand" eval gpsr --corpus "$root/data/corpora/gpsr-incheon2026-dev-rephrased.jsonl" --tests 30 --faults default \
  --json --quiet --report "$work/gpsr-direct.html" >"$work/gpsr.jsonl"
node "$root/tests/e2e/make_runs.mjs" listen 50 "$work/listen.json"
"$errand" eval report "$work/gpsr.jsonl" -o "$work/gpsr.html" 2>/dev/null
"$errand" eval report "$work/listen.json" -o "$work/listen.html" 2>/dev/null
# A run cut short mid-line, as when it is stopped.
head -c "$(($(wc -c <"$work/b.jsonl") * 2 / 3))" "$work/b.jsonl" >"$work/cut.jsonl"
"$errand" eval report "$work/cut.jsonl" -o "$work/cut.html" 2>/dev/null
if [ -n "${REPORT_FIGURES:-}" ]; then
  node "$root/tests/e2e/make_runs.mjs" run 10000 "$work/big.jsonl"
  "$errand" eval report "$work/big.jsonl" -o "$work/big.html" 2>/dev/null
fi

REPORT_DIR="$work" CHROMIUM="$chromium" REPORT_PROFILE="$work/profile" \
  timeout --kill-after=10 "${REPORT_E2E_TIMEOUT:-300}" node "$root/tests/e2e/report.e2e.mjs"
