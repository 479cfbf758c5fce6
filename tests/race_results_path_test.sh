#!/bin/sh
# apex race without --results keeps its results CSV in the user's data folder ($HOME/.local/share/apex/results,
# a new race-DATE-TIME.csv), writing nothing into the current folder; a --results it cannot write (a directory,
# a missing folder) is refused before the race is run (exit 2, no classification printed); a car that does not
# finish has no time in the results.
apex="$1"
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir "$d/cwd" && cd "$d/cwd" || fail "no scratch folder"
HOME="$d/home" XDG_DATA_HOME="" "$apex" race --opponents 1 --laps 1 --hz 60 --database "$d/laps.sqlite" > "$d/out" ||
  fail "apex race exited $?: $(cat "$d/out")"
csv=$(ls "$d"/home/.local/share/apex/results/race-*.csv 2>/dev/null | head -n 1)
[ -n "$csv" ] || fail "no results CSV in the data folder"
grep -qF "results: $csv" "$d/out" || fail "the results line does not name $csv: $(grep results "$d/out")"
[ "$(wc -l < "$csv")" -eq 3 ] || fail "$csv: not a header and two rows"
[ -z "$(ls -A "$d/cwd")" ] || fail "files written into the current folder: $(ls -A "$d/cwd")"
for bad in "$d" "$d/none/r.csv"; do
  "$apex" race --opponents 1 --laps 1 --hz 60 --results "$bad" --database "$d/laps.sqlite" > "$d/o2" 2> "$d/e2"; rc=$?
  [ $rc -eq 2 ] || fail "--results $bad: exit $rc"
  grep -q -- "--results: cannot write it: " "$d/e2" || fail "--results $bad: $(cat "$d/e2")"
  ! grep -q "^P1 " "$d/o2" || fail "--results $bad: the race was run before the path was checked"
done
# Races one after the other in the same second (or side by side) each keep their own file: the name is claimed by
# creating it, the next takes race-DATE-TIME-2.csv. Two short races in parallel and one after: three files.
for s in 1 2; do
  HOME="$d/home2" XDG_DATA_HOME="" "$apex" race --opponents 0 --laps 1 --hz 30 --seed $s --database "$d/laps.sqlite" \
    > "$d/p$s" 2>&1 &
done
wait
HOME="$d/home2" XDG_DATA_HOME="" "$apex" race --opponents 0 --laps 1 --hz 30 --seed 3 --database "$d/laps.sqlite" > "$d/p3" 2>&1
n=$(ls "$d"/home2/.local/share/apex/results/ | wc -l)
[ "$n" -eq 3 ] || fail "three races, $n results files: $(ls "$d"/home2/.local/share/apex/results/)"
for f in "$d"/home2/.local/share/apex/results/*; do [ -s "$f" ] || fail "$f is empty"; done
# A telemetry folder that cannot be made (its parent is a file): exit 2 with the reason, no crash, and no empty
# results file left behind.
touch "$d/afile"
HOME="$d/home3" XDG_DATA_HOME="" "$apex" race --opponents 0 --laps 1 --hz 30 --out "$d/afile/tel" \
  --database "$d/laps.sqlite" > "$d/o3" 2> "$d/e3"; rc=$?
[ $rc -eq 2 ] || fail "--out under a file: exit $rc ($(cat "$d/e3"))"
grep -q -- "--out: $d/afile/tel: cannot make the folder: Not a directory" "$d/e3" || fail "--out message: $(cat "$d/e3")"
[ -z "$(ls -A "$d"/home3/.local/share/apex/results/ 2>/dev/null)" ] || fail "an empty results file was left behind"
# Cars that do not take the flag (a 2 s finish window in a copy of the rules): DNF and - on stdout, empty time,
# best lap and gap in the CSV (a 0.000 read as the fastest lap or a DNF ahead on time), DNF in apex laps.
src=$(cd "$(dirname "$0")/.." && pwd)
sed 's/^finish_window_s = .*/finish_window_s = 2/' "$src/params/rules/default.toml" > "$d/rules.toml"
"$apex" race --laps 1 --opponents 4 --seed 2 --hz 60 --rules "$d/rules.toml" --results "$d/dnf.csv" \
  --database "$d/dnf.sqlite" > "$d/dnf.out" 2>&1 || fail "the DNF race: $(cat "$d/dnf.out")"
grep -Eq "^P[0-9]+ corvette_c5-[0-9]+ DNF - 0 0\.0$" "$d/dnf.out" || fail "no DNF line: $(cat "$d/dnf.out")"
grep -Eq "^[0-9]+,corvette_c5-[0-9]+,0,0,,,,[0-9.]+," "$d/dnf.csv" || fail "a DNF's CSV row: $(cat "$d/dnf.csv")"
! grep -q ",0\.000,0\.000,0\.000," "$d/dnf.csv" || fail "zeros for a DNF: $(cat "$d/dnf.csv")"
"$apex" laps --database "$d/dnf.sqlite" --session 1 | grep -Eq "^P[0-9]+ .* DNF$" || fail "apex laps: no DNF status"
echo "ok: $csv"
