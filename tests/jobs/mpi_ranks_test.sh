#!/usr/bin/env bash
# The MPI farm end to end: the `benthic` executable under mpirun (docs/mpi-farm.md).
#
#   mpi_ranks_test.sh MODE BENTHIC MPIEXEC
#
#   ranks     a small job gives the same results without MPI and with 1, 2 and 3 ranks (3 ranks
#             oversubscribe a 2-core machine): the console's generation lines, and the stored
#             runs/*.h5 once `benthic run` writes them, timings and host aside
#   shutdown  every command ends every rank, failing ones included, and mpirun returns the
#             master's status; only rank 0 prints
#   signals   SIGUSR1 or SIGTERM to mpirun (which forwards them to every rank) and SIGTERM to
#             rank 0 alone stop a running job cleanly: every rank returns, nobody is killed
set -uo pipefail

mode=$1
benthic=$2
mpiexec=$3

# Open MPI refuses to run as root, and more ranks than cores, unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Sets `out` to `--out $work/NAME` once `benthic run` stores results (never into the working
# directory).
stores=false
"$benthic" run --help | grep -q -- "--out" && stores=true
out=()
output_to() {
  if $stores; then out=(--out "$work/$1"); else out=(); fi
}

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

# mpirun -np N benthic ARGS..., killed if it hangs.
mpi() {
  local ranks=$1
  shift
  timeout --signal=KILL 300 "$mpiexec" -np "$ranks" "$benthic" "$@"
}

# 2 conditions x 1 run, 8 genomes, 3 generations, evaluations of at most 20 time units.
write_job() {
  cat >"$1" <<EOF
preset = "paper"
[experiment]
name = "farm-ranks"
conditions = ["survival", "nm0"]
runs_per_condition = 1
[evolution]
population = 8
generations = $2
[novelty]
k = 3
[world]
duration = 20.0
max_cells = 40
EOF
}

# A run's output must show no rank dying and no worker printing anything but warnings.
check_clean() {
  local log=$1
  if grep -Eq "mpirun noticed|exited on signal|MPI_ABORT|terminate called" "$log"; then
    cat "$log" >&2
    fail "$log: a rank did not return normally"
  fi
}

# Compares the HDF5 files of stores (directories) with those of the first: every dataset and
# attribute, except timings and the host and rank count that made the file. One Python for all.
compare_stores() {
  /usr/bin/python3 - "$@" <<'EOF'
import pathlib, re, sys
import h5py, numpy

# Names of what may differ between two runs of one job (a checkpoint's checksum covers its
# timings and host too).
circumstantial = re.compile(r"(second|time|elapsed|wall|host|rank|process|date|created|checksum)",
                            re.IGNORECASE)

def canonical(value):
    """A value as comparable text: strings by content, numbers by dtype, shape and bytes."""
    a = numpy.asarray(value)
    if a.dtype.kind in "OSU":
        return repr(a.shape) + repr([x.decode() if isinstance(x, bytes) else str(x)
                                     for x in a.ravel().tolist()])
    return a.dtype.str + repr(a.shape) + a.tobytes().hex()

def items(path):
    found = {}
    def add_attributes(name, obj):
        for key, value in obj.attrs.items():
            if not circumstantial.search(key):
                found[name + "@" + key] = canonical(value)
    def visit(name, obj):
        add_attributes(name, obj)
        if isinstance(obj, h5py.Dataset) and not circumstantial.search(name.split("/")[-1]):
            found[name] = canonical(obj[()])
    with h5py.File(path, "r") as f:
        add_attributes("/", f)
        f.visititems(visit)
    return found

reference, *others = map(pathlib.Path, sys.argv[1:])
files = sorted(p.relative_to(reference) for p in reference.rglob("*.h5"))
failed = False
for other in others:
    for file in files:
        a, b = items(reference / file), items(other / file) if (other / file).exists() else {}
        differing = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
        if differing:
            print(f"{other / file} differs from {reference / file}: {', '.join(differing[:20])}")
            failed = True
if failed:
    sys.exit(1)
print(f"all {len(files)} stored HDF5 files of {reference.name} identical in", *(o.name for o in others))
EOF
}

