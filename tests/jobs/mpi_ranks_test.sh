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
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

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

# Compares the HDF5 files of stores (directories) with those of the first, by content: every
# dataset and attribute, timings and the host and rank count that made the file aside
# (tests/jobs/mpi_compare_stores.py).
compare_stores() {
  /usr/bin/python3 "$here/mpi_compare_stores.py" "$@"
}

# The comparison must see a change in a variable-length string and in numbers: alters a copy of
# `store` and expects compare_stores to fail on it.
check_comparison_catches_changes() {
  local store=$1 name
  for name in individuals/failure_reason individuals/survival individuals/descriptor \
    archive/descriptor statistics/best proteins/id; do
    rm -rf "$work/altered"
    cp -r "$store" "$work/altered"
    /usr/bin/python3 "$here/mpi_compare_stores.py" --alter "$work/altered" "$name" >/dev/null ||
      fail "could not alter $name"
    if compare_stores "$store" "$work/altered" >"$work/altered.log" 2>&1; then
      cat "$work/altered.log" >&2
      fail "compare_stores missed a change of $name"
    fi
    grep -q "$name" "$work/altered.log" || { cat "$work/altered.log" >&2; fail "$name not named"; }
  done
  echo "the comparison catches a changed string, survival, descriptor, archive, statistic, protein"
}

# A step budget that most evaluations exceed: the job still completes, under mpirun as without,
# with the same failures and their reasons stored.
failed_evaluations_are_stored_alike() {
  local label
  for label in budget-serial budget-np3; do
    if [ "$label" = budget-serial ]; then
      timeout --signal=KILL 300 "$benthic" run "$work/small.toml" --set guards.max_steps=300 \
        --out "$work/$label" >"$work/$label.log" 2>&1
    else
      mpi 3 run "$work/small.toml" --set guards.max_steps=300 --out "$work/$label" \
        >"$work/$label.log" 2>&1
    fi || { cat "$work/$label.log" >&2; fail "$label: benthic run failed"; }
    check_clean "$work/$label.log"
  done
  compare_stores "$work/budget-serial" "$work/budget-np3" || fail "failed evaluations differ"
  /usr/bin/python3 - "$work/budget-np3" <<'EOF' || fail "failures not stored"
import pathlib, sys
import h5py
failed = 0
for path in sorted((pathlib.Path(sys.argv[1]) / "runs").glob("*.h5")):
    with h5py.File(path, "r") as f:
        flags = f["individuals/failed"][()]
        reasons = f["individuals/failure_reason"].asstr()[()]
        for flag, reason in zip(flags, reasons):
            if bool(flag) != ("step budget of 300 steps exceeded" in reason):
                sys.exit(f"{path}: failed={flag} with reason {reason!r}")
        failed += int(flags.sum())
if failed == 0:
    sys.exit("no evaluation failed its step budget")
print(f"{failed} evaluations failed their step budget, each with its reason, alike with 3 ranks")
EOF
}

# The console's lines without the UTC time stamp each progress line starts with.
without_stamps() {
  sed -E 's/^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z //' "$1"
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
    # Generation lines in any order (runs interleave differently), without their time stamps.
    without_stamps "$work/$label.log" | grep '^run ' | sort >"$work/$label.lines"
  done
  [ "$(wc -l <"$work/serial.lines")" -eq 6 ] || fail "expected 6 generation lines (2 runs x 3)"
  for label in np1 np2 np3; do
    diff "$work/serial.lines" "$work/$label.lines" >&2 || fail "$label differs from serial"
  done
  if $stores; then
    compgen -G "$work/serial/runs/*.h5" >/dev/null || fail "benthic run stored no runs/*.h5"
    compare_stores "$work/serial" "$work/np1" "$work/np2" "$work/np3" || fail "stored files differ"
    check_status "$work/np3" finished || fail "np3: status.json"
    without_stamps "$work/np3.log" | grep -q '^== 2/2 runs done, 6/6 generations, .* evaluations/s, .* elapsed, about 0 s left$' ||
      { cat "$work/np3.log" >&2; fail "np3: no final overall progress line"; }
    check_comparison_catches_changes "$work/np3"
    failed_evaluations_are_stored_alike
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

# Checks DIR/status.json against experiment.h5: `state` as expected, the runs, their status and
# generations the same as the table of runs, runs_done the finished ones.
check_status() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import json, pathlib, sys
import h5py
directory, state = pathlib.Path(sys.argv[1]), sys.argv[2]
status = json.loads((directory / "status.json").read_text())
problems = []
keys = ["experiment", "state", "updated", "generations", "runs_total", "runs_done", "overall", "runs"]
if list(status) != keys:
    problems.append(f"keys {list(status)}, expected {keys}")
if status["state"] != state:
    problems.append(f"state {status['state']!r}, expected {state!r}")
with h5py.File(directory / "experiment.h5", "r") as f:
    files = [p.decode() for p in f["runs/file"][()]]
    done = [int(g) for g in f["runs/generations_done"][()]]
    generations = int(f.attrs["generations"])
if status["generations"] != generations or status["runs_total"] != len(files):
    problems.append(f"generations {status['generations']}, runs_total {status['runs_total']}")
finished = sum(entry["status"] == "finished" for entry in status["runs"])
if status["runs_done"] != finished:
    problems.append(f"runs_done {status['runs_done']} but {finished} runs finished")
for file, generations_done, entry in zip(files, done, status["runs"]):
    if file != f"runs/{entry['name']}.h5" or entry["generations_done"] < generations_done - 1:
        problems.append(f"run {entry} against {file} at {generations_done}")
    if state == "finished" and (entry["status"] != "finished" or entry["generations_done"] != generations):
        problems.append(f"run {entry['name']} not finished")
if problems:
    print(f"{directory}/status.json:", "; ".join(problems))
    sys.exit(1)
EOF
}

