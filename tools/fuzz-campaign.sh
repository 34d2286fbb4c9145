#!/bin/sh
# A long fuzz campaign as chunks that survive stops (docs/bad-input.md, "Fuzzing"): a million
# executions of an HDF5 target take 2-5 hours of a core here, more than a session. Each chunk is
# `tools/fuzz.sh CHUNK TARGET` with the plain driver of the release build and FUZZ_SEED=SEED,
# under nice -n 19; a chunk that RECORD lists already is skipped, a finished one appends a line:
#   target <TAB> seed <TAB> executions <TAB> seconds <TAB> inputs isolated <TAB> commit <TAB> end (UTC)
# A stopped chunk is lost and runs again. A crash stops the lane (its input is in
# build/release/tests/fuzz). Two cores, two lanes: start it twice with disjoint chunk lists.
#   tools/fuzz-campaign.sh RECORD TARGET:FIRST-LAST...
#   e.g. tools/fuzz-campaign.sh docs/history/fuzz-campaign.tsv checkpoint:5-12 trajectory:1-20
# FUZZ_CHUNK: executions per chunk (50000).
set -eu
[ $# -ge 2 ] || { sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
record=$1
shift
chunk=${FUZZ_CHUNK:-50000}
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
touch "$record"
# The targets and seeds once, under a lock: a second lane waits for the first one's build.
mkdir -p build
(
  flock 9
  FUZZ_BUILD_ONLY=1 FUZZ_PLAIN=1 ./tools/fuzz.sh 0 run_file checkpoint experiment_file trajectory >/dev/null
) 9>build/fuzz-campaign.lock
for range in "$@"; do
  target=${range%%:*}
  seeds=${range#*:}
  for seed in $(seq "${seeds%-*}" "${seeds#*-}"); do
    if awk -F'\t' -v t="$target" -v s="$seed" '$1 == t && $2 == s { found = 1 } END { exit !found }' "$record"; then
      continue
    fi
    line=$(FUZZ_NO_BUILD=1 FUZZ_PLAIN=1 FUZZ_SEED=$seed nice -n 19 ./tools/fuzz.sh "$chunk" "$target" | tail -1)
    case $line in *FAILED*) echo "$line"; exit 1 ;; esac
    executions=$(echo "$line" | sed -n 's/^[^:]*: \([0-9]*\) executions in \([0-9.]*\) s.*/\1/p')
    seconds=$(echo "$line" | sed -n 's/^[^:]*: \([0-9]*\) executions in \([0-9.]*\) s.*/\2/p')
    isolated=$(echo "$line" | sed -n 's/.*, \([0-9]*\) inputs crashed libhdf5.*/\1/p')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$target" "$seed" "$executions" "$seconds" "${isolated:-0}" \
      "$commit" "$(date -u '+%Y-%m-%d %H:%M')" >>"$record"
    echo "$line"
  done
done
