#!/bin/sh
# apex plot draws valid files with the requested channels: a PNG starts with the PNG signature, an SVG is XML with
# an <svg> root whose legend names each requested channel; a scenario's plots are drawn after its run (skipped,
# with the reason, when --channels leaves out what one needs); a bad channel is exit code 2.
set -u
apex="$1"
src="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$apex" run "$src/scenarios/step_steer.toml" --out step.csv > run.txt || { echo "run failed"; exit 1; }
grep -q "^plot: step_time.png" run.txt || { echo "the scenario's plot was not drawn"; cat run.txt; exit 1; }
# --channels that leave out what the scenario's plot needs: the run and its telemetry stand, the plot is skipped
# with the reason (the README's HDF5 example had ended in exit 2 after the run).
"$apex" run "$src/scenarios/step_steer.toml" --out few.csv --channels speed,yaw_rate > few.txt ||
  { echo "run with --channels exited $?"; cat few.txt; exit 1; }
grep -q "^plot: time:yaw_rate,steer_input skipped (--channels leaves out what it needs: steer_input: " few.txt ||
  { echo "no skipped-plot line"; cat few.txt; exit 1; }
[ ! -e few_time.png ] || { echo "a plot drawn without its channel"; exit 1; }
"$apex" plot step.csv --kind time --channels yaw_rate,speed --out t.svg > /dev/null || exit 1
"$apex" plot step.csv --kind gg --out gg.png > /dev/null || exit 1
"$apex" plot step.csv --kind wheel-load --out wl.svg > /dev/null || exit 1
"$apex" plot step.csv --kind understeer --out us.png > /dev/null || exit 1
"$apex" plot step.csv --kind tire --wheel fr --out tire.svg > /dev/null || exit 1
grep -q "operating points fr" tire.svg && grep -q "(pure slip) at the mean load" tire.svg || { echo "tire.svg: legend"; exit 1; }
for f in gg.png us.png step_time.png; do
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || { echo "$f: not a PNG"; exit 1; }
done
for f in t.svg wl.svg; do
  head -c 200 "$f" | grep -q '<?xml' || { echo "$f: no XML declaration"; exit 1; }
  grep -q '<svg' "$f" || { echo "$f: no svg root"; exit 1; }
  tail -c 20 "$f" | grep -q '</svg>' || { echo "$f: not closed"; exit 1; }
done
for label in "yaw rate \[rad/s\]" "speed \[m/s\]"; do
  grep -q "$label" t.svg || { echo "t.svg: legend lacks $label"; exit 1; }
done
for w in fl fr rl rr; do grep -q "load $w" wl.svg || { echo "wl.svg: legend lacks load $w"; exit 1; }; done
"$apex" plot step.csv --kind time --channels nope --out x.svg 2> err.txt
rc=$?
[ "$rc" -eq 2 ] || { echo "bad channel: exit code $rc, expected 2"; exit 1; }
grep -q "^--channels: nope: no such channel" err.txt || { echo "bad channel message: $(cat err.txt)"; exit 1; }
# A folder that does not exist: refused before gnuplot runs (gnuplot would draw the PNG to the terminal instead).
"$apex" plot step.csv --kind gg --out nodir/gg.png > out.bin 2> err.txt
rc=$?
[ "$rc" -eq 2 ] || { echo "missing folder: exit code $rc, expected 2"; exit 1; }
grep -q "^--out: nodir/gg.png: cannot write it: its folder nodir does not exist" err.txt || { echo "missing folder message: $(cat err.txt)"; exit 1; }
[ ! -s out.bin ] || { echo "missing folder: $(wc -c < out.bin) bytes on stdout"; exit 1; }

# Two units on a time plot (yaw rate in rad/s, speed in m/s): the second on the right-hand axis, each axis labelled
# with its channel (two rotated axis labels; a single unit has one).
[ "$(grep -c 'rotate(270)' t.svg)" -eq 2 ] || { echo "t.svg: expected a left and a right axis label"; exit 1; }
grep -A1 'rotate(270)' t.svg | grep -q "<text>speed \[m/s\]</text>" || { echo "t.svg: the right axis is not speed's"; exit 1; }
