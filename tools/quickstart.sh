#!/usr/bin/env bash
# `make run`: the small default experiment (jobs/quickstart.toml) on this machine's cores.
# Under mpirun when the build has the MPI farm (rank 0 is the master, one worker per core), else
# in one process. Prints where the results are and how to look at them.
set -euo pipefail
benthic=${1:-build/release/jobs/benthic}
out=${2:-results/quickstart}
cores=$(nproc)
if [ -e "$out/experiment.h5" ]; then
  echo "quickstart: $out already holds an experiment; resuming it (delete $out to start afresh)."
  command=("$benthic" resume "$out")
else
  command=("$benthic" run jobs/quickstart.toml --out "$out")
fi
# The MPI farm is opt-in until its tests pass on every machine: BENTHIC_MPI=1 make run.
if [ "${BENTHIC_MPI:-0}" = 1 ] && command -v mpirun >/dev/null 2>&1; then
  flags=(-np $((cores + 1)) --oversubscribe)
  [ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  echo "quickstart: mpirun ${flags[*]} ${command[*]}"
  mpirun "${flags[@]}" "${command[@]}"
else
  echo "quickstart: ${command[*]}"
  "${command[@]}"
fi
echo
echo "quickstart: results are in $out"
echo "  summary:  $benthic info $out"
echo "  resume:   $benthic resume $out   (after a crash or a stop)"
