#!/usr/bin/env bash
# The cluster/ scripts against a real SLURM: a single-node cluster started on this machine by
# cluster/slurm-local.sh, and a tiny job submitted with each batch script (tests/cluster/README.md).
#
#   tests/cluster/slurm_test.sh [BENTHIC]     # BENTHIC: the program (default: $BENTHIC, else
#                                             # build/release/jobs/benthic)
#
# Steps (each printed as it starts):
#   0. prerequisites: root; Debian's slurmctld slurmd slurm-client munge (installed with apt-get
#      when missing), /usr/bin/python3 with h5py (python3-h5py), mpirun
#   1. the launcher adds exactly the Open MPI flags needed (root, oversubscription, hostfile)
#   2. the local cluster starts, its node goes idle, and a trivial sbatch job completes
#   3. (a) cluster/experiment.sbatch runs the whole job as one MPI job: every run finished
#   4. (b) cluster/array.sbatch runs it as a job array, one run per task: each task finished its
#      own run (condition and seed), and its stored run equals the same run of (a)
#   5. (c) a longer job sent `scancel --signal=USR1 --batch` checkpoints, requeues itself,
#      resumes and finishes, and its stored runs equal those of an uninterrupted run
#   6. a plain `scancel JOBID` ends a job for good: the batch shell does not requeue it
#   7. (optional, BENTHIC_TEST_TIME_LIMIT=1) a job under a real time limit requeues itself
#      (`--signal=B:USR1@45`) until its runs are finished
#   8. the cluster stops: its daemons are gone, its directory wiped (also on failure: trap EXIT)
# Exit status: 0 passed, 1 failed (with a message saying what), 77 cannot run here (not root, or
# packages missing and no apt-get): CTest's SKIP_RETURN_CODE.
# BENTHIC_TEST_KEEP=1 keeps the work directory (it is kept anyway when the test fails);
# BENTHIC_TEST_TIME_LIMIT=1 adds step 7 (about 2 minutes more).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
benthic="${1:-${BENTHIC:-$repo/build/release/jobs/benthic}}"
python=/usr/bin/python3
started=$SECONDS

step() { printf '\n=== [%3ds] %s\n' $((SECONDS - started)) "$*"; }
note() { printf '    %s\n' "$*"; }
fail() { printf '\nFAIL: %s\n' "$*" >&2; exit 1; }
skip() { printf '\nSKIP: %s\n' "$*" >&2; exit 77; }

# ----------------------------------------------------------------------------------------------
step "0. prerequisites"
[[ "$(id -u)" -eq 0 ]] || skip "needs root (slurmd starts jobs as their users; apt-get)"
[[ -x "$benthic" ]] || fail "benthic not found at $benthic (build it, or pass its path)"
benthic="$(cd "$(dirname "$benthic")" && pwd)/$(basename "$benthic")"
grep -q -- "--out" <<<"$("$benthic" run --help)" || fail "$benthic run has no --out option yet"
command -v mpirun >/dev/null || fail "mpirun not found (apt-get install openmpi-bin)"
missing=()
for tool in slurmctld:slurmctld slurmd:slurmd sbatch:slurm-client munged:munge; do
  command -v "${tool%%:*}" >/dev/null || missing+=("${tool#*:}")
