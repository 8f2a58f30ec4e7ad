#!/usr/bin/env bash
# The studio's browser tests: starts `errand serve` on a free loopback port with a copy of a world
# (so saves never touch the source tree), drives the real page in headless Chromium with
# playwright-core, then stops the server. Bounded in time; prints "N passed, N failed".
#
#   tests/e2e/run.sh [BUILD_DIR]          BUILD_DIR defaults to build/
#   STUDIO_SCREENSHOT=docs/images/studio.png tests/e2e/run.sh   also writes the README's screenshot
#   STUDIO_EVALUATION_SCREENSHOT=docs/images/studio-evaluation.png tests/e2e/run.sh   and the evaluation's
#   STUDIO_REPLAY_SCREENSHOT=docs/images/studio-replay.png tests/e2e/run.sh   and a failed command replayed
#   STUDIO_WORLD=DIR STUDIO_E2E_SCRIPT=home.e2e.mjs tests/e2e/run.sh   another world and script (tests/e2e/home.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
errand="$build/errand"
web="$build/web"
world_source="${STUDIO_WORLD:-$root/data/worlds/incheon2026}"
chromium="${CHROMIUM:-/usr/bin/chromium}"

for needed in "$errand" "$web/index.html" "$chromium" "$root/web/node_modules/playwright-core"; do
  if [ ! -e "$needed" ]; then
    echo "studio e2e: missing $needed (build errand and errand_studio_web; npm ci in web/; apt-get install chromium)" >&2
    exit 2
  fi
done
if [ ! -f "$world_source/semantic.yaml" ]; then
  echo "studio e2e: no world at $world_source" >&2
  exit 2
fi

work="$(mktemp -d)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ] && kill -0 "$server_pid" 2>/dev/null; then
    kill "$server_pid" 2>/dev/null || true
    wait "$server_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

cp -r "$world_source" "$work/world"
"$errand" serve --world "$work/world" --listen 127.0.0.1:0 --web "$web" --speed "${STUDIO_SPEED:-8}" \
  >"$work/serve.out" 2>"$work/serve.err" &
server_pid=$!

url=""
for _ in $(seq 1 100); do
  url="$(grep -o 'http://127\.0\.0\.1:[0-9]*/' "$work/serve.out" || true)"
  [ -n "$url" ] && break
  kill -0 "$server_pid" 2>/dev/null || break
  sleep 0.1
done
if [ -z "$url" ]; then
  echo "studio e2e: errand serve did not start:" >&2
  cat "$work/serve.err" >&2
  exit 1
fi

status=0
STUDIO_URL="$url" STUDIO_WORLD_DIR="$work/world" CHROMIUM="$chromium" STUDIO_PROFILE="$work/profile" ERRAND="$errand" \
  timeout --kill-after=10 "${STUDIO_E2E_TIMEOUT:-300}" node "$root/tests/e2e/${STUDIO_E2E_SCRIPT:-studio.e2e.mjs}" || status=$?
if [ "$status" -ne 0 ] && [ -s "$work/serve.err" ]; then
  echo "--- errand serve stderr ---" >&2
  cat "$work/serve.err" >&2
fi
exit "$status"
