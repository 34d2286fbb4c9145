#!/bin/sh
# A full disk, for real: `benthic run` on a 2 MiB tmpfs must end with status 1 and one readable
# line naming the file, saying that nothing stored is lost and how to continue (not SIGSEGV at
# exit, status 139, as when HDF5's exit handler closed again a file whose close had failed); the
# HDF5 stack only with --verbose; and after more space, `benthic resume` finishes the job.
# Needs root (mount); exit status 77 (a skip) otherwise.
# Usage: disk_full_test.sh BENTHIC SOURCE_DIR
set -u
benthic=$1
source_dir=$2
[ "$(id -u)" = 0 ] || { echo "skipped: mounting a tmpfs needs root"; exit 77; }
mnt=$(mktemp -d /tmp/benthic_disk_full.XXXXXX)
mount -t tmpfs -o size=2m tmpfs "$mnt" || { rmdir "$mnt"; echo "skipped: cannot mount a tmpfs"; exit 77; }
cleanup() { umount "$mnt" 2>/dev/null; rmdir "$mnt"; }
trap cleanup EXIT
fail() { echo "FAIL: $*"; echo "--- output:"; cat "$mnt.log" 2>/dev/null; exit 1; }

job="$source_dir/jobs/quickstart.toml"
# Short organisms (duration 20 of 100): still 5 MB of results for the 2 MiB, six times faster
# (the sanitizer build runs this too).
set -- --set evolution.generations=2 --set world.duration=20
"$benthic" run "$job" "$@" --out "$mnt/q" >"$mnt.out" 2>"$mnt.log"
status=$?
[ $status = 1 ] || fail "exit status $status, expected 1"
[ "$(wc -l <"$mnt.log")" = 1 ] || fail "more than one line on stderr"
grep -q "^benthic: No space left on device while writing $mnt/q/.*; nothing stored is lost; free space and run \`benthic resume $mnt/q\`\$" "$mnt.log" ||
  fail "not the one-line message"
grep -q HDF5 "$mnt.log" && fail "the HDF5 stack without --verbose"

rm -rf "$mnt/q"
"$benthic" run "$job" "$@" --out "$mnt/q" --verbose >"$mnt.out" 2>"$mnt.log"
status=$?
[ $status = 1 ] || fail "--verbose: exit status $status, expected 1"
{ grep -q "(HDF5: " "$mnt.log" && grep -q "No space left on device" "$mnt.log"; } || fail "--verbose: no HDF5 stack"

mount -o remount,size=64m "$mnt" || fail "cannot grow the tmpfs"
"$benthic" resume "$mnt/q" >"$mnt.out" 2>"$mnt.log"
status=$?
[ $status = 0 ] || fail "resume after freeing space: exit status $status"
grep -q "all 4 runs finished" "$mnt.out" || fail "resume did not finish the runs"
rm -f "$mnt.out" "$mnt.log"
echo "disk full: status 1, one line; resumed to the end"
