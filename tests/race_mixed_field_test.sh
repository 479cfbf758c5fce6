#!/bin/sh
# apex race --opponent-car: a field of several car files. The first car is --car (the C5), the opponents take the
# listed files in turn (here a copy of the C5 330 kg heavier, its tyres the shipped ones). Each car is named after
# its file and keeps its car in the results CSV, the lap database (one car row per file, the classification naming
# each car) and the replay, which re-simulates bit for bit with every car in its own file.
apex="$1"; src="$2"
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$d/cars" && ln -s "$src/params/tires" "$d/tires"
sed 's/^total_mass_kg = 1470 /total_mass_kg = 1800 /; s/^name = .*/name = "Corvette C5 (1800 kg)"/' \
  "$src/params/cars/corvette_c5.toml" > "$d/cars/heavy.toml"
grep -q '^total_mass_kg = 1800 ' "$d/cars/heavy.toml" || fail "the copy was not changed"
"$apex" race --opponents 2 --opponent-car "$d/cars/heavy.toml" --laps 1 --hz 60 --results "$d/r.csv" \
  --record "$d/r.apexreplay" --database "$d/laps.sqlite" > "$d/out" 2>&1 || fail "apex race exited $?: $(cat "$d/out")"
grep -q "^race: 3 cars (Chevrolet Corvette C5 x1, Corvette C5 (1800 kg) x2)" "$d/out" || fail "field line: $(head -1 "$d/out")"
for name in corvette_c5-1 heavy-2 heavy-3; do
  grep -Eq "^[1-3],$name,1,1," "$d/r.csv" || fail "$name did not finish its lap: $(cat "$d/r.csv")"
done
"$apex" laps --database "$d/laps.sqlite" --session 1 > "$d/session" || fail "apex laps --session exited $?"
grep -Eq "heavy-2 +Corvette C5 \(1800 kg\)" "$d/session" && grep -Eq "corvette_c5-1 +Chevrolet Corvette C5 " "$d/session" ||
  fail "the classification does not name each car: $(cat "$d/session")"
"$apex" replay "$d/r.apexreplay" --verify > "$d/verify" 2>&1 || fail "replay --verify exited $?: $(cat "$d/verify")"
grep -q "verify: no divergence" "$d/verify" || fail "$(cat "$d/verify")"
grep -q "heavy.toml" "$d/verify" && grep -q "corvette_c5.toml" "$d/verify" || fail "the replay lacks a car file"
echo "ok"
