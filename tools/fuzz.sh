#!/bin/sh
# The long fuzz run (`make fuzz`, docs/bad-input.md): every fuzz target of tests/fuzz for RUNS
# executions (default 1,000,000), from the seeds the default suite uses. With clang-14 the targets
# are built with libFuzzer, ASan and UBSan (`cmake --preset fuzz`, build/fuzz); without it, or with
# FUZZ_PLAIN=1, the plain mutation loop of the release build. The executions of each target and
# what it found are appended to BUILD/fuzz-summary.txt; a crash leaves its input in
# BUILD/tests/fuzz (crash-*, hang-*, or libFuzzer's crash-<sha1>), and the run stops there.
# A crash of benthic's own reading code in the HDF5 readers' child process is such a crash; an
# input that crashed libhdf5 there (or hung it, or killed the child without a stack) is not: it is
# kept as isolated-*.h5 and counted.
# FUZZ_SEED (default 1) seeds the mutations: runs with other seeds explore other inputs, so a
# long campaign may be made of chunks (FUZZ_SEED=2 tools/fuzz.sh 250000 run_file, ...). The HDF5
# targets run with BENTHIC_HDF5_READ_SECONDS=2 (a reading child that loops is ended after 2 s,
# not 60) and, in the plain driver, a 256 MiB data cap (--memory-mb; docs/bad-input.md).
# A campaign of many chunks that survives stops: tools/fuzz-campaign.sh.
#   tools/fuzz.sh [RUNS] [TARGET...]      targets: job_file genome run_file checkpoint
#                                                   experiment_file trajectory
set -eu
runs=${1:-1000000}
[ $# -gt 0 ] && shift
targets=${*:-job_file genome run_file checkpoint experiment_file trajectory}
seed=${FUZZ_SEED:-1}
if [ "${FUZZ_PLAIN:-0}" != 1 ] && command -v clang++-14 >/dev/null; then
  preset=fuzz
else
  preset=release
fi
build=build/$preset
dir=$PWD/$build/tests/fuzz
# FUZZ_NO_BUILD=1: the targets and seeds are made already; FUZZ_BUILD_ONLY=1: only make them
# (tools/fuzz-campaign.sh makes them once for its lanes, which must not rebuild them under each
# other).
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
  cmake --preset $preset >/dev/null
  fuzz_targets=""
  for t in $targets; do fuzz_targets="$fuzz_targets fuzz_$t"; done
  cmake --build --preset $preset -j "${JOBS:-$(nproc)}" --target benthic $fuzz_targets
  tests/fuzz/make_corpus.sh "$build/jobs/benthic" "$dir/seeds/hdf5"
fi
[ "${FUZZ_BUILD_ONLY:-0}" = 1 ] && exit 0
summary=$build/fuzz-summary.txt
echo "== $(date -u '+%Y-%m-%d %H:%M UTC') $(git rev-parse --short HEAD 2>/dev/null) $preset, $runs runs each, seed $seed" >>"$summary"
# ", N inputs crashed libhdf5, hung or died in the reading child (isolated-*.h5)", or nothing.
isolated() {
  n=$(grep -c '^isolated: ' "$1" || true)
  [ "$n" -gt 0 ] && echo ", $n inputs crashed libhdf5, hung or died in the reading child (isolated-*.h5)"
  return 0
}
for t in $targets; do
  # libhdf5 leaks a few blocks on some damaged files (docs/bad-input.md): no leak check there.
  case $t in
    job_file | genome) seeds=$dir/seeds/$t leaks=1 cap="" ;;
    *) seeds=$dir/seeds/hdf5/$t leaks=0 cap="--timeout 20 --memory-mb 256" ;;
  esac
  log=$dir/fuzz_$t-seed$seed.log
  if [ $preset = fuzz ]; then
    mkdir -p "$dir/corpus/$t"
    (cd "$dir" && ASAN_OPTIONS=detect_leaks=$leaks:abort_on_error=1 BENTHIC_HDF5_READ_SECONDS=2 ./fuzz_$t -runs="$runs" -seed="$seed" -rss_limit_mb=4096 -timeout=100 -detect_leaks=$leaks -print_final_stats=1 \
      "corpus/$t" "$seeds") >"$log" 2>&1 || { tail -40 "$log"; echo "fuzz_$t: FAILED: a crash, a hang or an error (see $log)" | tee -a "$summary"; exit 1; }
    line=$(grep -E '^Done [0-9]+ runs' "$log" | tail -1)
    echo "fuzz_$t: $line$(isolated "$log")" | tee -a "$summary"
  else
    # shellcheck disable=SC2086 # $cap is a list of options
    (cd "$dir" && BENTHIC_HDF5_READ_SECONDS=2 ./fuzz_$t --runs "$runs" --seed "$seed" $cap "$seeds") >"$log" 2>&1 ||
      { tail -20 "$log"; echo "fuzz_$t: FAILED: a crash, a hang or an error (see $log)" | tee -a "$summary"; exit 1; }
    echo "$(tail -1 "$log")$(isolated "$log")" | tee -a "$summary"
  fi
done
