#!/bin/sh
# Contract: `apex race --record F` writes a replay that `apex replay F --verify` re-simulates with no divergence
# (exit 0), from the start and from a later keyframe (--from); `apex replay F --out DIR` writes every car's
# telemetry of the re-simulation, identical row for row to what the race itself wrote (plus the last step, which
# the race does not write); `apex drive --replay F` plays it back offscreen (when built with the window);
# `apex replay F` describes it; a copy cut short is still read, says where it was cut,
# and verifies up to there (exit 1: the file is not whole); a file that is not a replay, or a directory, exits 2.
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; cat "$dir/out.txt" 2>/dev/null; exit 1; }

"$apex" race --opponents 2 --laps 1 --hz 60 --record "$dir/r.apexreplay" --results "$dir/results.csv" --out "$dir/race" \
  >"$dir/out.txt" 2>&1 || fail "apex race --record exited $?"
grep -q "^replay: $dir/r.apexreplay" "$dir/out.txt" || fail "race does not name its replay"

"$apex" replay "$dir/r.apexreplay" >"$dir/out.txt" 2>&1 || fail "apex replay exited $?"
grep -q "^field: 3 cars" "$dir/out.txt" || fail "replay info lacks the field"
grep -q "^ended: finished" "$dir/out.txt" || fail "replay info lacks how the race ended"

"$apex" replay "$dir/r.apexreplay" --verify >"$dir/out.txt" 2>&1 || fail "apex replay --verify exited $?"
grep -q "^verify: no divergence" "$dir/out.txt" || fail "verify did not report no divergence"

"$apex" replay "$dir/r.apexreplay" --verify --from 30.5 >"$dir/out.txt" 2>&1 || fail "--verify --from 30.5 exited $?"
grep -q "^verify: from keyframe 30 (30.000 s)" "$dir/out.txt" || fail "--from 30.5 did not start at the keyframe at 30 s"
grep -q "^verify: no divergence" "$dir/out.txt" || fail "verify --from 30.5 did not report no divergence"

"$apex" replay "$dir/r.apexreplay" --out "$dir/replayed" >"$dir/out.txt" 2>&1 || fail "apex replay --out exited $?"
grep -q "^verify: no divergence" "$dir/out.txt" || fail "--out did not verify"
for car in corvette_c5-1 corvette_c5-2 corvette_c5-3; do
  rows=$(wc -l <"$dir/race/$car.csv")
  [ "$rows" -gt 1000 ] || fail "$car: the race wrote only $rows telemetry rows"
  [ "$(wc -l <"$dir/replayed/$car.csv")" -eq $((rows + 1)) ] || fail "$car: the replay's telemetry is not one row longer"
  head -n "$rows" "$dir/replayed/$car.csv" | cmp -s - "$dir/race/$car.csv" || fail "$car: the replay's telemetry differs"
done

size=$(stat -c %s "$dir/r.apexreplay")
head -c $((size / 3)) "$dir/r.apexreplay" >"$dir/cut.apexreplay"
"$apex" replay "$dir/cut.apexreplay" --verify >"$dir/out.txt" 2>&1; rc=$?
[ "$rc" -eq 1 ] || fail "verify of a cut file exited $rc, expected 1 (what was read matched, the file is not whole)"
grep -q "cut.apexreplay: cut at byte [0-9]* (chunk [0-9]*): read up to [0-9.]* s" "$dir/out.txt" ||
  fail "a cut file does not say where it ends"
grep -q "^verify: no divergence" "$dir/out.txt" || fail "a cut file did not verify"

# With the window built: apex drive --replay plays a (cut, so short) recording back offscreen to its end.
if "$apex" drive --help >/dev/null 2>&1; then
  head -c 16000 "$dir/r.apexreplay" >"$dir/short.apexreplay"
  SDL_VIDEODRIVER=offscreen XDG_DATA_HOME="$dir/xdg" timeout 120 "$apex" drive --offscreen --frames 150 --slow \
    --width 160 --height 90 --replay "$dir/short.apexreplay" --replay-car 2 >"$dir/out.txt" 2>&1 ||
    fail "apex drive --replay exited $?"
  grep -q "^apex drive: playing back" "$dir/out.txt" || fail "drive --replay did not play back"
  grep -q "^apex drive: the replay ends at" "$dir/out.txt" || fail "drive --replay did not reach the replay's end"
  [ ! -e "$dir/xdg" ] || fail "drive --replay recorded a replay of the replay"
  # --lap and --from: playback starts there; a lap the car does not have, or a time past the end, exits 2 with a
  # message before any window opens.
  SDL_VIDEODRIVER=offscreen XDG_DATA_HOME="$dir/xdg" timeout 120 "$apex" drive --offscreen --frames 2 --slow \
    --width 160 --height 90 --replay "$dir/r.apexreplay" --lap 2 --camera trackside >"$dir/out.txt" 2>&1 ||
    fail "apex drive --replay --lap 2 exited $?"
  grep -q "^apex drive: playing back .* from [1-9][0-9.]* s" "$dir/out.txt" || fail "--lap 2 did not start later"
  SDL_VIDEODRIVER=offscreen timeout 60 "$apex" drive --offscreen --frames 1 --replay "$dir/r.apexreplay" \
    --from 99999 >"$dir/out.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "--from past the end exited $rc, expected 2"
  grep -q "is past the recording's end" "$dir/out.txt" || fail "no message for --from past the end"
  SDL_VIDEODRIVER=offscreen timeout 60 "$apex" drive --offscreen --frames 1 --replay "$dir/r.apexreplay" \
    --lap 40 >"$dir/out.txt" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "--lap 40 exited $rc, expected 2"
  grep -q "starts [0-9]* laps in the recording, not 40" "$dir/out.txt" || fail "no message for a lap it does not have"
fi

echo "not a replay" >"$dir/bad.apexreplay"
"$apex" replay "$dir/bad.apexreplay" >"$dir/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "a file that is not a replay exited $rc, expected 2"
grep -q "not an apex replay" "$dir/out.txt" || fail "no message for a file that is not a replay"
# A directory given as the replay: one line and exit 2 (reading it had thrown from inside libstdc++: terminate).
mkdir "$dir/folder.apexreplay"
"$apex" replay "$dir/folder.apexreplay" >"$dir/out.txt" 2>&1
rc=$?
[ "$rc" -eq 2 ] || fail "a directory as the replay exited $rc, expected 2"
grep -q "folder.apexreplay: cannot read it: it is a directory" "$dir/out.txt" || fail "no message for a directory"
echo "ok"
