#!/usr/bin/env bash
# Runs every Google Benchmark binary of BUILD/tests/bench and records the results: one JSON file
# per binary (Google Benchmark's own format, every repetition kept) and summary.txt, a short table
# of medians and spreads with the machine and its load. docs/benchmarks.md keeps the results.
#
# Usage: tools/run-benchmarks.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR    a configured and built tree (default build/release; `make bench` builds it)
#   OUT_DIR      where the results go (default BUILD_DIR/benchmark-results)
# Environment:
#   REPETITIONS  runs of each benchmark, for the spread (default 3)
#   MIN_TIME     seconds each repetition runs at least (default 1; fixed-iteration ones ignore it)
#   FILTER       a regex of benchmark names, passed to --benchmark_filter (default: all)
#
# The machine may be shared (other builds): prefer CPU time, and compare the spread, not a value.
set -euo pipefail

build=${1:-build/release}
out=${2:-$build/benchmark-results}
repetitions=${REPETITIONS:-3}
min_time=${MIN_TIME:-1}
filter=${FILTER:-.}

bench_dir=$build/tests/bench
shopt -s nullglob
binaries=("$bench_dir"/*_bench)
if [ ${#binaries[@]} -eq 0 ]; then
  echo "run-benchmarks: no *_bench binary in $bench_dir (build first: make bench, or" >&2
  echo "  cmake --build $build --target physics_bench world_bench grn_bench evaluation_bench)" >&2
  exit 1
fi
mkdir -p "$out"

machine() {
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p') (family $(lscpu | sed -n 's/^CPU family: *//p')" \
    "model $(lscpu | sed -n 's/^Model: *//p')), $(nproc) cores"
  echo "build:   $(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt") $(sed -n \
    's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt"), CMAKE_CXX_FLAGS='$(sed -n \
    's/^CMAKE_CXX_FLAGS:[A-Z]*=//p' "$build/CMakeCache.txt")'"
  echo "commit:  $(git -C "$(dirname "$0")/.." rev-parse --short HEAD 2>/dev/null || echo unknown)"
  echo "date:    $(date -u +%Y-%m-%dT%H:%M:%SZ)"
}

{
  machine
  echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
} >"$out/machine.txt"

rm -f "$out"/*_bench.json "$out"/*_bench.txt  # a summary of this run only
for binary in "${binaries[@]}"; do
  name=$(basename "$binary")
  if [ -z "$("$binary" --benchmark_list_tests --benchmark_filter="$filter")" ]; then continue; fi
  echo "run-benchmarks: $name (load $(cut -d' ' -f1 /proc/loadavg))" >&2
  # The console shows the aggregates (and goes to NAME.txt); the JSON keeps every repetition.
  "$binary" --benchmark_filter="$filter" \
    --benchmark_repetitions="$repetitions" \
    --benchmark_min_time="$min_time" \
    --benchmark_display_aggregates_only=true \
    --benchmark_out="$out/$name.json" --benchmark_out_format=json \
    --benchmark_counters_tabular=true | tee "$out/$name.txt" >&2
done

echo "load after:  $(cut -d' ' -f1-3 /proc/loadavg)" >>"$out/machine.txt"

# The summary: per benchmark, the median CPU time and ns per cell-step over the repetitions, with
# their min-max spread, and the rates the benchmark reports.
python3 - "$out" >"$out/summary.txt" <<'EOF'
import json, pathlib, statistics, sys

out = pathlib.Path(sys.argv[1])
print((out / "machine.txt").read_text().rstrip())
print()
print(f"{'benchmark':44} {'CPU time (median, min-max)':>30} {'ns/cell-step (median, min-max)':>32}"
      f" {'cell-steps/s':>13} {'evals/s':>9}")
for path in sorted(out.glob("*_bench.json")):
    runs = {}
    for b in json.loads(path.read_text())["benchmarks"]:
        if b.get("run_type") == "iteration":
            runs.setdefault(b["run_name"], []).append(b)
    for name, reps in runs.items():
        unit = reps[0]["time_unit"]
        cpu = [r["cpu_time"] for r in reps]
        cell = [r["ns_per_cell_step"] for r in reps if "ns_per_cell_step" in r]
        rate = [r["cell_steps_per_s"] for r in reps if "cell_steps_per_s" in r]
        evals = [r["evaluations_per_s"] for r in reps if "evaluations_per_s" in r]
        cpu_text = f"{statistics.median(cpu):.4g} {unit} ({min(cpu):.4g}-{max(cpu):.4g})"
        cell_text = (f"{statistics.median(cell):.0f} ({min(cell):.0f}-{max(cell):.0f})"
                     if cell else "-")
        rate_text = f"{statistics.median(rate):.3g}" if rate else "-"
        evals_text = f"{statistics.median(evals):.3g}" if evals else "-"
        print(f"{name:44} {cpu_text:>30} {cell_text:>32} {rate_text:>13} {evals_text:>9}")
EOF
cat "$out/summary.txt"
echo "run-benchmarks: results in $out" >&2
