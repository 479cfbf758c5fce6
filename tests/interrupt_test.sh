#!/bin/sh
# Contract: a run interrupted with Ctrl-C (SIGINT) exits 130 and leaves a complete CSV: a header and rows that all
# have the header's number of fields (no half-written last line).
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$apex" run --duration 100000 --out "$dir/run.csv" >/dev/null 2>&1 &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 130 ] || { echo "exit code $rc, expected 130"; exit 1; }
awk -F, 'NR == 1 { n = NF } NF != n { print "row " NR " has " NF " fields, header " n; bad = 1 }
         END { if (NR < 100) { print "only " NR " lines"; bad = 1 }; exit bad }' "$dir/run.csv"
