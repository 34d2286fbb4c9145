#!/usr/bin/env bash
# A SLURM job array with one benthic run per task: task i runs the job's i-th run (conditions in
# the job's order, each with runs_per_condition seeds from first_seed; i = condition index ×
# runs_per_condition + seed offset, the order of `benthic run`) into DIR/task-<i>.
#
#   n=$(bash cluster/array.sbatch --count JOB.toml [--set ...])       # how many tasks
#   bash cluster/array.sbatch --list JOB.toml [--set ...]             # task, condition, seed
#   sbatch --array=0-$((n - 1)) cluster/array.sbatch JOB.toml DIR [--set SECTION.KEY=VALUE ...]
#   sbatch --array=0-39%8 ...                                          # at most 8 tasks at a time
#
# Each task runs `benthic run JOB.toml --out DIR/task-<i> [--set ...] --set
# experiment.conditions=[C] --set experiment.first_seed=S --set experiment.runs_per_condition=1`
# (so a task's run is the same run the whole experiment would make), on the task's --ntasks ranks
# (1 by default: a serial evaluation; BENTHIC_RANKS overrides). Like experiment.sbatch, a task
# resumes DIR/task-<i> when restarted, and SIGUSR1/SIGTERM (`--signal=B:USR1@120` before the time
# limit, or `scancel --signal=USR1 --batch JOBID_TASK`) makes it checkpoint and requeue itself
# (a plain `scancel` is final).
# The program is found by cluster/benthic-launch.sh (BENTHIC=/path/to/benthic to choose another;
# BENTHIC_LAUNCH chooses the launcher); the job file is read with `benthic job --json` and
# /usr/bin/python3 (PYTHON overrides).
#SBATCH --job-name=benthic-array
#SBATCH --ntasks=1
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@120
#SBATCH --output=benthic-%A_%a.out
set -euo pipefail

say() { printf 'array.sbatch [%s]: %s\n' "$(date '+%F %T')" "$*"; }
die() { say "error: $*" >&2; exit 1; }

# --- signals, trapped from the start (an untrapped USR1 would kill this shell): forwarded to
# benthic as SIGUSR1, which mpirun passes on to every rank (a TERM would make mpirun kill the
# ranks a few seconds later, possibly in the middle of a checkpoint) ---
pid=""
stop_signal=""
# shellcheck disable=SC2317  # called by the traps below
forward() {
  stop_signal="$1"
  say "received SIG$1: asking benthic to checkpoint and stop"
  if [[ -n "$pid" ]]; then kill -USR1 "$pid" 2>/dev/null || true; fi
}
trap 'forward USR1' USR1
trap 'forward TERM' TERM

usage() {
  echo "usage: sbatch --array=0-(N-1) array.sbatch JOB.toml DIR [--set SECTION.KEY=VALUE ...]" >&2
  echo "       bash array.sbatch --count|--list JOB.toml [--set SECTION.KEY=VALUE ...]" >&2
  exit 2
}

# --- the launcher: $BENTHIC_LAUNCH, else next to this script (outside SLURM), or next to its
# original copy (SLURM runs a copy from its spool directory; `scontrol show job` names the
# original), else under the submit directory, else on PATH ---
find_launcher() {
  local script=""
  if [[ -n "${BENTHIC_LAUNCH:-}" ]]; then echo "$BENTHIC_LAUNCH"; return; fi
  if [[ -n "${SLURM_JOB_ID:-}" ]]; then
    script="$(scontrol show job "$SLURM_JOB_ID" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n1 || true)"
  else
    script="${BASH_SOURCE[0]}"
  fi
  if [[ -n "$script" && -x "$(dirname "$script")/benthic-launch.sh" ]]; then
    echo "$(dirname "$script")/benthic-launch.sh"; return
  fi
  if [[ -x "${SLURM_SUBMIT_DIR:-.}/cluster/benthic-launch.sh" ]]; then
    echo "${SLURM_SUBMIT_DIR:-.}/cluster/benthic-launch.sh"; return
  fi
  command -v benthic-launch.sh || die "cluster/benthic-launch.sh not found: set BENTHIC_LAUNCH"
}

# Prints one line per run of the job: "TASK CONDITION SEED", in `benthic run`'s order.
list_runs() {
  local job="$1" benthic python json
  shift
  benthic="$("$launcher" --which)"
  python="${PYTHON:-/usr/bin/python3}"
  [[ -x "$python" ]] || python="$(command -v python3)" || die "python3 not found"
  json="$("$benthic" job "$job" --json "$@")" || die "$benthic job $job failed (see above)"
  "$python" -c '
import json, sys
experiment = json.load(sys.stdin)["job"]["experiment"]
task = 0
for condition in experiment["conditions"]:
    for r in range(experiment["runs_per_condition"]):
        print(task, condition, experiment["first_seed"] + r)
        task += 1
' <<<"$json"
}

