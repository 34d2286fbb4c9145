#!/bin/sh
# `cmake --install` to a temporary prefix, from a copy of the build tree's install rules that is
# deleted afterwards; then, from another directory, the installed benthic (found on PATH) runs a
# job, `compare --plot` and `replay --png`: it finds its scripts beside itself and a Python with
# h5py and matplotlib, whatever python3 comes first on PATH. Exit status 77 (a skip) when no
# Python here has h5py and matplotlib.
# Usage: install_test.sh BUILD_DIR
set -u
build=$1
/usr/bin/python3 -c 'import h5py, matplotlib' 2>/dev/null ||
  { echo "skipped: /usr/bin/python3 cannot import h5py and matplotlib"; exit 77; }
work=$(mktemp -d /tmp/benthic_install.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; for log in "$work"/*.log; do echo "--- $log"; cat "$log"; done; exit 1; }

# The copy: the program and its install rules, which name the build tree: made to name the copy.
copy="$work/build"
mkdir -p "$copy/jobs"
cp "$build/jobs/benthic" "$build/jobs/cmake_install.cmake" "$copy/jobs/"
sed -i "s|$build/jobs|$copy/jobs|g" "$copy/jobs/cmake_install.cmake"
grep -q "$build" "$copy/jobs/cmake_install.cmake" && fail "the install rules still name $build"
prefix="$work/prefix"
cmake --install "$copy/jobs" --prefix "$prefix" >"$work/install.log" 2>&1 || fail "cmake --install failed"
rm -rf "$copy"
for file in bin/benthic share/benthic/scripts/plot_runs.py share/benthic/scripts/draw_organism.py \
            share/benthic/scripts/make_report.py share/benthic/jobs/paper.toml \
            share/benthic/jobs/quickstart.toml share/benthic/docs/mpi-farm.md share/benthic/docs/README.md; do
  [ -e "$prefix/$file" ] || fail "not installed: $file"
done

mkdir "$work/elsewhere"
cd "$work/elsewhere" || fail "cannot enter $work/elsewhere"
PATH="$prefix/bin:$PATH"
export PATH
[ "$(command -v benthic)" = "$prefix/bin/benthic" ] || fail "benthic on PATH is $(command -v benthic)"
benthic run "$prefix/share/benthic/jobs/quickstart.toml" --set experiment.runs_per_condition=1 \
  --set evolution.population=6 --set novelty.k=3 --set evolution.generations=2 --set output.trajectory_every=0 \
  --set world.duration=12.0 --out exp >"$work/run.log" 2>&1 || fail "benthic run failed"
benthic compare exp --plot figures >"$work/compare.log" 2>&1 || fail "compare --plot failed"
ls figures/*-survival.png >/dev/null 2>&1 || fail "compare --plot drew no survival figure"
benthic replay exp/runs/nm0-1.h5 --out best.h5 --png pictures >"$work/replay.log" 2>&1 ||
  fail "replay --png failed"
ls pictures/*.png >/dev/null 2>&1 || fail "replay --png drew no picture"

# An interpreter that cannot run the scripts, and a binary away from its scripts: both named.
BENTHIC_PYTHON=/nonexistent/python3 benthic compare exp --plot f2 >"$work/bad-python.log" 2>&1 &&
  fail "compare --plot succeeded with BENTHIC_PYTHON=/nonexistent/python3"
cp "$prefix/bin/benthic" "$work/lonely"
"$work/lonely" compare exp --plot f3 >"$work/lonely.log" 2>&1 && fail "a lone binary found scripts"
grep -q "share/benthic/scripts" "$work/lonely.log" || fail "the lone binary did not say where its scripts belong"
rm -f "$work"/*.log
echo "installed to a prefix; run, compare --plot and replay --png from elsewhere; build copy deleted"
