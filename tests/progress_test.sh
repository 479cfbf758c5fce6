#!/usr/bin/env bash
# Progress lines and Ctrl-C on long work (issue 17): a line redrawn on a terminal (a pseudo-terminal from
# script(1)), none when stdout is a pipe or with --quiet, and an interrupted run that stops with exit 130 and
# writes what it finished, nothing it did not.
set -uo pipefail
apex=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# Until process $1 catches SIGINT (its InterruptScope is up; bit 2 of SigCgt in /proc): a signal sent earlier would
# kill it with the default action, which also reads exit 130 but writes nothing (seen on a loaded machine).
wait_for_handler() {
  while kill -0 "$1" 2>/dev/null; do
    mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$1/status" 2>/dev/null) || true
    [ -n "$mask" ] && (( 0x$mask & 2 )) && return 0
    sleep 0.05
  done
}

# 1. On a terminal: the line with its count and elapsed time, then the results.
script -qec "$apex race --laps 1 --opponents 1 --hz 60 --results $d/r.csv" /dev/null > "$d/tty.txt" 2>&1 ||
  fail "race on a terminal: exit $?"
grep -aq $'\r\033\\[Krace .*elapsed' "$d/tty.txt" || fail "no progress line on a terminal"
grep -aq '^P2 ' "$d/tty.txt" || fail "no results after the progress line"
# 2. --quiet on a terminal, and a pipe: no progress line, the same results.
script -qec "$apex race --quiet --laps 1 --opponents 1 --hz 60 --results $d/r.csv" /dev/null > "$d/quiet.txt" 2>&1 ||
  fail "race --quiet: exit $?"
grep -aq 'elapsed' "$d/quiet.txt" && fail "--quiet still drew the progress line"
"$apex" race --laps 1 --opponents 1 --hz 60 --results "$d/r.csv" > "$d/pipe.txt" 2>&1 || fail "race to a pipe"
grep -aq 'elapsed' "$d/pipe.txt" && fail "progress line on a pipe"
grep -q '^P2 ' "$d/pipe.txt" || fail "no results on a pipe"

# 3. Ctrl-C in the stability battery after the first battery: exit 130, that row in the table and the CSV, no
#    verdict for the unfinished set.
"$apex" bench stability --quick --rates 30,60 --solvers world --substeps 1 --no-bare --out "$d/stab" \
  > "$d/stab.out" 2> "$d/stab.err" &
pid=$!
# (as long as it takes: a sanitizer build is ten times slower)
while kill -0 $pid 2>/dev/null && ! grep -q 'world x1 60 Hz' "$d/stab.err" 2>/dev/null; do
  sleep 0.2  # until the 30 Hz battery is done
done
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "bench stability after SIGINT: exit $rc, expected 130"
grep -q 'interrupted (SIGINT): 1 battery finished' "$d/stab.out" || fail "no interruption summary: $(cat "$d/stab.out")"
[ "$(wc -l < "$d/stab/stability.csv")" -eq 2 ] || fail "stability.csv should hold the header and one row"
[ "$(wc -l < "$d/stab/stability_verdict.csv")" -eq 1 ] || fail "a verdict for a set that did not finish"

# 4. Ctrl-C in validate: exit 130, the report not written (it needs every maneuver).
"$apex" validate --out "$d/validation.md" > "$d/val.out" 2>&1 &
pid=$!
wait_for_handler $pid
sleep 1
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "validate after SIGINT: exit $rc"
grep -q 'not written' "$d/val.out" || fail "validate did not say the report was not written"
[ -e "$d/validation.md" ] && fail "validate wrote a report it did not finish"
# 5. Ctrl-C in a sweep a second after it catches the signal: exit 130, every case a row of the table, the finished one with
#    its result, the others "not run" (the one running when stopped says so) and nan.
src=$(cd "$(dirname "$0")/.." && pwd)
"$apex" sweep "$src/scenarios/steady_state_circle.toml" --set chassis.cg_height_m=0.40,0.41,0.42,0.43,0.44,0.45,0.46,0.47 --jobs 1 \
  --out "$d/sweep.csv" > "$d/sweep.out" 2>&1 &
pid=$!
wait_for_handler $pid
sleep 1  # (a case takes about 0.9 s here: eight cannot all be done)
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || fail "sweep after SIGINT: exit $rc: $(cat "$d/sweep.out")"
grep -q 'interrupted (SIGINT): [0-7] of 8 cases finished' "$d/sweep.out" || fail "no sweep interruption summary"
[ "$(wc -l < "$d/sweep.csv")" -eq 9 ] || fail "the sweep table should keep a row per case"
grep -q 'not run' "$d/sweep.out" || fail "the cases not run are not listed"
grep -q 'failed' "$d/sweep.out" && fail "a stopped case is not a failed one: $(cat "$d/sweep.out")"
echo "progress and interruption: ok"