# Checks a stopped store: state `stopped` in status.json and experiment.h5, and every run at its
# newest checkpoint (generations_done is the generation of that checkpoint, or 0 without one).
check_stopped_store() {
  /usr/bin/python3 - "$1" <<'EOF'
import json, pathlib, sys
import h5py
directory = pathlib.Path(sys.argv[1])
status = json.loads((directory / "status.json").read_text())
problems = []
if status["state"] != "stopped":
    problems.append(f"status.json state {status['state']!r}, expected 'stopped'")
with h5py.File(directory / "experiment.h5", "r") as f:
    names = [p.decode().removeprefix("runs/").removesuffix(".h5") for p in f["runs/file"][()]]
    done = list(f["runs/generations_done"][()])
    stored = [s.decode() for s in f["runs/status"][()]]
for name, generations, run_status, entry in zip(names, done, stored, status["runs"]):
    if run_status != "stopped" or entry["status"] != "stopped":
        problems.append(f"{name}: status {run_status} / {entry['status']}, expected stopped")
    if entry["generations_done"] != generations:
        problems.append(f"{name}: status.json says {entry['generations_done']} generations, "
                        f"experiment.h5 {generations}")
    checkpoints = sorted((directory / "checkpoints" / name).glob("gen-*.ckpt.h5"))
    newest = 0
    if checkpoints:
        with h5py.File(checkpoints[-1], "r") as c:
            newest = int(c.attrs["generation"])
    if newest != generations:
        problems.append(f"{name}: newest checkpoint at generation {newest}, {generations} done")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"{directory.name}: stopped, {len(names)} runs at their checkpoints {done}")
EOF
}

# Starts a job under mpirun -np 3, waits for its first generation, sends `signal` to `target`
# (mpirun or rank0), and checks that the job stops early, every rank returns, every run is
# checkpointed, the message says how to resume, and that resuming (under mpirun) gives the
# uninterrupted job's files.
stop_with() {
  local signal=$1 target=$2
  local log="$work/stop-$signal-$target.log"
  local dir="$work/stop-$signal-$target"
  "$mpiexec" -np 3 "$benthic" run "$work/stop.toml" --out "$dir" >"$log" 2>&1 &
  local mpirun_pid=$!
  local waited=0
  until without_stamps "$log" 2>/dev/null | grep -q '^run '; do
    kill -0 $mpirun_pid 2>/dev/null || { cat "$log" >&2; fail "the job ended early"; }
    sleep 0.2
    waited=$((waited + 1))
    [ $waited -lt 600 ] || { kill -KILL $mpirun_pid; fail "no generation within 120 s"; }
  done
  check_status "$dir" running || { kill -KILL $mpirun_pid; fail "status.json while running"; }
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
  grep -q "all .* runs finished" "$log" && fail "SIG$signal to $target: the job finished before the stop"
  grep -q "stopped by signal" "$log" || { cat "$log" >&2; fail "SIG$signal: no stop reported"; }
  grep -q "benthic resume $dir" "$log" || { cat "$log" >&2; fail "SIG$signal: no resume command"; }
  [ "$status" -eq 1 ] || { cat "$log" >&2; fail "SIG$signal to $target: status $status, expected 1"; }
  check_status "$dir" stopped || fail "SIG$signal to $target: status.json"
  check_stopped_store "$dir" || fail "SIG$signal to $target: the runs are not all checkpointed"
  mpi 3 resume "$dir" >"$log.resume" 2>&1 || { cat "$log.resume" >&2; fail "resume after SIG$signal failed"; }
  check_clean "$log.resume"
  compare_stores "$work/uninterrupted" "$dir" || fail "resumed after SIG$signal to $target: files differ"
  check_status "$dir" finished || fail "resumed after SIG$signal to $target: status.json"
  echo "SIG$signal to $target stopped the job, every rank returned (status $status); resumed, identical"
}

signals() {
  write_job "$work/stop.toml" 25
  # The reference: the same job uninterrupted, without MPI.
  timeout --signal=KILL 300 "$benthic" run "$work/stop.toml" --out "$work/uninterrupted" \
    >"$work/uninterrupted.log" 2>&1 || { cat "$work/uninterrupted.log" >&2; fail "uninterrupted run failed"; }
  stop_with USR1 mpirun
  stop_with TERM rank0
  stop_with TERM mpirun
}

case $mode in
  ranks) rank_independence ;;
  shutdown) shutdown_after_every_command ;;
  signals) signals ;;
  *) fail "unknown mode $mode" ;;
esac
