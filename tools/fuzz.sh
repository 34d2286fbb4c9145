#!/bin/sh
# The long fuzz run (`make fuzz`, docs/bad-input.md): every fuzz target of tests/fuzz for RUNS
# executions (default 1,000,000), from the seeds the default suite uses. With clang-14 the targets
# are built with libFuzzer, ASan and UBSan (`cmake --preset fuzz`, build/fuzz); without it, or with
# FUZZ_PLAIN=1, the plain mutation loop of the release build. The executions of each target and
# what it found are appended to BUILD/fuzz-summary.txt; a crash leaves its input in
# BUILD/tests/fuzz (crash-*, hang-*, or libFuzzer's crash-<sha1>), and the run stops there.
# A crash of benthic's own reading code in the HDF5 readers' child process is such a crash; an
# input that crashed libhdf5 there (or hung it, or killed the child without a stack) is not: it is
# kept as isolated-*.h5 and counted. An input on which glibc's allocator found the heap damaged
# (isolated-*-heap-damaged-*.h5) does not say whose code damaged it: the plain driver's inputs of
# that kind are read again by the AddressSanitizer build of the target (build/debug, made here
# unless FUZZ_TRIAGE=0), which stops at the bad access itself; one it names benthic's code is a
# crash.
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
  if [ $preset = release ] && [ "${FUZZ_TRIAGE:-1}" = 1 ]; then
    hdf5_targets=""
    for t in $targets; do
      case $t in job_file | genome) ;; *) hdf5_targets="$hdf5_targets fuzz_$t" ;; esac
    done
    if [ -n "$hdf5_targets" ]; then
      cmake --preset debug >/dev/null
      cmake --build --preset debug -j "${JOBS:-$(nproc)}" --target $hdf5_targets
    fi
  fi
fi
[ "${FUZZ_BUILD_ONLY:-0}" = 1 ] && exit 0
summary=$build/fuzz-summary.txt
echo "== $(date -u '+%Y-%m-%d %H:%M UTC') $(git rev-parse --short HEAD 2>/dev/null) $preset, $runs runs each, seed $seed" >>"$summary"
# ", N inputs crashed libhdf5, damaged the heap, hung or died in the reading child (isolated-*.h5)",
# or nothing.
isolated() {
  n=$(grep -c '^isolated: ' "$1" || true)
  [ "$n" -gt 0 ] && echo ", $n inputs crashed libhdf5, damaged the heap, hung or died in the reading child (isolated-*.h5)"
  return 0
}
# Reads each heap-damaged input of LOG again with the AddressSanitizer build of target T, in a
# scratch directory, and sets $triage to the words of the summary line; a read that ends in a
# crash of benthic's code there stops the run (FAILED). Its output goes to LOG ("asan: ").
triage_heap_damage() {
  t=$1 log=$2 triage=""
  inputs=$(sed -n "s/^isolated: \(isolated-$t-heap-damaged-[0-9a-f]*\.h5\) .*/\1/p" "$log" | sort -u)
  [ -n "$inputs" ] || return 0
  n=$(echo "$inputs" | wc -l)
  asan=$PWD/build/debug/tests/fuzz/fuzz_$t
  if [ ! -x "$asan" ]; then
    triage=", $n heap damage not triaged (no $asan)"
    return 0
  fi
  scratch=$dir/asan-triage
  mkdir -p "$scratch"
  in_hdf5=0
  for input in $inputs; do
    # The plain driver's memory cap (--memory-mb 256), as the sanitizer's: without it a damaged
    # length makes the target clear gigabytes (20 times slower, the same ending).
    if ! out=$(cd "$scratch" && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:max_allocation_size_mb=256:allocator_may_return_null=1 BENTHIC_HDF5_READ_SECONDS=60 \
      "$asan" --runs 1 "$dir/$input" 2>&1); then
      echo "$out" | sed 's/^/asan: /' >>"$log"
      echo "fuzz_$t: FAILED: under AddressSanitizer $input crashed benthic's own code (see $log)" | tee -a "$summary"
      exit 1
    fi
    echo "$out" | sed 's/^/asan: /' >>"$log"
    case $out in *"isolated: isolated-$t-hdf5-crashed-"*) in_hdf5=$((in_hdf5 + 1)) ;; esac
  done
  rm -rf "$scratch"
  triage=", $n heap damage read again under AddressSanitizer: $in_hdf5 in libhdf5, $((n - in_hdf5)) not reproduced (kept)"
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
    line="$(tail -1 "$log")$(isolated "$log")"
    triage_heap_damage "$t" "$log"
    echo "$line$triage" | tee -a "$summary"
  fi
done
