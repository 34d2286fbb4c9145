#!/bin/sh
# tools/fuzz-campaign.sh --table: a record with a chunk from before attribution, a seed recorded
# twice, a comment, a target beyond the four and chunks with and without the column of heap damage
# gives exactly the table docs/bad-input.md shows.
#   campaign_table_test.sh SOURCE_DIR
set -eu
campaign=$1/tools/fuzz-campaign.sh
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
tab=$(printf '\t')
{
  echo "# target, seed, executions, ..."
  echo "checkpoint${tab}1${tab}50000${tab}-${tab}-${tab}7df19de${tab}2026-12-18 (before 46a10b6: not attributed)"
  for seed in 2 3 4 7 9 10; do
    echo "checkpoint${tab}${seed}${tab}50000${tab}600.0${tab}40${tab}99587d0${tab}2026-12-25 03:33"
  done
  echo "checkpoint${tab}3${tab}50000${tab}600.0${tab}40${tab}99587d0${tab}2026-12-25 04:00"
  echo "trajectory${tab}11${tab}950000${tab}9000.0${tab}90${tab}99587d0${tab}2026-12-25 06:00${tab}2/3"
  echo "trajectory${tab}12${tab}50000${tab}500.0${tab}9${tab}99587d0${tab}2026-12-25 06:10${tab}1/1"
  echo "job_file${tab}1${tab}25000${tab}10.0${tab}0${tab}99587d0${tab}2026-12-25 06:00"
} >"$dir/record.tsv"
cat >"$dir/expected.md" <<'TABLE'
| target | chunks done (seeds) | executions | of them attributed | inputs isolated in attributed chunks | of them heap damage (in libhdf5 under ASan) | left for 10^6 attributed |
|---|---|---|---|---|---|---|
| fuzz_run_file | 0 (none) | 0 | 0 | 0 | 0 (0) | 1,000,000 |
| fuzz_checkpoint | 7 (1-4, 7, 9-10) | 350,000 | 300,000 | 240 | 0 (0) | 700,000 |
| fuzz_trajectory | 2 (11-12) | 1,000,000 | 1,000,000 | 99 | 4 (3) | 0 (done) |
| fuzz_experiment_file | 0 (none) | 0 | 0 | 0 | 0 (0) | 1,000,000 |
| fuzz_job_file | 1 (1) | 25,000 | 25,000 | 0 | 0 (0) | 975,000 |
TABLE
"$campaign" --table "$dir/record.tsv" >"$dir/actual.md"
diff -u "$dir/expected.md" "$dir/actual.md"
# A wrong call is the usage, exit 2, and writes no file.
status=0
(cd "$dir" && "$campaign" --table >/dev/null) || status=$?
[ "$status" -eq 2 ] || { echo "--table without RECORD: exit $status, not 2"; exit 1; }
[ "$(ls "$dir")" = "actual.md
expected.md
record.tsv" ] || { echo "stray files: $(ls "$dir")"; exit 1; }
echo "campaign table as expected"
