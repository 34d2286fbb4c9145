#!/usr/bin/env bash
# Runs benthic under Open MPI's mpirun, adding the flags a plain `mpirun -np N benthic ...` would
# need here, and only those:
#   - as root, OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 (mpirun refuses root
#     otherwise);
#   - --oversubscribe when the ranks exceed the slots: the cores of this machine, the slots of the
#     hostfile, or inside a SLURM job the tasks it was given (rank 0, the master, mostly waits, so
#     `-np cores+1` is a sensible choice that needs it);
#   - --hostfile FILE when one is given.
# It prints the command it runs (on stderr, so that stdout stays benthic's), then replaces itself
# with mpirun: a signal sent to this process's pid reaches mpirun, which forwards SIGUSR1 to every
# rank (SIGTERM makes mpirun kill the ranks after a few seconds; prefer SIGUSR1 to stop a job).
#
#   cluster/benthic-launch.sh [OPTIONS] [--] SUBCOMMAND [ARGS...]
#   cluster/benthic-launch.sh -n 3 run jobs/quickstart.toml --out results/quickstart
#   cluster/benthic-launch.sh --hostfile hosts.txt -n 17 run jobs/paper.toml --out results/paper
#   cluster/benthic-launch.sh -n 3 resume results/quickstart
#
# Options (before the subcommand):
#   -n, --np N        number of ranks (default: $SLURM_NTASKS in a SLURM job, else the slots of the
#                     hostfile, else the number of cores)
#   --hostfile FILE   Open MPI hostfile: one host a line, optionally `slots=N` (a line without
#                     slots counts as one slot here)
#   --benthic PATH    the program (default: $BENTHIC, else build/release/jobs/benthic of this
#                     repository, else `benthic` on PATH)
#   --mpirun PATH     the MPI launcher (default: $MPIRUN, else mpirun)
#   --mpi-arg ARG     one more argument for mpirun (repeatable), e.g. --mpi-arg --bind-to --mpi-arg none
#   --dry-run         print the command and exit 0 without running it
#   --which           print the path of the benthic program it would run, and exit
#   -h, --help        this text
set -euo pipefail

say() { printf 'benthic-launch: %s\n' "$*" >&2; }
die() { say "error: $*"; exit 2; }
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' ; }

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ranks=""
hostfile=""
benthic="${BENTHIC:-}"
mpirun="${MPIRUN:-mpirun}"
mpi_args=()
dry_run=0
which_only=0

# --- options up to the subcommand ---
while [[ $# -gt 0 ]]; do
  case "$1" in
    -n|--np)      [[ $# -ge 2 ]] || die "$1 needs a value"; ranks="$2"; shift 2 ;;
    -n=*|--np=*)  ranks="${1#*=}"; shift ;;
    --hostfile)   [[ $# -ge 2 ]] || die "$1 needs a value"; hostfile="$2"; shift 2 ;;
    --hostfile=*) hostfile="${1#*=}"; shift ;;
    --benthic)    [[ $# -ge 2 ]] || die "$1 needs a value"; benthic="$2"; shift 2 ;;
    --benthic=*)  benthic="${1#*=}"; shift ;;
    --mpirun)     [[ $# -ge 2 ]] || die "$1 needs a value"; mpirun="$2"; shift 2 ;;
    --mpirun=*)   mpirun="${1#*=}"; shift ;;
    --mpi-arg)    [[ $# -ge 2 ]] || die "$1 needs a value"; mpi_args+=("$2"); shift 2 ;;
    --mpi-arg=*)  mpi_args+=("${1#*=}"); shift ;;
    --dry-run)    dry_run=1; shift ;;
    --which)      which_only=1; shift ;;
    -h|--help)    usage; exit 0 ;;
    --)           shift; break ;;
    -*)           die "unknown option $1 (the launcher's options come before benthic's subcommand)" ;;
    *)            break ;;
  esac
done
[[ $# -gt 0 || "$which_only" -eq 1 ]] || die "no benthic subcommand given (e.g. run JOB.toml --out DIR); see --help"

# --- the program ---
if [[ -z "$benthic" ]]; then
  if [[ -x "$here/../build/release/jobs/benthic" ]]; then
    benthic="$(cd "$here/../build/release/jobs" && pwd)/benthic"
  elif command -v benthic >/dev/null; then
    benthic="$(command -v benthic)"
  else
    die "benthic not found: build it (cmake --preset release) or set BENTHIC / --benthic"
  fi
fi
[[ -x "$benthic" ]] || die "$benthic is not an executable"
if [[ "$which_only" -eq 1 ]]; then printf '%s\n' "$benthic"; exit 0; fi
command -v "$mpirun" >/dev/null || die "$mpirun not found (apt-get install openmpi-bin)"

# --- the slots available: hostfile, SLURM allocation, or this machine's cores ---
# SLURM_TASKS_PER_NODE reads like "2(x3),1": 2 tasks on each of 3 nodes, then 1.
slurm_slots() {
  local total=0 item count times
  IFS=',' read -r -a items <<<"$1"
  for item in "${items[@]}"; do
    count="${item%%(*}"
    times=1
    if [[ "$item" == *"(x"* ]]; then times="${item#*(x}"; times="${times%)}"; fi
    total=$((total + count * times))
  done
  echo "$total"
}
# Sum of a hostfile's slots: `host slots=N` counts N, a bare `host` counts 1; comments skipped.
hostfile_slots() {
  local total=0 line slots
  while IFS= read -r line || [[ -n "$line" ]]; do
    line="${line%%#*}"
    [[ "$line" =~ [^[:space:]] ]] || continue
    slots=1
    if [[ "$line" =~ slots[[:space:]]*=[[:space:]]*([0-9]+) ]]; then slots="${BASH_REMATCH[1]}"; fi
    total=$((total + slots))
  done <"$1"
  echo "$total"
}

if [[ -n "$hostfile" ]]; then
  [[ -r "$hostfile" ]] || die "hostfile $hostfile is not readable"
  slots="$(hostfile_slots "$hostfile")"
  where="the hostfile's slots"
elif [[ -n "${SLURM_JOB_ID:-}" && -n "${SLURM_TASKS_PER_NODE:-}" ]]; then
  slots="$(slurm_slots "$SLURM_TASKS_PER_NODE")"
  where="the SLURM job's tasks"
else
  slots="$(nproc)"
  where="the cores"
fi
if [[ -z "$ranks" ]]; then
  if [[ -n "${SLURM_JOB_ID:-}" && -n "${SLURM_NTASKS:-}" ]]; then ranks="$SLURM_NTASKS"; else ranks="$slots"; fi
fi
[[ "$ranks" =~ ^[1-9][0-9]*$ ]] || die "the number of ranks must be a positive integer, not '$ranks'"

# --- the command ---
env_vars=()
if [[ "$(id -u)" -eq 0 ]]; then
  env_vars+=(OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
fi
cmd=("$mpirun" -np "$ranks")
if [[ "$ranks" -gt "$slots" ]]; then cmd+=(--oversubscribe); fi
if [[ -n "$hostfile" ]]; then cmd+=(--hostfile "$hostfile"); fi
cmd+=("${mpi_args[@]}" "$benthic" "$@")

printed="$(printf '%q ' "${env_vars[@]}" "${cmd[@]}")"
say "$ranks rank(s) on $slots slot(s) ($where): ${printed% }"
[[ "$dry_run" -eq 0 ]] || exit 0
if [[ ${#env_vars[@]} -gt 0 ]]; then export "${env_vars[@]}"; fi
exec "${cmd[@]}"
