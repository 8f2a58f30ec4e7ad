#!/usr/bin/env bash
# errand: a speaker adaptation of the acoustic model (an MLLR transform of its means), made from
# recordings of the people and the microphone a robot will hear, for `errand listen --mllr` and
# `errand eval listen --mllr` (docs/voice.md, "Adapting to a voice").
#
#   scripts/voice/adapt_voice.sh RECORDINGS OUT.mllr
#
# RECORDINGS is a folder with transcripts.txt, one line per recording: its id, then the words
# said ("r001 bring me a coke from the kitchen"), and the recordings themselves as ID.wav (any
# sample rate; mono or stereo). A few hundred commands make a good transform. Sentences with a
# word the pronunciation dictionary lacks are left out, and said so.
#
# Debian's tools do the work: sox (resampling), sphinx_fe (sphinxbase-utils), bw and mllr_solve
# (sphinxtrain), pocketsphinx_mdef_convert (pocketsphinx); scripts/setup.sh installs them. The
# model is ERRAND_SPEECH_MODEL or Debian's en-us model.
set -euo pipefail
# One collation for sort and comm.
export LC_ALL=C
here="$(cd "$(dirname "$0")" && pwd)"
if [ $# -ne 2 ]; then
  echo "usage: $0 RECORDINGS OUT.mllr" >&2
  exit 2
fi
recordings="$(cd -- "$1" >/dev/null && pwd)"
out="$2"
# Absolute paths: the model's files are linked into a folder of the script's own.
model="$(cd -- "${ERRAND_SPEECH_MODEL:-/usr/share/pocketsphinx/model/en-us/en-us}" >/dev/null && pwd)"
dictionary="$(realpath -- "${ERRAND_SPEECH_DICTIONARY:-$(dirname "$model")/cmudict-en-us.dict}")"
sphinxtrain=/usr/lib/sphinxtrain
for tool in sox sphinx_fe pocketsphinx_mdef_convert "$sphinxtrain/bw" "$sphinxtrain/mllr_solve"; do
  if ! command -v "$tool" >/dev/null; then
    echo "adapt_voice: $tool is missing (apt-get install sox sphinxbase-utils sphinxtrain pocketsphinx)" >&2
    exit 2
  fi
done
for needed in "$recordings/transcripts.txt" "$model/mdef" "$model/means" "$model/variances" "$model/feat.params" "$dictionary"; do
  if [ ! -e "$needed" ]; then
    echo "adapt_voice: $needed is missing" >&2
    exit 2
  fi
done

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/model" "$work/wav" "$work/mfc" "$work/accum"

# The model as bw reads it: a text model definition and mixture weights (Debian ships sendump).
for part in means variances transition_matrices noisedict feat.params; do
  [ -e "$model/$part" ] && ln -s "$model/$part" "$work/model/$part"
done
pocketsphinx_mdef_convert -text "$model/mdef" "$work/model/mdef.txt" >"$work/mdef.log" 2>&1
if [ -e "$model/mixture_weights" ]; then
  ln -s "$model/mixture_weights" "$work/model/mixture_weights"
else
  /usr/bin/python3 "$here/sendump_to_mixw.py" "$model/sendump" "$work/model/mixture_weights"
fi

# Recordings the dictionary can say, at 16 kHz mono, with their transcripts. A transcript must
# spell its words as the dictionary does: one with digits or other signs is left out, not guessed.
kept=0
left_out=0
: >"$work/ctl"
: >"$work/lsn"
awk '{ print $1 }' "$dictionary" | sort -u >"$work/known_words"
while read -r id words || [ -n "$id" ]; do
  [ -z "$id" ] && continue
  if [ ! -e "$recordings/$id.wav" ]; then
    echo "adapt_voice: $recordings/$id.wav is missing (transcripts.txt names it)" >&2
    exit 1
  fi
  words="$(echo "$words" | tr 'A-Z' 'a-z' | tr -d '.,;:!?')"
  if [ -z "$words" ] || echo "$words" | grep -q "[^a-z' ]"; then
    echo "adapt_voice: left out $id (its transcript must be words of letters: '$words')" >&2
    left_out=$((left_out + 1))
    continue
  fi
  unknown="$(printf '%s\n' $words | sort -u | comm -23 - "$work/known_words" | tr '\n' ' ')"
  if [ -n "$unknown" ]; then
    echo "adapt_voice: left out $id (not in the dictionary: $unknown)" >&2
    left_out=$((left_out + 1))
    continue
  fi
  sox "$recordings/$id.wav" -r 16000 -c 1 -b 16 "$work/wav/$id.wav"
  echo "$id" >>"$work/ctl"
  echo "<s> $(echo $words) </s> ($id)" >>"$work/lsn"
  kept=$((kept + 1))
done <"$recordings/transcripts.txt"
if [ "$kept" -eq 0 ]; then
  echo "adapt_voice: no recording to adapt to" >&2
  exit 1
fi

sphinx_fe -argfile "$model/feat.params" -samprate 16000 -c "$work/ctl" -di "$work/wav" -do "$work/mfc" \
  -ei wav -eo mfc -mswav yes >"$work/fe.log" 2>&1 || { cat "$work/fe.log" >&2; exit 1; }
# Statistics of the recordings under the model (Baum-Welch), then the transform of the means.
# The model's own feature settings, with pocketsphinx's defaults where feat.params has none.
feature() { awk -v flag="$1" '$1 == flag { print $2 }' "$model/feat.params" | grep . || echo "$2"; }
streams=()
[ -n "$(feature -svspec "")" ] && streams=(-svspec "$(feature -svspec "")")
"$sphinxtrain/bw" -hmmdir "$work/model" -moddeffn "$work/model/mdef.txt" -ts2cbfn ".$(feature -model ptm)." \
  -feat "$(feature -feat 1s_c_d_dd)" "${streams[@]}" -cmn "$(feature -cmn batch)" -agc "$(feature -agc none)" \
  -varnorm "$(feature -varnorm no)" \
  -dictfn "$dictionary" -fdictfn "$model/noisedict" -ctlfn "$work/ctl" -lsnfn "$work/lsn" \
  -cepdir "$work/mfc" -cepext mfc -accumdir "$work/accum" >"$work/bw.log" 2>&1 || { tail -20 "$work/bw.log" >&2; exit 1; }
# Recordings whose words do not fit the model's pronunciations (an accent the dictionary does
# not spell) are not aligned, and count for nothing.
unaligned=$(grep -c "Failed to align audio" "$work/bw.log" || true)
if [ "$unaligned" -ge "$kept" ]; then
  echo "adapt_voice: bw aligned none of the $kept recordings to their transcripts; no transform. bw said:" >&2
  tail -5 "$work/bw.log" >&2
  rm -f "$out"
  exit 1
fi
"$sphinxtrain/mllr_solve" -meanfn "$model/means" -varfn "$model/variances" -outmllrfn "$out" \
  -accumdir "$work/accum" >"$work/mllr_solve.log" 2>&1 || { tail -20 "$work/mllr_solve.log" >&2; exit 1; }
echo "adapt_voice: $out from $((kept - unaligned)) recordings ($left_out left out for their transcripts," \
  "$unaligned not aligned to them)"