done
"$python" -c "import h5py" 2>/dev/null || missing+=(python3-h5py)
if [[ ${#missing[@]} -gt 0 ]]; then
  command -v apt-get >/dev/null || skip "missing ${missing[*]} and no apt-get to install them"
  note "installing ${missing[*]} with apt-get"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >/dev/null || fail "apt-get update failed"
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    fail "apt-get install ${missing[*]} failed"
fi
note "benthic: $benthic"
note "slurm: $(slurmctld -V), $(mpirun --version | head -n1)"

work="$(mktemp -d "${TMPDIR:-/tmp}/benthic-slurm-test.XXXXXX")"
cluster_dir="$work/slurm"
cluster_up=0
finish() {
  local status=$?
  trap - EXIT
  if [[ "$cluster_up" -eq 1 ]]; then
    step "stopping the local cluster"
    "$repo/cluster/slurm-local.sh" stop "$cluster_dir" || true
  fi
  if [[ "$status" -eq 0 && "${BENTHIC_TEST_KEEP:-0}" != 1 ]]; then
    rm -rf "$work"
  else
    echo "work directory kept: $work" >&2
  fi
  exit "$status"
}
trap finish EXIT
trap 'echo "interrupted" >&2; exit 130' INT
trap 'echo "terminated" >&2; exit 143' TERM
cd "$work"
export BENTHIC="$benthic"      # for the launcher, inside the jobs too (sbatch passes the environment)
# BENTHIC_LAUNCH is left unset: the batch scripts must find cluster/benthic-launch.sh themselves.
unset BENTHIC_LAUNCH

# ----------------------------------------------------------------------------------------------
step "1. the launcher's flags (dry runs)"
# launch [VAR=VALUE...] ARGS...: the launcher's dry run, outside any SLURM job unless told.
launch() {
  local vars=()
  while [[ $# -gt 0 && "$1" == *=* && "$1" != -* ]]; do vars+=("$1"); shift; done
  env -u SLURM_JOB_ID -u SLURM_NTASKS -u SLURM_TASKS_PER_NODE "${vars[@]}" \
    "$repo/cluster/benthic-launch.sh" --dry-run "$@" 2>&1
}
cores="$(nproc)"
expect_line() {   # expect_line WHAT yes|no TEXT LINE: LINE does (yes) or does not (no) hold TEXT
  local has=no
  grep -qF -e "$3" <<<"$4" && has=yes
  [[ "$has" == "$2" ]] || fail "launcher, $1: expected '$3' $([[ $2 == yes ]] && echo in || echo "not in"): $4"
}
line="$(launch -n "$cores" run x.toml --out y)"
expect_line "as root" yes "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "$line"
expect_line "-n cores" no "--oversubscribe" "$line"
expect_line "the command" yes "mpirun -np $cores $benthic run x.toml --out y" "$line"
line="$(launch -n $((cores + 1)) run x.toml)"
expect_line "-n cores+1" yes "--oversubscribe" "$line"
printf 'nodeA slots=2 # a comment\nnodeB\n' >hosts.txt
line="$(launch --hostfile hosts.txt -n 3 run x.toml)"
expect_line "hostfile of 3 slots, 3 ranks" yes "--hostfile hosts.txt" "$line"
expect_line "hostfile of 3 slots, 3 ranks" no "--oversubscribe" "$line"
line="$(launch --hostfile hosts.txt -n 4 run x.toml)"
expect_line "hostfile of 3 slots, 4 ranks" yes "--oversubscribe" "$line"
line="$(launch SLURM_JOB_ID=1 SLURM_NTASKS=2 SLURM_TASKS_PER_NODE=2 run x.toml)"
expect_line "in a SLURM job of 2 tasks" yes "mpirun -np 2 $benthic" "$line"
expect_line "in a SLURM job of 2 tasks" no "--oversubscribe" "$line"
line="$(launch SLURM_JOB_ID=1 SLURM_NTASKS=1 SLURM_TASKS_PER_NODE=1 -n 2 run x.toml)"
expect_line "2 ranks in a SLURM job of 1 task" yes "--oversubscribe" "$line"
note "root variables, --oversubscribe beyond the cores / hostfile slots / SLURM tasks, --hostfile"

# ----------------------------------------------------------------------------------------------
step "2. a local single-node SLURM cluster"
cluster_up=1
exports="$("$repo/cluster/slurm-local.sh" start "$cluster_dir")" || fail "the local cluster did not start"
eval "$exports"
[[ "$SLURM_CONF" == "$cluster_dir/slurm.conf" ]] || fail "slurm-local.sh exported SLURM_CONF=$SLURM_CONF"
sinfo

# job_field JOB FIELD: one field of `scontrol show job` (the first task's for an array).
job_field() {
  { scontrol show job -o "$1" 2>/dev/null || true; } | sed -n '1p' | tr ' ' '\n' | sed -n "s/^$2=//p"
}
# show_job_output FILE...: prints a job's output files (after a failure).
show_job_output() {
  local file
  for file in "$@"; do
    [[ -f "$file" ]] || continue
    printf -- '--- %s\n' "$file" >&2
    tail -n 60 "$file" >&2
  done
  printf -- '--- slurmctld.log (end)\n' >&2
  tail -n 20 "$cluster_dir/log/slurmctld.log" >&2 || true
}
# wait_done JOB SECONDS OUTPUT...: waits for every task of JOB to end; fails unless all COMPLETED.
wait_done() {
  local job="$1" seconds="$2" states
  shift 2
  local deadline=$((SECONDS + seconds))
  while :; do
    states="$(scontrol show job -o "$job" 2>/dev/null | tr ' ' '\n' | sed -n 's/^JobState=//p' | sort | uniq -c | xargs || true)"
    if [[ -n "$states" ]] && ! grep -qE "PENDING|RUNNING|REQUEUE|CONFIGURING|COMPLETING|SUSPENDED|RESIZING|SIGNALING|STAGE_OUT" <<<"$states"; then
      break
    fi
    if [[ $SECONDS -ge $deadline ]]; then
      show_job_output "$@"
      scancel "$job" || true
      fail "job $job did not end within $seconds s (states: $states)"
    fi
    sleep 1
  done
  if grep -qvE "^[0-9]+ COMPLETED$" <<<"$(tr -s ' ' '\n' <<<"$states" | paste -d' ' - -)"; then
    show_job_output "$@"
    fail "job $job ended as: $states"
  fi
  note "job $job: $states"
}

# shellcheck disable=SC2016  # expanded by the job's shell
jid="$(sbatch --parsable --output="$work/trivial-%j.out" --wrap 'echo hello from $(hostname -s)')"
wait_done "$jid" 60 "$work/trivial-$jid.out"
grep -q "hello from" "$work/trivial-$jid.out" || fail "the trivial job printed nothing"
note "a trivial sbatch job completed: $(cat "$work/trivial-$jid.out")"

# ----------------------------------------------------------------------------------------------
# The tiny job: 2 conditions x 1 run (seed 5), 6 genomes, 4 generations of at most 15 time units.
cat >"$work/tiny.toml" <<'EOF'
preset = "paper"
[experiment]
name = "slurm-test"
conditions = ["survival", "nm0"]
runs_per_condition = 1
first_seed = 5
[evolution]
population = 6
generations = 4
[novelty]
k = 3
[world]
duration = 15.0
max_cells = 30
EOF
"$benthic" validate "$work/tiny.toml" >/dev/null || fail "the tiny job is invalid: $("$benthic" validate "$work/tiny.toml" 2>&1)"
generations=4

# check_finished DIR RUNS GENERATIONS [CONDITION SEED]: `benthic info DIR --json` says DIR holds
# RUNS runs, all finished after GENERATIONS generations (and, given, of that condition and seed).
check_finished() {
  local dir="$1" runs="$2" gens="$3" condition="${4:-}" seed="${5:-}"
  "$benthic" info "$dir" --json >"$work/info.json" || fail "benthic info $dir --json failed"
  "$python" - "$work/info.json" "$dir" "$runs" "$gens" "$condition" "$seed" <<'EOF' ||
import json, sys
path, dir, runs, gens, condition, seed = sys.argv[1:]
runs, gens = int(runs), int(gens)
with open(path) as f:
    info = json.load(f)
found = info["runs"] if isinstance(info, dict) else info
problems = []
if len(found) != runs:
    problems.append(f"{len(found)} runs, expected {runs}")
for run in found:
    name = run.get("name", run.get("run", "?"))
    status = str(run.get("status", "")).lower()
    done = run.get("generations_done", run.get("generations"))
    if status != "finished":
        problems.append(f"run {name}: status {status!r}")
    if done is not None and int(done) != gens:
        problems.append(f"run {name}: {done} generations done, expected {gens}")
    if condition and str(run.get("condition")) != condition:
        problems.append(f"run {name}: condition {run.get('condition')!r}, expected {condition!r}")
    if seed and str(run.get("seed")) != seed:
        problems.append(f"run {name}: seed {run.get('seed')!r}, expected {seed}")
if problems:
    print(json.dumps(info, indent=2), file=sys.stderr)
    print(f"{dir}: " + "; ".join(problems), file=sys.stderr)
    sys.exit(1)
print(f"    {dir}: {len(found)} run(s) finished, {gens} generations each")
EOF
    fail "$dir: not every run finished as expected (benthic info above)"
}

# compare_runs same-job|same-run DIR_A DIR_B [FILE...]: the stored runs (DIR/runs/*.h5, or the
# named files) hold the same datasets and attributes, byte for byte, timings (*seconds*, *wall*),
# host, rank count and dates aside. same-run: the files were made by different jobs that share
# this run (a job array's task and the whole experiment), so the stored job (`job`) and the run's
# index in its job (`run_index`) are left aside too.
compare_runs() {
  "$python" - "$@" <<'EOF' || fail "the stored runs of $2 and $3 differ (see above)"
import os, re, sys
import h5py, numpy

mode, a_dir, b_dir, names = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
# What may differ between two runs of one job: timings, where, when and on how many ranks it ran.
circumstantial = r"second|wall|elapsed|host|created|date|ranks"
if mode == "same-run":
    circumstantial += r"|^job$|^run_index$"
circumstantial = re.compile(circumstantial, re.IGNORECASE)

def value(v):
    array = numpy.asarray(v)
    if array.dtype.kind == "O":          # variable-length strings: compare the text
        return repr([x.decode() if isinstance(x, bytes) else x for x in array.ravel().tolist()])
    return (str(array.dtype), array.shape, array.tobytes())

def contents(path):
    found = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            for key, v in obj.attrs.items():
                if not circumstantial.search(key):
                    found[f"{name}@{key}"] = value(v)
            if isinstance(obj, h5py.Dataset) and not circumstantial.search(name.rsplit("/", 1)[-1]):
                found[name] = value(obj[()])
        visit("/", f)
        f.visititems(visit)
    return found

if not names:
    names = sorted(os.listdir(os.path.join(a_dir, "runs")))
    other = sorted(os.listdir(os.path.join(b_dir, "runs")))
    if names != other:
        sys.exit(f"run files differ: {names} against {other}")
if not names:
    sys.exit(f"{a_dir}/runs holds no run file")
datasets = 0
for name in names:
    a = contents(os.path.join(a_dir, "runs", name))
    b = contents(os.path.join(b_dir, "runs", name))
    differing = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
    if differing:
        sys.exit(f"{name} differs: " + ", ".join(differing[:20]))
    datasets += sum(1 for k in a if "@" not in k)
print(f"    {', '.join(names)}: identical ({datasets} datasets compared)")
EOF
}

# ----------------------------------------------------------------------------------------------
step "3. (a) cluster/experiment.sbatch: the whole job as one MPI job (2 tasks: master + worker)"
jid="$(sbatch --parsable --ntasks=2 --time=10 --output="$work/a-%j.out" \
  "$repo/cluster/experiment.sbatch" "$work/tiny.toml" "$work/a")"
note "submitted job $jid"
wait_done "$jid" 300 "$work/a-$jid.out"
grep -q "mpirun -np 2" "$work/a-$jid.out" || { show_job_output "$work/a-$jid.out"; fail "(a) did not run under mpirun -np 2"; }
check_finished "$work/a" 2 "$generations"

# ----------------------------------------------------------------------------------------------
step "4. (b) cluster/array.sbatch: a job array, one run per task"
listing="$(bash "$repo/cluster/array.sbatch" --list "$work/tiny.toml")"
count="$(bash "$repo/cluster/array.sbatch" --count "$work/tiny.toml")"
[[ "$count" -eq 2 ]] || fail "array.sbatch --count says $count tasks, expected 2"
[[ "$listing" == $'0 survival 5\n1 nm0 5' ]] || fail "array.sbatch --list gave: $listing"
jid="$(sbatch --parsable --array=0-$((count - 1)) --time=10 --output="$work/b-%A_%a.out" \
  "$repo/cluster/array.sbatch" "$work/tiny.toml" "$work/b")"
note "submitted job array $jid (tasks 0-$((count - 1)))"
wait_done "$jid" 300 "$work"/b-"$jid"_*.out
while read -r task condition seed; do
  check_finished "$work/b/task-$task" 1 "$generations" "$condition" "$seed"
  # The task's one run must be the same run that the whole experiment made in (a).
  file="$(cd "$work/b/task-$task/runs" && ls)"
  [[ "$(wc -w <<<"$file")" -eq 1 ]] || fail "task $task stored $(wc -w <<<"$file") run files: $file"
  [[ -f "$work/a/runs/$file" ]] || fail "task $task stored $file, which (a) did not make: $(ls "$work/a/runs")"
  compare_runs same-run "$work/a" "$work/b/task-$task" "$file"
done <<<"$listing"

# ----------------------------------------------------------------------------------------------
step "5. (c) a job stopped by USR1 checkpoints, requeues, resumes and gives the uninterrupted result"
# Long enough (12 generations, about 4 s of work) for the signal to arrive while it runs.
long=(--set evolution.generations=12)
note "the uninterrupted reference, outside SLURM"
"$repo/cluster/benthic-launch.sh" -n 2 run "$work/tiny.toml" --out "$work/reference" "${long[@]}" \
  >"$work/reference.out" 2>&1 || { tail -n 40 "$work/reference.out" >&2; fail "the reference run failed"; }
check_finished "$work/reference" 2 12
jid="$(sbatch --parsable --ntasks=2 --time=10 --output="$work/c-%j.out" \
  "$repo/cluster/experiment.sbatch" "$work/tiny.toml" "$work/c" "${long[@]}")"
note "submitted job $jid; waiting for its first generation"
deadline=$((SECONDS + 120))
until grep -q "gen *1 " "$work/c-$jid.out" 2>/dev/null; do
  [[ $SECONDS -lt $deadline ]] || { show_job_output "$work/c-$jid.out"; fail "(c) printed no generation 1 within 120 s"; }
  sleep 0.2
done
scancel --signal=USR1 --batch "$jid"
note "sent USR1 to the batch shell of job $jid (scancel --signal=USR1 --batch)"
wait_done "$jid" 300 "$work/c-$jid.out"
restarts="$(job_field "$jid" Restarts)"
out="$work/c-$jid.out"
if grep -q "benthic finished" "$out" && [[ "$restarts" -eq 0 ]]; then
  show_job_output "$out"
  fail "(c) finished before the signal stopped it: nothing was interrupted (make the job longer)"
fi
grep -q "received SIGUSR1" "$out" || { show_job_output "$out"; fail "(c) the batch shell did not trap USR1"; }
grep -q "requeueing job $jid" "$out" || { show_job_output "$out"; fail "(c) the job did not requeue itself"; }
[[ "$restarts" -ge 1 ]] || { show_job_output "$out"; fail "(c) scontrol shows Restarts=$restarts, expected >= 1"; }
grep -q "restart [1-9][0-9]*: resuming" "$out" || { show_job_output "$out"; fail "(c) the restarted job did not run benthic resume"; }
# `benthic resume` names the generation each run continues at: past 0, from a checkpoint.
resumed_at="$(sed -n 's/^benthic resume: run .* continues at generation \([0-9]*\) .*/\1/p' "$out" | sort -n | head -n1 || true)"
[[ -n "$resumed_at" && "$resumed_at" -gt 0 ]] ||
  { show_job_output "$out"; fail "(c) benthic resume did not continue from a checkpoint (expected 'benthic resume: run R continues at generation N' with N > 0)"; }
grep -q "benthic finished (exit 0)" "$out" || { show_job_output "$out"; fail "(c) the resumed job did not finish"; }
note "stopped, checkpointed, requeued ($restarts restart(s)), resumed at generation >= $resumed_at of 12, finished"
check_finished "$work/c" 2 12
compare_runs same-job "$work/reference" "$work/c"

# ----------------------------------------------------------------------------------------------
step "6. a plain scancel ends a job for good: its batch shell does not requeue it"
jid="$(sbatch --parsable --ntasks=2 --time=10 --output="$work/e-%j.out" \
  "$repo/cluster/experiment.sbatch" "$work/tiny.toml" "$work/e" --set evolution.generations=40)"
deadline=$((SECONDS + 120))
until grep -q "gen *1 " "$work/e-$jid.out" 2>/dev/null; do
  [[ $SECONDS -lt $deadline ]] || { show_job_output "$work/e-$jid.out"; fail "(6) printed no generation 1 within 120 s"; }
  sleep 0.2
done
scancel "$jid"
note "scancel $jid"
deadline=$((SECONDS + 60))
until [[ "$(job_field "$jid" JobState)" == CANCELLED ]]; do
  [[ $SECONDS -lt $deadline ]] || { show_job_output "$work/e-$jid.out"; fail "(6) job $jid is $(job_field "$jid" JobState) 60 s after scancel, not CANCELLED"; }
  sleep 1
done
sleep 3   # a wrongly requeued job would be PENDING again by now
[[ "$(job_field "$jid" JobState)" == CANCELLED && "$(job_field "$jid" Restarts)" -eq 0 ]] ||
  { show_job_output "$work/e-$jid.out"; fail "(6) job $jid came back after scancel: $(job_field "$jid" JobState), Restarts=$(job_field "$jid" Restarts)"; }
grep -q "not requeued" "$work/e-$jid.out" || { show_job_output "$work/e-$jid.out"; fail "(6) the batch shell did not say it leaves the cancelled job alone"; }
note "job $jid: CANCELLED, not requeued"

# ----------------------------------------------------------------------------------------------
# 7, optional (BENTHIC_TEST_TIME_LIMIT=1, about 2 minutes more): the real time-limit path. A 1-minute
# limit with --signal=B:USR1@45: SLURM itself signals the batch shell (with a delay of up to tens
# of seconds), the job requeues itself each time, and the runs still finish.
if [[ "${BENTHIC_TEST_TIME_LIMIT:-0}" == 1 ]]; then
  step "7. (optional) a job under a time limit: --time=1 --signal=B:USR1@45, requeued until it finishes"
  jid="$(sbatch --parsable --time=1 --signal=B:USR1@45 --ntasks=2 --output="$work/d-%j.out" \
    "$repo/cluster/experiment.sbatch" "$work/tiny.toml" "$work/d" --set evolution.generations=60)"
  note "submitted job $jid"
  wait_done "$jid" 600 "$work/d-$jid.out"
  restarts="$(job_field "$jid" Restarts)"
  [[ "$restarts" -ge 1 ]] || { show_job_output "$work/d-$jid.out"; fail "(7) the time limit never stopped the job (Restarts=$restarts)"; }
  note "requeued $restarts time(s) before the time limit"
  check_finished "$work/d" 2 60
fi

# ----------------------------------------------------------------------------------------------
step "8. stopping the local cluster"
pids="$(cat "$cluster_dir"/munged.pid "$cluster_dir"/slurmctld.pid "$cluster_dir"/slurmd.pid)"
cluster_up=0
"$repo/cluster/slurm-local.sh" stop "$cluster_dir"
for pid in $pids; do
  ! kill -0 "$pid" 2>/dev/null || fail "daemon pid $pid still runs after slurm-local.sh stop"
done
[[ ! -e "$cluster_dir" ]] || fail "slurm-local.sh stop left $cluster_dir"
note "daemons gone, $cluster_dir wiped"

printf '\nPASS: cluster/ scripts against a real SLURM (%d s)\n' $((SECONDS - started))