[[ $# -ge 1 ]] || usage
launcher="$(find_launcher)" || exit 1

# --- outside SLURM: the listing options ---
case "$1" in
  --count) shift; [[ $# -ge 1 ]] || usage; runs="$(list_runs "$@")"; wc -l <<<"$runs"; exit 0 ;;
  --list)  shift; [[ $# -ge 1 ]] || usage; runs="$(list_runs "$@")"; echo "$runs"; exit 0 ;;
  -h|--help) usage ;;
esac

[[ $# -ge 2 ]] || usage
job="$1"
dir="$2"
shift 2
overrides=("$@")
[[ -n "${SLURM_JOB_ID:-}" ]] || die "not inside a SLURM job (submit it with sbatch --array=...)"
task="${SLURM_ARRAY_TASK_ID:-}"
[[ -n "$task" ]] || die "not a job array task: submit with sbatch --array=0-(N-1) (N from --count)"
task_dir="$dir/task-$task"
ranks="${BENTHIC_RANKS:-${SLURM_NTASKS:-}}"
rank_args=()
[[ -z "$ranks" ]] || rank_args=(-n "$ranks")
job_id="${SLURM_ARRAY_JOB_ID:-$SLURM_JOB_ID}_$task"

# --- first start or restart ---
restarts="${SLURM_RESTART_COUNT:-0}"
# A restart whose first start never got as far as creating DIR/experiment.h5 (stopped or requeued
# at once) has nothing to resume: it starts the run again.
if [[ "$restarts" -gt 0 && ! -e "$task_dir/experiment.h5" ]]; then
  say "restart $restarts, but $task_dir holds no experiment.h5 yet: starting it from the beginning"
  restarts=0
fi
if [[ "$restarts" -gt 0 || -e "$task_dir/experiment.h5" ]]; then
  say "task $job_id (job $SLURM_JOB_ID) on $(hostname -s), restart $restarts: resuming $task_dir (it holds experiment.h5)"
  args=(resume "$task_dir")
else
  # The task's run: its line of the listing.
  runs="$(list_runs "$job" "${overrides[@]}")" || die "cannot read the runs of $job"
  line="$(awk -v t="$task" '$1 == t' <<<"$runs")"
  [[ -n "$line" ]] || die "task $task is out of range: $job has $(wc -l <<<"$runs") runs (tasks 0..$(( $(wc -l <<<"$runs") - 1 )))"
  read -r _ condition seed <<<"$line"
  say "task $job_id (job $SLURM_JOB_ID) on $(hostname -s): run $condition-$seed of $job into $task_dir"
  mkdir -p "$dir"
  args=(run "$job" --out "$task_dir" "${overrides[@]}"
        --set "experiment.conditions=[\"$condition\"]" --set "experiment.first_seed=$seed"
        --set experiment.runs_per_condition=1)
fi

# The work runs in the background: bash runs a trap only between commands or while it `wait`s.
# `wait` returns early when a trap ran, so loop until the process is gone; a last `wait` then
# gives its exit status (bash keeps it).
"$launcher" "${rank_args[@]}" "${args[@]}" &
pid=$!
# A signal that came before the launch (pid still empty) is passed on now.
if [[ -n "$stop_signal" ]]; then kill -USR1 "$pid" 2>/dev/null || true; fi
while kill -0 "$pid" 2>/dev/null; do wait "$pid" || true; done
rc=0
wait "$pid" || rc=$?

if [[ "$rc" -eq 0 ]]; then
  say "benthic finished (exit 0)"
  exit 0
fi
if [[ -n "$stop_signal" ]]; then
  # Stopped by the signal before the end: every run is checkpointed. Requeue, unless the signal
  # was SLURM ending the job for good: `scancel JOBID` sends TERM with the job already
  # COMPLETING (Reason=None), and a requeue would undo the cancel. A job still RUNNING (a USR1
  # warning, `scancel --signal=... --batch`) or ending at its time limit (Reason=TimeLimit) is
  # requeued.
  state="$(scontrol show job -o "$SLURM_JOB_ID" 2>/dev/null || true)"
  job_state="$(sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' <<<"$state")"
  reason="$(sed -n 's/.* Reason=\([^ ]*\).*/\1/p' <<<"$state")"
  trap '' USR1 TERM
  if [[ "$job_state" == RUNNING || "$reason" == TimeLimit ]]; then
    say "benthic stopped (exit $rc) after SIG$stop_signal: requeueing task $job_id"
    scontrol requeue "$SLURM_JOB_ID" || die "scontrol requeue $SLURM_JOB_ID failed"
    exit 0
  fi
  say "benthic stopped (exit $rc) after SIG$stop_signal; the job is ending (JobState=$job_state, Reason=$reason: cancelled), so it is not requeued: its checkpoints stay, submit it again to resume"
  exit "$rc"
fi
die "benthic failed (exit $rc); not requeued"
