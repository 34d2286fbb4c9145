#!/usr/bin/env bash
# A single-node SLURM cluster on this machine, for trying and testing the batch scripts in
# cluster/ without a real cluster. Everything lives in one directory (config, state, spool, logs,
# pid files, a private munge socket), so it disturbs nothing already installed or running.
#
#   eval "$(cluster/slurm-local.sh start)"     # starts munged, slurmctld, slurmd; waits for idle;
#                                              # prints `export SLURM_CONF=DIR/slurm.conf`
#   sbatch --wrap hostname; squeue; sinfo      # any client command, through SLURM_CONF
#   cluster/slurm-local.sh status              # the daemons' pids and the node's state
#   cluster/slurm-local.sh stop                # kills the daemons by their pid files, wipes DIR
#
# `start [DIR]` uses DIR (created if missing) or a fresh `mktemp -d`; `stop [DIR]` and `status
# [DIR]` take DIR or, without it, the directory of $SLURM_CONF. Only stdout carries the export
# line; progress goes to stderr. Needs Debian's slurmctld, slurmd, slurm-client and munge
# (apt-get install --no-install-recommends slurmctld slurmd slurm-client munge) and root: slurmd
# must be able to start jobs as any user.
#
# Environment: SLURM_LOCAL_CPUS (default: nproc) CPUs of the node; SLURM_LOCAL_PORT (default: the
# first free of 6817, 6827, ...) slurmctld's port, slurmd using the next one.
set -euo pipefail

readonly marker=".benthic-slurm-local"   # marks a directory this script made (stop wipes only those)

say() { printf 'slurm-local: %s\n' "$*" >&2; }
die() { say "error: $*"; exit 1; }

# True when something listens on 127.0.0.1:$1 (bash's /dev/tcp, no extra tool needed).
port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

# The directory of the cluster that `stop`/`status` act on: the argument, else $SLURM_CONF's.
cluster_dir() {
  local dir="${1:-}"
  if [[ -z "$dir" ]]; then
    [[ -n "${SLURM_CONF:-}" ]] || die "no directory given and SLURM_CONF is not set"
    dir="$(dirname "$SLURM_CONF")"
  fi
  [[ -f "$dir/$marker" ]] || die "$dir is not a cluster made by slurm-local.sh (no $marker)"
  printf '%s\n' "$dir"
}

# Sends TERM to the process whose pid is in file $1, waits up to 10 s, then KILLs it.
stop_pidfile() {
  local file="$1" name="$2" pid
  [[ -s "$file" ]] || return 0
  pid="$(tr -dc '0-9' <"$file")"
  [[ -n "$pid" ]] || return 0
  if kill -0 "$pid" 2>/dev/null; then
    say "stopping $name (pid $pid)"
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    if kill -0 "$pid" 2>/dev/null; then
      say "$name did not stop in 10 s: killing it"
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$file"
}

# Waits up to $2 seconds (default 20) for file $1 to exist and be non-empty.
wait_for_file() {
  local file="$1" seconds="${2:-20}"
  for _ in $(seq 1 $((seconds * 10))); do [[ -s "$file" ]] && return 0; sleep 0.1; done
  return 1
}

