#!/bin/sh
# Contract: a run interrupted with Ctrl-C (SIGINT), SIGTERM or SIGHUP exits 128 + the signal (130, 143, 129),
# prints its summary with the rows it kept, and leaves a complete telemetry file: a CSV with a header and rows that
# all have the header's number of fields (no half-written last line), and an HDF5 file that opens with every channel
# the same length. SIGKILL cannot be caught: the files then hold every row up to the last flush, at most one second
# of simulated time behind.
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# interrupted SIGNAL CODE OUT [ARGS]: an endless run writing OUT, sent SIGNAL once OUT holds 100 kB (some hundred
# rows; waited for rather than a fixed time, so a loaded machine does not interrupt it before it has written
# anything), at most 30 s; fails unless it exits with CODE and reports the rows it kept (SIGKILL: CODE 137 and no
# report).
interrupted() {
  sig="$1"
  code="$2"
  out="$3"
  shift 3
  "$apex" run --duration 100000 --out "$out" "$@" >"$dir/stdout.txt" 2>"$dir/stderr.txt" &
  pid=$!
  for _ in $(seq 150); do
    [ "$(stat -c %s "$out" 2>/dev/null || echo 0)" -ge 100000 ] && break
    sleep 0.2
  done
  kill -"$sig" "$pid"
  wait "$pid"
  rc=$?
  [ "$rc" -eq "$code" ] || { echo "$sig $out: exit code $rc, expected $code"; exit 1; }
  [ "$sig" = KILL ] && return
  grep -q "^telemetry: $out ([0-9]* rows)" "$dir/stdout.txt" || { echo "$sig: no summary line"; exit 1; }
  grep -q "interrupted (SIG$sig)" "$dir/stderr.txt" || { echo "$sig: no interruption report"; exit 1; }
}

# complete_csv FILE: header and whole rows only, at least 100 of them.
complete_csv() {
  awk -F, 'NR == 1 { n = NF } NF != n { print "row " NR " has " NF " fields, header " n; bad = 1 }
           END { if (NR < 100) { print "only " NR " lines"; bad = 1 }; exit bad }' "$1" || exit 1
}

# complete_h5 FILE: opens, has the selected channels, at least 100 samples.
complete_h5() {
  "$apex" telemetry "$1" > "$dir/summary.txt" || { echo "$1: HDF5 file unreadable"; exit 1; }
  grep -q "^  fz_rr_N " "$dir/summary.txt" || { echo "$1: HDF5: fz_rr_N missing"; exit 1; }
  awk '/samples,/ { if ($4 + 0 < 100) { print "HDF5: only " $4 " samples"; exit 1 } }' "$dir/summary.txt" || exit 1
}

for s in INT:130 TERM:143 HUP:129 KILL:137; do
  sig=${s%%:*}
  code=${s##*:}
  interrupted "$sig" "$code" "$dir/run_$sig.csv"
  complete_csv "$dir/run_$sig.csv"
  interrupted "$sig" "$code" "$dir/run_$sig.h5" --channels speed,fz
  complete_h5 "$dir/run_$sig.h5"
done
