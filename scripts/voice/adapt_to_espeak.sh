#!/usr/bin/env bash
# errand: an MLLR transform adapted to one espeak-ng voice, to measure what adaptation does
# (docs/voice.md, "Adapting to a voice"). It speaks generated GPSR commands (`errand generate`,
# never a corpus errand is evaluated on) in the voice and adapts to them with adapt_voice.sh.
#
#   scripts/voice/adapt_to_espeak.sh VOICE OUT.mllr [COMMANDS] [ERRAND]
#
# VOICE is an espeak-ng voice (en-gb, en-us+f3, ...); COMMANDS defaults to 300; ERRAND is the
# errand binary (default build/errand).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
if [ $# -lt 2 ]; then
  echo "usage: $0 VOICE OUT.mllr [COMMANDS] [ERRAND]" >&2
  exit 2
fi
voice="$1"
out="$2"
count="${3:-300}"
errand="${4:-$root/build/errand}"
recordings="$(mktemp -d)"
trap 'rm -rf "$recordings"' EXIT
"$errand" generate --world "$root/data/worlds/incheon2026" --count "$count" --seed 16 --out "$recordings/commands.jsonl"
/usr/bin/python3 - "$recordings" <<'PY'
import json, re, sys
folder = sys.argv[1]
with open(f"{folder}/commands.jsonl") as commands, open(f"{folder}/transcripts.txt", "w") as out:
    for number, line in enumerate(commands):
        words = re.sub(r"[^a-z' ]", " ", json.loads(line)["text"].lower()).split()
        out.write(f"c{number:04d} {' '.join(words)}\n")
PY
while read -r id words; do
  espeak-ng -v "$voice" -s 175 -w "$recordings/$id.wav" "$words"
done <"$recordings/transcripts.txt"
"$root/scripts/voice/adapt_voice.sh" "$recordings" "$out"
