#!/usr/bin/env bash
# The lap database from the command line (issue 16, docs/database.md):
#   - `apex laps` on a database that does not exist says "no laps recorded yet", exits 0 and creates nothing;
#   - the best lap persists across processes: two `apex run --driver lap` runs into one file, the faster first,
#     and `apex laps` lists the faster time as the best with both laps counted (`--all` lists both);
#   - a copy of the car file with one value changed is another car: a second row, and `--car COPY` lists only it.
set -u
apex="$1"
src="$2"
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() {
  echo "FAIL: $*"
  exit 1
}
db="$d/laps.sqlite"
run=(run --ground skidpad --driver lap --laps 1 --hz 100 --database "$db")
lap_time() { sed -n 's/^lap 1: \([0-9.]*\) s$/\1/p' "$1"; }

out=$("$apex" laps --database "$db") || fail "apex laps on a missing database exited $?"
grep -q "^no laps recorded yet" <<<"$out" || fail "no 'no laps recorded yet' for a missing database: $out"
[ ! -e "$db" ] || fail "apex laps created $db"

"$apex" "${run[@]}" > "$d/fast.out" || fail "the first run exited $?"
"$apex" "${run[@]}" --target-speed 40 > "$d/slow.out" || fail "the second run exited $?"
fast=$(lap_time "$d/fast.out")
slow=$(lap_time "$d/slow.out")
[ -n "$fast" ] && [ -n "$slow" ] || fail "no lap line: $(cat "$d/fast.out" "$d/slow.out")"
awk -v f="$fast" -v s="$slow" 'BEGIN { exit !(f < s) }' || fail "the capped lap ($slow s) is not slower ($fast s)"
"$apex" laps --database "$db" > "$d/laps.out" || fail "apex laps exited $?"
cat "$d/laps.out"
grep -Eq "^skidpad +[0-9a-f]{8} +.+ [0-9a-f]{8} +$fast +2 +lap driver +1 " "$d/laps.out" ||
  fail "the best lap is not the faster run's $fast s over 2 laps"
[ "$(grep -Ec '^skidpad ' "$d/laps.out")" -eq 1 ] || fail "not one best-lap row for one car on one track"
[ "$(grep -Ec '^[12] +[0-9-]+ [0-9:]+ +run +skidpad ' "$d/laps.out")" -eq 2 ] || fail "not two sessions listed"
"$apex" laps --all --database "$db" > "$d/all.out" || fail "apex laps --all exited $?"
grep -Eq " 1 +$fast +yes " "$d/all.out" && grep -Eq " 1 +$slow +yes " "$d/all.out" ||
  fail "--all does not list both laps: $(cat "$d/all.out")"

# A copy of the C5 beside the shipped tyres (its tyre paths are relative to the car file), one value changed.
mkdir -p "$d/cars"
ln -s "$src/params/tires" "$d/tires"
sed 's/^total_mass_kg = 1470 /total_mass_kg = 1480 /' "$src/params/cars/corvette_c5.toml" > "$d/cars/heavier.toml"
! cmp -s "$src/params/cars/corvette_c5.toml" "$d/cars/heavier.toml" || fail "the copy was not changed"
"$apex" "${run[@]}" --car "$d/cars/heavier.toml" > "$d/heavier.out" || fail "the run of the changed car exited $?"
heavier=$(lap_time "$d/heavier.out")
"$apex" laps --track skidpad --database "$db" > "$d/laps2.out" || fail "apex laps --track skidpad exited $?"
cat "$d/laps2.out"
[ "$(grep -Ec '^skidpad +[0-9a-f]{8} ' "$d/laps2.out")" -eq 2 ] || fail "the changed car is not a second row"
"$apex" laps --car "$d/cars/heavier.toml" --database "$db" > "$d/laps3.out" || fail "apex laps --car exited $?"
[ "$(grep -Ec '^skidpad +[0-9a-f]{8} ' "$d/laps3.out")" -eq 1 ] &&
  grep -Eq " $heavier +1 +lap driver " "$d/laps3.out" || fail "--car COPY does not list the copy alone: $(cat "$d/laps3.out")"
# --session N shows that session whole: a list filter beside it would be ignored, so it is an error (exit 2).
"$apex" laps --session 1 --car "$d/cars/heavier.toml" --database "$db" > /dev/null 2> "$d/err"; rc=$?
[ $rc -eq 2 ] && grep -qF -- "--car: not used with --session" "$d/err" ||
  fail "--session with --car: exit $rc, $(cat "$d/err")"
# A --database that is a directory, or a file that is no lap database: one line naming it, exit 2.
for bad in "$d" "$d/cars/heavier.toml"; do
  "$apex" laps --database "$bad" > /dev/null 2> "$d/err"; rc=$?
  [ $rc -eq 2 ] && grep -qF -- "$bad: --database: " "$d/err" || fail "--database $bad: exit $rc, $(cat "$d/err")"
done
grep -qF "cannot open it as a lap database: file is not a database" "$d/err" || fail "not-a-database: $(cat "$d/err")"
echo "ok: best $fast s of 2 runs (the capped one $slow s); the changed car a row of its own ($heavier s)"
