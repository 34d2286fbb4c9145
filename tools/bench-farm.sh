#!/usr/bin/env bash
# Throughput of the MPI farm on this machine (docs/benchmarks.md, "MPI farm throughput"): one
# fixed small job without MPI, with 2 ranks (1 worker) and with cores + 1 ranks (one worker per
# core, oversubscribed by the master), each repeated. Evaluations per second are the stored
# results' simulated individuals (statistics/evaluated of every run file) over the wall time of
# the whole command (mpirun's start included). Efficiency: rate / (workers x the serial rate).
# The master's CPU time (user + system of rank 0, or of the serial process) is measured too.
#
#   tools/bench-farm.sh [BENTHIC]          (default: build/release/jobs/benthic)
#
#   BENCH_REPEATS=3          repetitions of each configuration
#   BENCH_RANKS="1 2 3"      configurations: 1 is without mpirun, N > 1 is mpirun -np N
#   BENCH_JOB=jobs/quickstart.toml
#   BENCH_SET="evolution.generations=4 output.trajectory_every=0"   --set overrides of the job
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
benthic=$(realpath "${1:-$here/../build/release/jobs/benthic}")
repeats=${BENCH_REPEATS:-3}
ranks_list=${BENCH_RANKS:-"1 2 $(($(nproc) + 1))"}
job=${BENCH_JOB:-$here/../jobs/quickstart.toml}
settings=${BENCH_SET:-"evolution.generations=4 output.trajectory_every=0"}
[ -x "$benthic" ] || { echo "bench-farm: $benthic is not built" >&2; exit 2; }

sets=()
for s in $settings; do sets+=(--set "$s"); done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Rank 0's (or the serial process's) CPU time, written by /usr/bin/time into a file per rank.
cat >"$work/timed.sh" <<EOF
#!/usr/bin/env bash
exec /usr/bin/time -o "$work/cpu.\${OMPI_COMM_WORLD_RANK:-0}" -f "%U %S" "\$@"
EOF
chmod +x "$work/timed.sh"

# "EVALUATIONS SECONDS": the individuals simulated, and the job's own wall time (the latest run's
# sum of statistics/wall_seconds: from the session's start to its last generation, without
# mpirun's start and the program's exit).
evaluations() {
  /usr/bin/python3 - "$1" <<'EOF'
import pathlib, sys
import h5py
evaluated, seconds = 0, 0.0
for path in sorted((pathlib.Path(sys.argv[1]) / "runs").glob("*.h5")):
    with h5py.File(path, "r") as f:
        evaluated += int(f["statistics/evaluated"][()].sum())
        seconds = max(seconds, float(f["statistics/wall_seconds"][()].sum()))
print(evaluated, seconds)
EOF
}

echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1)"
echo "job: $job ${sets[*]}"
echo "benthic: $benthic"
echo
printf '%-24s %6s %6s %7s %7s %8s %10s %10s %11s %10s\n' configuration repeat evals wall_s eval/s \
  job_s eval/s_job master_cpu efficiency "load(1min)"
declare -A rates
for ranks in $ranks_list; do
  for r in $(seq 1 "$repeats"); do
    out="$work/out-$ranks-$r"
    load=$(cut -d' ' -f1 /proc/loadavg)
    rm -f "$work"/cpu.*
    start=$(date +%s.%N)
    if [ "$ranks" -eq 1 ]; then
      "$work/timed.sh" "$benthic" run "$job" "${sets[@]}" --out "$out" >"$out.log" 2>&1
      label="serial (no mpirun)"
    else
      "$here/../cluster/benthic-launch.sh" --benthic "$benthic" \
        --mpi-arg "$work/timed.sh" -n "$ranks" -- run "$job" "${sets[@]}" --out "$out" \
        >"$out.log" 2>&1
      label="$ranks ranks ($((ranks - 1)) worker(s))"
    fi || { cat "$out.log" >&2; exit 1; }
    end=$(date +%s.%N)
    read -r evals job_seconds < <(evaluations "$out")
    wall=$(echo "$end - $start" | bc -l)
    rate=$(echo "$evals / $wall" | bc -l)
    cpu=$(awk '{print $1 + $2}' "$work/cpu.0")
    rates[$ranks]="${rates[$ranks]:-} $rate"
    efficiency="-"
    if [ "$ranks" -gt 1 ] && [ -n "${serial_rate:-}" ]; then
      efficiency=$(printf '%.0f %%' "$(echo "100 * $rate / ($serial_rate * ($ranks - 1))" | bc -l)")
    fi
    job_rate=$(echo "$evals / $job_seconds" | bc -l)
    printf '%-24s %6s %6s %7.1f %7.2f %8.1f %10.2f %10.1f %11s %10s\n' "$label" "$r" "$evals" \
      "$wall" "$rate" "$job_seconds" "$job_rate" "$cpu" "$efficiency" "$load"
    rm -rf "$out"
  done
  if [ "$ranks" -eq 1 ]; then
    # The serial reference: the median of its repetitions.
    serial_rate=$(printf '%s\n' ${rates[1]} | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  fi
done
echo
echo "median evaluations per second (efficiency against the serial median):"
for ranks in $ranks_list; do
  median=$(printf '%s\n' ${rates[$ranks]} | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
  if [ "$ranks" -eq 1 ]; then
    printf '  %-24s %8.2f\n' "serial" "$median"
  elif [ -n "${serial_rate:-}" ]; then
    printf '  %-24s %8.2f  %3.0f %%\n' "$ranks ranks" "$median" \
      "$(echo "100 * $median / ($serial_rate * ($ranks - 1))" | bc -l)"
  else
    printf '  %-24s %8.2f\n' "$ranks ranks" "$median"
  fi
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
