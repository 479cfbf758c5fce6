#!/usr/bin/env bash
# apex drive in a real X window (Xvfb) driven with real key events (xdotool), as a person at the keyboard:
# holding Up for 6 s pulls the car away in the automatic (over 20 km/h; the C5 makes about 80 in 6 s, less when
# llvmpipe's frames are slow), F12 writes a screenshot, BackSpace (restart) puts the car back where it began,
# at rest, and SIGTERM ends the program cleanly with its summary line. Skipped (exit 77) when Xvfb or xdotool is not installed or the X server does not start.
set -u
apex="$1"
# shellcheck source=tests/xvfb_session.sh
. "$(dirname "$0")/xvfb_session.sh"
start_xvfb 90 119
"$apex" drive --slow --width 640 --height 360 --screenshot "$dir" > "$dir/log.txt" 2>&1 &
apid=$!
win=$(timeout 90 xdotool search --sync --name "apex:" 2>/dev/null | head -n 1)
[ -n "$win" ] || { echo "FAIL: no apex window appeared"; cat "$dir/log.txt"; exit 1; }
sleep 4  # the first frames compile shaders and build the cube map
xdotool windowfocus "$win"
sleep 1
xdotool keydown Up
sleep 6
xdotool keyup Up
xdotool key F12
sleep 2
xdotool key BackSpace  # restart: back to where the drive began, at rest
sleep 2
# stdout is a file here: its lines are written as they happen (line-buffered), not when the program ends.
grep -q "apex drive: back to the start" "$dir/log.txt" || { echo "FAIL: the restart's line not in the log yet"; exit 1; }
kill -TERM "$apid"
wait "$apid"
rc=$?
apid=""
cat "$dir/log.txt" | grep -v "^ALSA\|^AL lib"
[ "$rc" -eq 0 ] || { echo "FAIL: apex drive exited with $rc after SIGTERM"; exit 1; }
# No sound card: apex's one line says so, and libasound's own "cannot find card" lines are not printed.
if [ ! -e /proc/asound/cards ]; then
  ! grep -q "^ALSA lib" "$dir/log.txt" || { echo "FAIL: ALSA's messages printed without a sound card"; exit 1; }
fi
back=$(grep "apex drive: back to the start" "$dir/log.txt") || { echo "FAIL: BackSpace did not restart"; exit 1; }
kmh=$(echo "$back" | sed -E 's/.* at ([0-9.]+) km\/h.*/\1/')
away=$(echo "$back" | sed -E 's/.*from ([0-9.]+) m away.*/\1/')
awk -v v="$kmh" 'BEGIN { exit !(v > 20) }' || { echo "FAIL: the car did not pull away: $kmh km/h"; exit 1; }
awk -v d="$away" 'BEGIN { exit !(d > 10) }' || { echo "FAIL: only $away m from the start when restarted"; exit 1; }
line=$(grep "apex drive: ended after" "$dir/log.txt") || { echo "FAIL: no summary line"; exit 1; }
end_kmh=$(echo "$line" | sed -E 's/.* at ([0-9.]+) km\/h.*/\1/')
# Put back at rest 2 s before the end, throttle released: standing (a car still coasting would do ~40 km/h).
awk -v v="$end_kmh" 'BEGIN { exit !(v < 3) }' || { echo "FAIL: $end_kmh km/h 2 s after the restart"; exit 1; }
ls "$dir"/apex_*.png >/dev/null 2>&1 || { echo "FAIL: F12 wrote no screenshot"; exit 1; }
echo "pulled away to $kmh km/h ($away m); back to the start at rest; screenshot written"
