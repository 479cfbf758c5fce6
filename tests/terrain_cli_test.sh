#!/bin/sh
# A terrain sidecar is a track for every verb that takes --track, and a bad one is one line
# `file:line: key: message` with exit code 2, never a crash: apex track info / run on the shipped Hill Climb,
# the driver model's timed runs on it,
# then a zero cell size, a NaN scale, an unknown key and a height map that is not a PNG.
apex="$1"; src="$2"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$apex" track info "$src/tracks/hill_climb/hill_climb.toml" > "$dir/info" || fail "track info on the hill climb"
grep -q "terrain: .*769 x 769 samples 2.00 m apart" "$dir/info" || fail "track info shows no terrain line"
"$apex" run --track "$src/tracks/hill_climb/hill_climb.toml" --duration 2 > /dev/null || fail "apex run on the hill climb"
# The driver model's point-to-point runs, timed from the start line to the finish line (1 m past the spawn, 10 m
# before the line's end) and recorded in the lap database like laps: two runs, the car put back at its start after
# the first. At the road pace and 60 Hz a run is 92.17 s (the stage clock of
# Terrain.HillClimbDrivenAt60HzWithoutLeavingTheRoad); the second starts from the same pose, so it may differ only by the settling of the reset car (within 0.05 s).
"$apex" run --track "$src/tracks/hill_climb/hill_climb.toml" --driver lap --laps 2 --hz 60 --target-speed road \
  --database "$dir/laps.sqlite" > "$dir/runs" || fail "apex run --driver lap on the hill climb: $(cat "$dir/runs")"
awk '/^run 1: /{a=$3} /^run 2: /{b=$3} END{d=a-b; if (d<0) d=-d; exit !(a>92.07 && a<92.27 && d<0.05)}' "$dir/runs" ||
  fail "run times off: $(cat "$dir/runs")"
grep -q "^best run [12]: " "$dir/runs" || fail "no best run line: $(cat "$dir/runs")"
"$apex" laps --database "$dir/laps.sqlite" | grep -Eq "^Hill Climb .* 92\.[0-9]{3} +2 +lap driver" ||
  fail "the runs are not in the lap database: $("$apex" laps --database "$dir/laps.sqlite")"
cp "$src/tracks/hill_climb/hill_climb_height.png" "$dir/h.png"
echo "not an image" > "$dir/text.png"
check() {  # sidecar text, expected stderr line
  printf "$1" > "$dir/t.toml"
  "$apex" track info "$dir/t.toml" > /dev/null 2> "$dir/err"; rc=$?
  [ $rc -eq 2 ] || fail "exit $rc (want 2) for: $(cat "$dir/err")"
  grep -qF "$2" "$dir/err" || fail "message '$(cat "$dir/err")' lacks '$2'"
}
check '[terrain]\nheightmap = "h.png"\ncell_size_m = 0\nheight_scale_m = 10\n' "$dir/t.toml:3: terrain.cell_size_m: must be in [0.01, 1000]"
check '[terrain]\nheightmap = "h.png"\ncell_size_m = 1\nheight_scale_m = nan\n' "$dir/t.toml:4: terrain.height_scale_m:"
check '[terrain]\nheightmap = "h.png"\ncell_size_m = 1\nheight_scale_m = 10\nscale_z = 2\n' "$dir/t.toml:5: terrain.scale_z: unknown key"
check '[terrain]\nheightmap = "text.png"\ncell_size_m = 1\nheight_scale_m = 10\n' "$dir/t.toml:2: terrain.heightmap: $dir/text.png: not a PNG file"
check '[terrain]\nheightmap = "none.png"\ncell_size_m = 1\nheight_scale_m = 10\n' "$dir/t.toml:2: terrain.heightmap: $dir/none.png: cannot open it"
echo "ok"
