#!/usr/bin/env bash
# One SLURM job that runs a whole benthic experiment under MPI (rank 0 the master, the other ranks
# evaluating), and that survives time limits and preemption by checkpointing and requeueing itself:
#
#   sbatch --ntasks=17 --time=24:00:00 cluster/experiment.sbatch jobs/paper.toml results/paper
#   sbatch cluster/experiment.sbatch JOB.toml DIR [--set SECTION.KEY=VALUE ...]
#
# - First start: `benthic run JOB.toml --out DIR [--set ...]`.
# - A restart (SLURM_RESTART_COUNT > 0, or DIR/experiment.h5 already there, e.g. a resubmission):
#   `benthic resume DIR`, which continues from the last checkpoints (the job and its --set values
#   are stored in DIR; the --set arguments are not used again). A restart that finds no
#   DIR/experiment.h5 (the first start was stopped before it made one) runs `run` again.
# - SIGUSR1 or SIGTERM to the batch shell (SLURM sends USR1 120 s before the time limit, see
#   --signal below; `scancel --signal=USR1 --batch JOBID` sends it by hand) is forwarded to benthic
#   as SIGUSR1: the master checkpoints every run and exits non-zero. The job then requeues itself
#   (`scontrol requeue`) and, once restarted, resumes. Not after a plain `scancel JOBID` (its TERM
#   comes with the job already ending: the cancel is final), and not after any other failure.
#
# The ranks are the job's tasks (--ntasks, default 2 here); BENTHIC_RANKS overrides that, e.g.
# BENTHIC_RANKS=3 on 2 tasks (the launcher adds --oversubscribe). The program is found by
# cluster/benthic-launch.sh (BENTHIC=/path/to/benthic to choose another); BENTHIC_LAUNCH chooses
# the launcher itself. sbatch passes the submitting shell's environment to the job.
#SBATCH --job-name=benthic
#SBATCH --ntasks=2
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --signal=B:USR1@120
#SBATCH --output=benthic-%j.out
set -euo pipefail

say() { printf 'experiment.sbatch [%s]: %s\n' "$(date '+%F %T')" "$*"; }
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

[[ $# -ge 2 ]] || die "usage: sbatch [OPTIONS] experiment.sbatch JOB.toml DIR [--set SECTION.KEY=VALUE ...]"
job="$1"
dir="$2"
shift 2
overrides=("$@")
[[ -n "${SLURM_JOB_ID:-}" ]] || die "not inside a SLURM job (submit it with sbatch)"

# --- the launcher: $BENTHIC_LAUNCH, else next to this script's original copy (SLURM runs a copy
# from its spool directory; `scontrol show job` names the original), else under the submit
# directory, else on PATH ---
find_launcher() {
  local script
  if [[ -n "${BENTHIC_LAUNCH:-}" ]]; then echo "$BENTHIC_LAUNCH"; return; fi
  script="$(scontrol show job "$SLURM_JOB_ID" 2>/dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p' | head -n1 || true)"
  if [[ -n "$script" && -x "$(dirname "$script")/benthic-launch.sh" ]]; then
    echo "$(dirname "$script")/benthic-launch.sh"; return
  fi
  if [[ -x "${SLURM_SUBMIT_DIR:-.}/cluster/benthic-launch.sh" ]]; then
    echo "${SLURM_SUBMIT_DIR:-.}/cluster/benthic-launch.sh"; return
  fi
  command -v benthic-launch.sh || die "cluster/benthic-launch.sh not found: set BENTHIC_LAUNCH"
}
launcher="$(find_launcher)" || exit 1
ranks="${BENTHIC_RANKS:-${SLURM_NTASKS:-}}"
rank_args=()
[[ -z "$ranks" ]] || rank_args=(-n "$ranks")

# --- first start or restart ---
restarts="${SLURM_RESTART_COUNT:-0}"
# A restart whose first start never got as far as creating DIR/experiment.h5 (stopped or requeued
# at once) has nothing to resume: it starts the run again.
if [[ "$restarts" -gt 0 && ! -e "$dir/experiment.h5" ]]; then
  say "restart $restarts, but $dir holds no experiment.h5 yet: starting it from the beginning"
  restarts=0
fi
if [[ "$restarts" -gt 0 || -e "$dir/experiment.h5" ]]; then
  say "job $SLURM_JOB_ID on $(hostname -s), restart $restarts: resuming $dir (it holds experiment.h5)"
  args=(resume "$dir")
else
  say "job $SLURM_JOB_ID on $(hostname -s): running $job into $dir"
  mkdir -p "$(dirname "$dir")"
  args=(run "$job" --out "$dir" "${overrides[@]}")
fi

# The work runs in the background: bash runs a trap only between commands or while it `wait`s,
# never while a foreground child runs. `wait` returns early when a trap ran, so loop until the
# process is gone; a last `wait` then gives its exit status (bash keeps it).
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
    say "benthic stopped (exit $rc) after SIG$stop_signal: requeueing job $SLURM_JOB_ID"
    scontrol requeue "$SLURM_JOB_ID" || die "scontrol requeue $SLURM_JOB_ID failed"
    exit 0
  fi
  say "benthic stopped (exit $rc) after SIG$stop_signal; the job is ending (JobState=$job_state, Reason=$reason: cancelled), so it is not requeued: its checkpoints stay, submit it again to resume"
  exit "$rc"
fi
die "benthic failed (exit $rc); not requeued"