rank_independence() {
  write_job "$work/small.toml" 3
  local label
  for label in serial np1 np2 np3; do
    output_to $label
    if [ "$label" = serial ]; then
      timeout --signal=KILL 300 "$benthic" run "$work/small.toml" "${out[@]}" >"$work/$label.log" 2>&1
    else
      mpi "${label#np}" run "$work/small.toml" "${out[@]}" >"$work/$label.log" 2>&1
    fi || { cat "$work/$label.log" >&2; fail "$label: benthic run failed"; }
    check_clean "$work/$label.log"
    # Generation lines in any order (runs interleave differently), without the timing tail.
    grep '^run ' "$work/$label.log" | sed 's/ *|.*//' | sort >"$work/$label.lines"
  done
  [ "$(wc -l <"$work/serial.lines")" -eq 6 ] || fail "expected 6 generation lines (2 runs x 3)"
  for label in np1 np2 np3; do
    diff "$work/serial.lines" "$work/$label.lines" >&2 || fail "$label differs from serial"
  done
  if $stores; then
    compgen -G "$work/serial/runs/*.h5" >/dev/null || fail "benthic run stored no runs/*.h5"
    compare_stores "$work/serial" "$work/np1" "$work/np2" "$work/np3" || fail "stored files differ"
  fi
  echo "generation lines identical without MPI and with 1, 2 and 3 ranks"
}

# Runs `mpi 3 ARGS` and checks its status and that only rank 0 printed `expected` (once).
expect_status() {
  local status=$1 expected=$2
  shift 2
  mpi 3 "$@" >"$work/out.log" 2>&1
  local got=$?
  [ "$got" -eq "$status" ] || { cat "$work/out.log" >&2; fail "benthic $*: status $got, expected $status"; }
  check_clean "$work/out.log"
  [ "$(grep -c -- "$expected" "$work/out.log")" -eq 1 ] ||
    { cat "$work/out.log" >&2; fail "benthic $*: expected '$expected' once"; }
}

shutdown_after_every_command() {
  write_job "$work/small.toml" 1
  expect_status 0 "Subcommands:" --help
  expect_status 0 "farm-ranks" job "$work/small.toml"
  expect_status 0 "valid" validate "$work/small.toml"
  output_to missing
  expect_status 1 "cannot read the job file" run "$work/missing.toml" "${out[@]}"
  output_to invalid
  expect_status 1 "evolution.population: must be" run "$work/small.toml" --set evolution.population=-1 \
    "${out[@]}"
  expect_status 2 "Run with --help" bogus
  output_to finished
  expect_status 0 "all 2 runs finished" run "$work/small.toml" "${out[@]}"
  echo "every command ended every rank with the master's status"
}

# Starts a long job under mpirun -np 3, waits for its first generation, sends `signal` to
# `target` (mpirun or rank0), and checks that the job stops early and every rank returns.
stop_with() {
  local signal=$1 target=$2
  write_job "$work/long.toml" 100000
  local log="$work/stop-$signal-$target.log"
  output_to "stop-$signal-$target"
  "$mpiexec" -np 3 "$benthic" run "$work/long.toml" "${out[@]}" >"$log" 2>&1 &
  local mpirun_pid=$!
  local waited=0
  until grep -q '^run ' "$log" 2>/dev/null; do
    kill -0 $mpirun_pid 2>/dev/null || { cat "$log" >&2; fail "the job ended early"; }
    sleep 0.2
    waited=$((waited + 1))
    [ $waited -lt 600 ] || { kill -KILL $mpirun_pid; fail "no generation within 120 s"; }
  done
  local pid=$mpirun_pid
  if [ "$target" = rank0 ]; then
    local child
    for child in $(pgrep -P $mpirun_pid); do
      tr '\0' '\n' <"/proc/$child/environ" 2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=0 && pid=$child
    done
    [ "$pid" != "$mpirun_pid" ] || { kill -KILL $mpirun_pid; fail "rank 0 not found"; }
  fi
  kill -s "$signal" "$pid"
  waited=0
  while kill -0 $mpirun_pid 2>/dev/null; do
    sleep 0.1
    waited=$((waited + 1))
    [ $waited -lt 600 ] || { kill -KILL $mpirun_pid; fail "SIG$signal to $target: no exit in 60 s"; }
  done
  wait $mpirun_pid
  local status=$?
  check_clean "$log"
  grep -qi "stop" "$log" || { cat "$log" >&2; fail "SIG$signal: no stop reported"; }
  [ "$status" -le 1 ] || { cat "$log" >&2; fail "SIG$signal to $target: status $status"; }
  echo "SIG$signal to $target stopped the job, every rank returned (status $status)"
}

case $mode in
  ranks) rank_independence ;;
  shutdown) shutdown_after_every_command ;;
  signals)
    stop_with USR1 mpirun
    stop_with TERM rank0
    stop_with TERM mpirun
    ;;
  *) fail "unknown mode $mode" ;;
esac
