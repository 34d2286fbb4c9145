#!/bin/sh
# A long fuzz campaign as chunks that survive stops (docs/bad-input.md, "Fuzzing"): a million
# executions of an HDF5 target take 2-5 hours of a core here, more than a session. Each chunk is
# `tools/fuzz.sh CHUNK TARGET` with the plain driver of the release build and FUZZ_SEED=SEED,
# under nice -n 19; a chunk that RECORD lists already is skipped, a finished one appends a line:
#   target <TAB> seed <TAB> executions <TAB> seconds <TAB> inputs isolated <TAB> commit <TAB> end (UTC)
#   <TAB> heap damage (H/N: of the N inputs on which the allocator found the heap damaged, H were
#   in libhdf5 when read again under AddressSanitizer; "-" before that column existed)
# A stopped chunk is lost and runs again. A crash stops the lane (its input is in
# build/release/tests/fuzz). Two cores, two lanes: start it twice with disjoint chunk lists.
#   tools/fuzz-campaign.sh RECORD TARGET:FIRST-LAST...
#   e.g. tools/fuzz-campaign.sh docs/history/fuzz-campaign.tsv checkpoint:5-12 trajectory:1-20
# FUZZ_CHUNK: executions per chunk (50000).
#   tools/fuzz-campaign.sh --table RECORD
# prints where the campaign stands as the Markdown table of docs/bad-input.md: per target the
# chunks done, their executions, those attributed (a chunk whose commit says "before" ran
# before crashes in the reading child were attributed), the inputs isolated in attributed
# chunks, and what is left for 10^6 attributed executions. A seed recorded twice counts once.
set -eu
usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
if [ "${1:-}" = --table ]; then
  [ $# -eq 2 ] || usage
  awk -F'\t' '
    # "1 2 3 5 7 8" -> "1-3, 5, 7-8"
    function ranges(list,   n, v, i, j, k, swap, out) {
      n = split(list, v, " ")
      for (i = 1; i <= n; ++i) v[i] += 0
      for (i = 2; i <= n; ++i) for (j = i; j > 1 && v[j-1] > v[j]; --j) { swap = v[j]; v[j] = v[j-1]; v[j-1] = swap }
      out = ""
      for (i = 1; i <= n; i = k + 1) {
        for (k = i; k < n && v[k+1] == v[k] + 1; ++k) {}
        out = out (out == "" ? "" : ", ") (k == i ? v[i] : v[i] "-" v[k])
      }
      return out == "" ? "none" : out
    }
    function thousands(x,   s) {
      s = sprintf("%d", x)
      while (s ~ /[0-9][0-9][0-9][0-9]/) sub(/[0-9][0-9][0-9]($|,)/, ",&", s)
      return s
    }
    BEGIN {  # the four HDF5 targets always, in the order of the docs
      targets = split("run_file checkpoint trajectory experiment_file", order, " ")
      for (i = 1; i <= targets; ++i) listed[order[i]] = 1
    }
    /^#/ || NF < 7 { next }
    seen[$1 "\t" $2]++ { next }
    {
      if (!($1 in listed)) { listed[$1] = 1; order[++targets] = $1 }
      chunks[$1]++
      seeds[$1] = seeds[$1] " " $2
      executions[$1] += $3
      if ($7 !~ /before/) { attributed[$1] += $3; isolated[$1] += $5 }
      if (NF >= 8 && split($8, heap, "/") == 2) { heap_in_hdf5[$1] += heap[1]; heap_damaged[$1] += heap[2] }
    }
    END {
      print "| target | chunks done (seeds) | executions | of them attributed | inputs isolated in attributed chunks | of them heap damage (in libhdf5 under ASan) | left for 10^6 attributed |"
      print "|---|---|---|---|---|---|---|"
      for (i = 1; i <= targets; ++i) {
        t = order[i]
        left = 1000000 - attributed[t]
        printf "| fuzz_%s | %d (%s) | %s | %s | %s | %d (%d) | %s |\n", t, chunks[t], ranges(seeds[t]),
          thousands(executions[t]), thousands(attributed[t]), thousands(isolated[t]),
          heap_damaged[t], heap_in_hdf5[t], (left > 0 ? thousands(left) : "0 (done)")
      }
    }' "$2"
  exit 0
fi
[ $# -ge 2 ] || usage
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
    heap=$(echo "$line" | sed -n -e 's/.*, \([0-9]*\) heap damage read again under AddressSanitizer: \([0-9]*\) in libhdf5.*/\2\/\1/p' \
      -e 's/.*, \([0-9]*\) heap damage not triaged.*/?\/\1/p')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$target" "$seed" "$executions" "$seconds" "${isolated:-0}" \
      "$commit" "$(date -u '+%Y-%m-%d %H:%M')" "${heap:-0/0}" >>"$record"
    echo "$line"
  done
done
