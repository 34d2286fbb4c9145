#!/usr/bin/env bash
# `make run`: the small default experiment (jobs/quickstart.toml) on this machine's cores.
#
#   tools/quickstart.sh [BENTHIC [OUT]]      (defaults: build/release/jobs/benthic, results/quickstart)
#
# Under mpirun when it is installed: rank 0 is the master, which mostly sleeps, plus one worker
# per core, so cores + 1 ranks (cluster/benthic-launch.sh adds --oversubscribe and Open MPI's root
# flags only when they are needed). Without mpirun, every evaluation runs in one process; the
# results are the same either way (docs/mpi-farm.md). A directory that already holds the
# experiment is resumed. Ends by saying where the results are and how to look at them.
#
#   BENTHIC_RANKS=N   run with N ranks instead of cores + 1 (1: without mpirun)
#   BENTHIC_MPI=0     run without mpirun
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
benthic=${1:-build/release/jobs/benthic}
out=${2:-results/quickstart}
say() { printf 'quickstart: %s\n' "$*"; }

if [ -e "$out/experiment.h5" ]; then
  say "$out already holds an experiment; resuming it (delete $out to start afresh)."
  command=(resume "$out")
else
  command=(run jobs/quickstart.toml --out "$out")
fi

ranks=${BENTHIC_RANKS:-$(($(nproc) + 1))}
[[ "$ranks" =~ ^[1-9][0-9]*$ ]] || { say "error: BENTHIC_RANKS must be a positive integer, not '$ranks'"; exit 2; }
start=$(date +%s)
if [ "${BENTHIC_MPI:-1}" != 0 ] && [ "$ranks" -gt 1 ] && command -v mpirun >/dev/null 2>&1; then
  say "$ranks MPI ranks: the master and $((ranks - 1)) worker(s) (BENTHIC_RANKS=N to change)"
  "$here/../cluster/benthic-launch.sh" --benthic "$benthic" -n "$ranks" -- "${command[@]}"
else
  if [ "${BENTHIC_MPI:-1}" != 0 ] && [ "$ranks" -gt 1 ]; then
    say "mpirun not found (Debian: apt-get install openmpi-bin): every evaluation in this one process"
  fi
  say "$benthic ${command[*]}"
  "$benthic" "${command[@]}"
fi

echo
say "done in $(($(date +%s) - start)) s; results are in $out"
echo "  summary:   $benthic info $out"
echo "  compare:   $benthic compare $out      (the conditions: Figure 1 and Table 2 of the paper)"
echo "  resume:    $benthic resume $out       (after a crash or a stop)"
echo "  see:       $benthic replay $out/runs/nm0-1.h5 --out best.h5 --png pictures   (the best organism of a run, drawn)"
echo "  read:      /usr/bin/python3 with h5py, as docs/hdf5-schema.md describes"
