#!/usr/bin/env bash
# apex drive --replay in a real X window (Xvfb) driven with real key events (xdotool), as a person watching a race
# again: Right twice jumps 10 s on, PageUp to the start of the followed car's next lap, Space pauses, "-" slows
# down, "." follows the next car, F12 writes a screenshot; each seek and car change says where the playback is.
# Skipped (exit 77) when Xvfb or xdotool is not installed or the X server does not start.
set -u
apex="$1"
# shellcheck source=tests/xvfb_session.sh
. "$(dirname "$0")/xvfb_session.sh"
fail() { echo "FAIL: $*"; grep -v "^ALSA\|^AL lib" "$dir/log.txt"; exit 1; }
"$apex" race --opponents 1 --laps 1 --hz 60 --record "$dir/r.apexreplay" --results "$dir/results.csv" \
  --database "$dir/laps.sqlite" >"$dir/log.txt" 2>&1 || fail "apex race --record exited $?"
start_xvfb 120 149
"$apex" drive --slow --width 640 --height 360 --screenshot "$dir" --replay "$dir/r.apexreplay" > "$dir/log.txt" 2>&1 &
apid=$!
win=$(timeout 90 xdotool search --sync --name "apex:" 2>/dev/null | head -n 1)
[ -n "$win" ] || fail "no apex window appeared"
sleep 4  # the first frames compile shaders and build the cube map
xdotool windowfocus "$win"
sleep 1
for k in Right Right Prior space minus period F12; do xdotool key "$k"; sleep 1; done
sleep 2
kill -TERM "$apid"
wait "$apid"
rc=$?
apid=""
[ "$rc" -eq 0 ] || fail "apex drive exited with $rc after SIGTERM"
grep -c "^apex drive: replay at" "$dir/log.txt" | grep -q "^4$" || fail "not four seeks and car changes reported"
# The two jumps of 5 s from near the start, then the next lap: lap 2 of the leader, about 100 s in.
sed -n 's/^apex drive: replay at \([0-9.]*\) s (lap \([0-9]*\)).*/\1 \2/p' "$dir/log.txt" >"$dir/seeks.txt"
awk 'NR == 1 && ($1 < 5 || $1 > 12) { exit 1 } NR == 2 && ($1 < 10 || $1 > 17) { exit 1 }
     NR == 3 && ($1 < 60 || $2 != 2) { exit 1 }' "$dir/seeks.txt" || fail "the seeks went elsewhere: $(cat "$dir/seeks.txt")"
grep -q "^apex drive: replay at .* following car 1 " "$dir/log.txt" || fail "\".\" did not follow car 1"
ls "$dir"/apex_*.png >/dev/null 2>&1 || fail "F12 wrote no screenshot"
grep "^apex drive: replay at" "$dir/log.txt"
