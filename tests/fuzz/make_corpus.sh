#!/bin/sh
# The HDF5 fuzz targets' seeds: every kind of stored file of a tiny experiment, made by the
# benthic under test (once per build of it: kept while OUT/stamp is newer than the program).
#   make_corpus.sh BENTHIC OUT   ->  OUT/{run_file,checkpoint,experiment_file,trajectory}/
set -eu
benthic=$1
out=$2
if [ -f "$out/stamp" ] && [ "$out/stamp" -nt "$benthic" ]; then exit 0; fi
rm -rf "$out"
mkdir -p "$out"
cat >"$out/tiny.toml" <<'TOML'
preset = "paper"
[experiment]
name = "fuzz-seeds"
conditions = ["nm0"]
runs_per_condition = 1
[evolution]
population = 4
generations = 2
[novelty]
k = 2
[world]
duration = 15.0
max_cells = 30
[output]
trajectory_every = 1
frame_interval = 100
checkpoints_kept = 2
TOML
"$benthic" run "$out/tiny.toml" --out "$out/experiment" >"$out/run.log" 2>&1
mkdir -p "$out/run_file" "$out/checkpoint" "$out/experiment_file" "$out/trajectory"
cp "$out"/experiment/runs/*.h5 "$out/run_file/"
cp "$out"/experiment/checkpoints/*/*.h5 "$out/checkpoint/"
cp "$out/experiment/experiment.h5" "$out/experiment_file/"
cp "$out"/experiment/trajectories/*/*.h5 "$out/trajectory/"
touch "$out/stamp"
