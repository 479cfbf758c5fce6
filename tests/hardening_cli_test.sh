#!/bin/sh
# Contract (issue 13): a bad command-line value is `--option: message` and exit 2, never a crash, an ODE message
# or a silent run; a telemetry write that fails (full device, file size limit) is a message naming the file and
# the rows kept, exit 1, and the file holds exactly those complete rows; --spawn's z is used (a drop).
set -u
apex="$1"
src="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect CODE TEXT ARGS...: apex ARGS exits CODE, stderr contains TEXT (unless empty) and nothing from ODE.
expect() {
  code="$1"
  text="$2"
  shift 2
  "$apex" "$@" >"$dir/out.txt" 2>"$dir/err.txt"
  rc=$?
  [ "$rc" -eq "$code" ] || fail "apex $*: exit $rc, expected $code ($(head -c 300 "$dir/err.txt"))"
  [ -z "$text" ] || grep -qF -- "$text" "$dir/err.txt" || fail "apex $*: stderr lacks '$text': $(head -c 300 "$dir/err.txt")"
  if grep -qiE "ODE (INTERNAL )?(ERROR|Message)|dxNormalize|dMassCheck|Assertion" "$dir/err.txt"; then
    fail "apex $*: ODE text on stderr"
  fi
}

# A mistyped command names the commands there are; an option's mistake is one line (no "Run with --help").
expect 2 "apex: rnu: no such command (the commands: " rnu
expect 2 "--throttle: Value 1.5 not in range" run --throttle 1.5
[ "$(wc -l < "$dir/err.txt")" -eq 1 ] || fail "an option's mistake is not one line: $(cat "$dir/err.txt")"

# apex sound of no length: refused, not an empty WAV (the verb exists where the app is built).
if "$apex" sound --help > /dev/null 2>&1; then
  expect 2 "--launch-s: with --stop-s gives no sound: together at least 0.1 s" sound --launch-s 0 --stop-s 0 --out "$dir/z.wav"
  [ ! -e "$dir/z.wav" ] || fail "apex sound of no length wrote $dir/z.wav"
fi

# A directory where a file is expected: one line saying so (a track's folder names the files in it).
mkdir "$dir/folder"
expect 2 "$dir/folder: cannot open file: it is a directory" run --car "$dir/folder"
expect 2 "$dir/folder: cannot open file: it is a directory" tire "$dir/folder" --info
expect 2 "$dir/folder: cannot open file: it is a directory" telemetry "$dir/folder"
expect 2 "tracks/apex_park: is a directory: give the track's mesh or sidecar file (in it: apex_park.gltf" \
  run --track "$src/tracks/apex_park" --duration 1

# Non-finite and out-of-range numbers.
for opt in --speed-kmh --steer-deg --hz --duration --throttle --telemetry-hz; do
  expect 2 "$opt: must be a finite number, got \"nan\"" run "$opt" nan
done
expect 2 '--duration: Value inf not in range' run --duration inf
expect 2 "--speed-kmh" run --speed-kmh 1e308
expect 2 "--steer-deg" run --steer-deg 1e308
expect 2 '--slip-ratio: must be a finite number, got "nan"' tire "$src/params/tires/c5_front.toml" --slip-ratio nan
expect 2 '--slip-angle-deg: Value -inf not in range' tire "$src/params/tires/c5_front.toml" --slip-angle-deg -inf

# Gears the car does not have, on the command line and in a keyframe.
expect 2 "--gear: gear 9, but" run --gear 9
expect 2 "--gear: expected N, R or 1..6, got \"0\"" run --gear 0
printf '[[keyframe]]\ntime_s = 0\nthrottle = 0.5\n\n[[keyframe]]\ntime_s = 1\ngear = "7"\n' > "$dir/inputs.toml"
expect 2 "$dir/inputs.toml:7: keyframe" run --inputs "$dir/inputs.toml"
expect 2 "gear 7, but the car has 6 forward gears" run --inputs "$dir/inputs.toml"

# Mesh options without a mesh.
expect 2 "--area: needs --track" run --area skidpad
expect 2 "--scale: needs --track" run --scale 2

# A race seed that is not a whole number in range (-1 and 2^64 were both taken as 2^64 - 1).
expect 2 "--seed: must be a whole number from 0 to 999999999999999999, got -1" race --seed -1
expect 2 "--seed: must be a whole number" race --seed 18446744073709551616

# A constant steer past the car's lock (the C5's 30 deg) would be clipped by the rack without a word.
expect 2 "--steer-deg: 45 deg is beyond the steering lock of" run --steer-deg 45 --duration 1

# The telemetry format by extension in any case; a name no writer takes is refused before the run, not made a CSV.
expect 2 "no telemetry format is written as '.parquet'" run --duration 1 --out "$dir/t.parquet"
[ ! -e "$dir/t.parquet" ] || fail "--out t.parquet: a file was written"
expect 0 "" run --duration 0.2 --out "$dir/t.H5"
[ "$(head -c 4 "$dir/t.H5" | tail -c 3)" = "HDF" ] || fail "--out t.H5: not an HDF5 file"

# A device that is full from the first byte.
if [ -w /dev/full ]; then
  expect 2 "/dev/full: cannot write: No space left on device" run --out /dev/full
fi

