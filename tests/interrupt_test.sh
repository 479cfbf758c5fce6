#!/bin/sh
# Contract: a run interrupted with Ctrl-C (SIGINT) exits 130 and leaves a complete telemetry file: a CSV with a
# header and rows that all have the header's number of fields (no half-written last line), and an HDF5 file that
# opens with every channel the same length.
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# interrupted OUT [ARGS]: an endless run writing OUT, interrupted after a second; fails unless it exits 130.
interrupted() {
  out="$1"
  shift
  "$apex" run --duration 100000 --out "$out" "$@" >/dev/null 2>&1 &
  pid=$!
  sleep 1
  kill -INT "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq 130 ] || { echo "$out: exit code $rc, expected 130"; exit 1; }
}

interrupted "$dir/run.csv"
awk -F, 'NR == 1 { n = NF } NF != n { print "row " NR " has " NF " fields, header " n; bad = 1 }
         END { if (NR < 100) { print "only " NR " lines"; bad = 1 }; exit bad }' "$dir/run.csv" || exit 1

interrupted "$dir/run.h5" --channels speed,fz
"$apex" telemetry "$dir/run.h5" > "$dir/summary.txt" || { echo "HDF5 file unreadable"; exit 1; }
grep -q "^  fz_rr_N " "$dir/summary.txt" || { echo "HDF5: fz_rr_N missing"; exit 1; }
awk '/samples,/ { if ($4 + 0 < 100) { print "HDF5: only " $4 " samples"; exit 1 } }' "$dir/summary.txt"