# After a failed start: shows the end of each log (they are about to be wiped), stops the daemons.
start_failed() {
  local dir="$1" log
  say "start failed: the logs' last lines, then stopping what was started"
  for log in "$dir"/munge/munged.log "$dir"/log/*.log; do
    [[ -f "$log" ]] || continue
    echo "--- $log" >&2
    tail -n 15 "$log" >&2
  done
  stop "$dir" >/dev/null 2>&1 || true
}

start() {
  local dir="${1:-}"
  [[ "$(id -u)" -eq 0 ]] || die "must run as root (slurmd starts jobs as their users)"
  for tool in munged slurmctld slurmd sinfo scontrol; do
    command -v "$tool" >/dev/null || die "$tool is missing: apt-get install --no-install-recommends slurmctld slurmd slurm-client munge"
  done
  if [[ -z "$dir" ]]; then
    dir="$(mktemp -d "${TMPDIR:-/tmp}/benthic-slurm.XXXXXX")"
  else
    mkdir -p "$dir"
  fi
  dir="$(cd "$dir" && pwd)"
  if [[ -f "$dir/$marker" ]] && [[ -s "$dir/slurmctld.pid" ]] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    die "a cluster is already running in $dir (stop it first)"
  fi
  touch "$dir/$marker"
  # A start that fails half-way stops what it started and wipes the directory.
  starting_dir="$dir"
  trap 'start_failed "$starting_dir"' EXIT
  # munged runs as the munge user and must reach its socket: the directory has to be traversable.
  chmod 0755 "$dir"

  local host cpus port
  host="$(hostname -s)"
  cpus="${SLURM_LOCAL_CPUS:-$(nproc)}"
  port="${SLURM_LOCAL_PORT:-}"
  if [[ -z "$port" ]]; then
    for candidate in 6817 6827 6837 6847 6857 6867 6877 6887; do
      if ! port_in_use "$candidate" && ! port_in_use $((candidate + 1)); then port="$candidate"; break; fi
    done
    [[ -n "$port" ]] || die "no free port pair found among 6817..6888: set SLURM_LOCAL_PORT"
  fi

  # --- munge: a private daemon on a private socket, with the system key (or a new one) ---
  mkdir -p "$dir/munge"
  local key=/etc/munge/munge.key
  if [[ ! -r "$key" ]]; then
    key="$dir/munge/munge.key"
    mungekey -c -k "$key" >/dev/null 2>&1 || dd if=/dev/urandom of="$key" bs=1024 count=1 2>/dev/null
    chmod 0400 "$key"
  fi
  # munged runs as the munge user when that user can reach DIR (a parent directory of mode 0700,
  # e.g. another mktemp -d, forbids it), else as root with --force.
  local munge_user=root
  if id munge >/dev/null 2>&1 && runuser -u munge -- test -x "$dir" 2>/dev/null; then
    munge_user=munge
  fi
  chown -R "$munge_user:" "$dir/munge"
  # The socket's directory must be reachable by slurm's client commands run by any user.
  chmod 0755 "$dir/munge"
  if [[ "$key" == "$dir/munge/munge.key" ]]; then chown "$munge_user:" "$key"; fi
  say "starting munged (socket $dir/munge/munge.socket)"
  local munged_args=(--socket="$dir/munge/munge.socket" --key-file="$key"
                     --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log"
                     --seed-file="$dir/munge/munged.seed")
  if [[ "$munge_user" == root ]]; then
    munged --force "${munged_args[@]}"
  else
    runuser -u munge -- munged "${munged_args[@]}"
  fi
  wait_for_file "$dir/munge/munged.pid" 10 || die "munged did not start: see $dir/munge/munged.log"
  cp "$dir/munge/munged.pid" "$dir/munged.pid"

  # --- slurm.conf: the settings known to work on one node without systemd ---
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  cat >"$dir/slurm.conf" <<EOF
# Written by cluster/slurm-local.sh: a single-node cluster in $dir.
ClusterName=benthic-local
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
# A private munge socket; short credential lifetime, else a requeued job waits 120 s to restart.
AuthInfo=socket=$dir/munge/munge.socket,cred_expire=5
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd-%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=pmix
MailProg=/bin/true
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,bf_interval=1
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# Requeue and restart quickly; keep finished jobs visible to scontrol for 5 minutes.
MinJobAge=300
KillWait=30
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
  export SLURM_CONF="$dir/slurm.conf"

  say "starting slurmctld (port $port)"
  slurmctld -f "$SLURM_CONF" -i
  wait_for_file "$dir/slurmctld.pid" 20 || die "slurmctld did not start: see $dir/log/slurmctld.log"
  say "starting slurmd (node $host, $cpus CPUs)"
  slurmd -f "$SLURM_CONF" -N "$host"
  wait_for_file "$dir/slurmd.pid" 20 || die "slurmd did not start: see $dir/log/slurmd.log"

  # Wait for the node to be idle (about a second; allow a minute on a busy machine).
  local state=""
  for _ in $(seq 1 600); do
    state="$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n1 || true)"
    [[ "$state" == idle ]] && break
    sleep 0.1
  done
  [[ "$state" == idle ]] || die "node $host is '${state:-unknown}', not idle after 60 s: see $dir/log/"
  trap - EXIT
  say "cluster up in $dir: node $host idle"
  printf 'export SLURM_CONF=%q\n' "$SLURM_CONF"
}

stop() {
  local dir
  dir="$(cluster_dir "${1:-}")"
  # Cancel what is left so slurmd does not leave job processes behind.
  if [[ -s "$dir/slurmctld.pid" ]] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    SLURM_CONF="$dir/slurm.conf" scancel --full --user="$(id -un)" >/dev/null 2>&1 || true
    # ...and give their processes up to 20 s to end before slurmd goes.
    for _ in $(seq 1 200); do
      [[ -n "$(SLURM_CONF="$dir/slurm.conf" squeue -h -o %i 2>/dev/null || true)" ]] || break
      sleep 0.1
    done
  fi
  stop_pidfile "$dir/slurmd.pid" slurmd
  stop_pidfile "$dir/slurmctld.pid" slurmctld
  stop_pidfile "$dir/munged.pid" munged
  # Wipe state, spool and logs: the next start is a clean one.
  rm -rf -- "$dir"
  say "stopped; removed $dir"
}

status() {
  local dir
  dir="$(cluster_dir "${1:-}")"
  for daemon in munged slurmctld slurmd; do
    local pid=""
    [[ -s "$dir/$daemon.pid" ]] && pid="$(cat "$dir/$daemon.pid")"
    if [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null; then
      echo "$daemon: running (pid $pid)"
    else
      echo "$daemon: not running"
    fi
  done
  SLURM_CONF="$dir/slurm.conf" sinfo 2>/dev/null || echo "sinfo: no answer from slurmctld"
}

case "${1:-}" in
  start)  shift; start "$@" ;;
  stop)   shift; stop "$@" ;;
  status) shift; status "$@" ;;
  *) echo "usage: $0 start [DIR] | stop [DIR] | status [DIR]" >&2; exit 2 ;;
esac
