#!/bin/sh
# End-to-end speed of `errand parse --jsonl` as a whole process on one core: the dev corpus
# repeated to N commands (default 100000), timed from process start to exit, including loading
# the world and the language file. Prints commands per second.
#   bench/language/parse_jsonl_throughput.sh BUILD_DIR [N] [WORLD]
set -eu
build=${1:?usage: $0 BUILD_DIR [N] [WORLD]}
count=${2:-100000}
root=$(cd "$(dirname "$0")/../.." && pwd)
world=${3:-}
corpus="$root/data/corpora/gpsr-incheon2026-dev.jsonl"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
lines=$(wc -l < "$corpus")
repeat=$(( (count + lines - 1) / lines ))
i=0
while [ $i -lt $repeat ]; do cat "$corpus"; i=$((i + 1)); done | head -n "$count" > "$work/in.jsonl"
set -- parse --jsonl "$work/in.jsonl" "$work/out.jsonl"
if [ -n "$world" ]; then set -- "$@" --world "$world"; fi
start=$(date +%s.%N)
taskset -c 0 "$build/errand" "$@" || true
end=$(date +%s.%N)
echo "$count $start $end" | awk '{ s = $3 - $2; printf "%d commands in %.3f s: %.0f commands/s (one core, whole process)\n", $1, s, $1 / s }'