# A file size limit reached mid-run: CSV keeps whole rows, and the count it reports is the file's.
( ulimit -f 200; "$apex" run --duration 20 --out "$dir/cut.csv" >"$dir/out.txt" 2>"$dir/err.txt" ); rc=$?
[ "$rc" -eq 1 ] || fail "CSV past the size limit: exit $rc, expected 1"
rows=$(sed -n 's/.*write failed after \([0-9]*\) complete rows: File too large.*/\1/p' "$dir/err.txt")
[ -n "$rows" ] || fail "CSV past the size limit: no 'write failed after N complete rows' ($(cat "$dir/err.txt"))"
lines=$(wc -l < "$dir/cut.csv")
[ "$lines" -eq $((rows + 1)) ] || fail "CSV: $lines lines for $rows rows reported"
grep -q "^telemetry: $dir/cut.csv ($rows rows)" "$dir/out.txt" || fail "CSV: summary line does not say $rows rows"
awk -F, 'NR == 1 { n = NF } NF != n { bad = 1 } END { exit bad }' "$dir/cut.csv" || fail "CSV: a partial row"
[ "$(tail -c 1 "$dir/cut.csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "CSV: does not end on a row"

# The same for HDF5 (ulimit -f counts 512-byte blocks in dash, 1 KiB in bash): the writer stops before a flush that cannot fit, and the file opens with those rows.
( ulimit -f 6000; "$apex" run --duration 20 --out "$dir/cut.h5" >"$dir/out.txt" 2>"$dir/err.txt" ); rc=$?
[ "$rc" -eq 1 ] || fail "HDF5 past the size limit: exit $rc, expected 1"
rows=$(sed -n 's/.*write failed after \([0-9]*\) complete rows.*/\1/p' "$dir/err.txt")
[ -n "$rows" ] && [ "$rows" -gt 0 ] || fail "HDF5 past the size limit: $(cat "$dir/err.txt")"
"$apex" telemetry "$dir/cut.h5" > "$dir/summary.txt" || fail "HDF5 past the size limit: the file does not open"
grep -q " $rows samples," "$dir/summary.txt" || fail "HDF5: $(head -1 "$dir/summary.txt"), expected $rows samples"

# --spawn's z is used: a 20 m drop onto the flat ground, landing whole.
expect 0 "" run --spawn 0,0,20,0 --duration 4 --out "$dir/drop.csv"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "pos_z_m") z = i; next }
         NR == 2 { z0 = $z } { zl = $z; if ($z != $z + 0) bad = 1 }
         END { if (z0 < 19.5 || zl > 1.0 || bad) { print "drop: z from " z0 " to " zl; exit 1 } }' "$dir/drop.csv" ||
  fail "the spawn height was not used, or the car did not land"
# A copied tree uses its own files, never the ones of the tree the binary was built in; a binary without its
# tree says which file it lacks.
mkdir -p "$dir/copy/build/headless/src"
cp "$apex" "$dir/copy/build/headless/src/apex"
( cd "$dir" && "$dir/copy/build/headless/src/apex" run --duration 0.1 >"$dir/out.txt" 2>"$dir/err.txt" ); rc=$?
[ "$rc" -eq 2 ] && grep -q "params/cars/corvette_c5.toml: cannot open file" "$dir/err.txt" ||
  fail "a binary without its tree: exit $rc, $(cat "$dir/err.txt")"
cp -r "$src/params" "$dir/copy/params"
sed -i 's/^name = .*/name = "The copy"/' "$dir/copy/params/cars/corvette_c5.toml"
( cd "$dir" && "$dir/copy/build/headless/src/apex" run --duration 0.1 >"$dir/out.txt" 2>"$dir/err.txt" ) ||
  fail "a copied tree: $(cat "$dir/err.txt")"
grep -q "^car The copy on flat" "$dir/out.txt" || fail "a copied tree read another tree's car: $(head -1 "$dir/out.txt")"

# A DISPLAY that names no X server: a clear message and exit 2, not an invisible window that never exits.
if "$apex" drive --help >/dev/null 2>&1; then
  DISPLAY=:87 WAYLAND_DISPLAY= timeout 60 "$apex" drive --frames 3 >"$dir/out.txt" 2>"$dir/err.txt"; rc=$?
  [ "$rc" -eq 2 ] || fail "drive with DISPLAY=:87 (no server): exit $rc, expected 2"
  grep -q "no X server answers at DISPLAY=:87" "$dir/err.txt" || fail "drive with no X server: $(cat "$dir/err.txt")"
  # A GL below 3.3 (Mesa told to offer 3.0): a clear message and exit 2. A driver that ignores Mesa's override
  # gives its real context, and the case cannot be made here.
  MESA_GL_VERSION_OVERRIDE=3.0 timeout 120 "$apex" drive --offscreen --frames 1 --width 64 --height 64 \
    >"$dir/out.txt" 2>"$dir/err.txt"; rc=$?
  if grep -q "context failed" "$dir/err.txt"; then
    [ "$rc" -eq 2 ] || fail "drive on GL 3.0: exit $rc, expected 2"
    grep -q "OpenGL 3.3 core context failed" "$dir/err.txt" || fail "drive on GL 3.0: $(cat "$dir/err.txt")"
  elif [ "$rc" -ne 0 ]; then
    fail "drive on GL 3.0: exit $rc without the context message: $(cat "$dir/err.txt")"
  fi
fi
echo "hardening: command line and full-disk cases pass"
