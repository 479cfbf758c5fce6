#!/bin/sh
# apex telemetry: per-channel statistics, and laps cut where the car passes its start again. A synthetic CSV of
# three laps of a 100 m radius circle at 10 s each (then 2 s more): three laps of 10 s, speed statistics exact.
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
awk 'BEGIN { print "time_s,pos_x_m,pos_y_m,speed_m_per_s"; pi = atan2(0, -1)
  for (i = 0; i <= 3200; i++) { t = i / 100; a = 2 * pi * t / 10
    printf "%.2f,%.6f,%.6f,%.6f\n", t, 100 * sin(a), 100 * (1 - cos(a)), 20 + (i % 2) }}' > "$dir/laps.csv"
"$apex" telemetry "$dir/laps.csv" > "$dir/out.txt" || { echo "apex telemetry failed"; exit 1; }
grep -q "^laps.csv\|4 channels, 3201 samples" "$dir/out.txt" || { echo "header line"; cat "$dir/out.txt"; exit 1; }
grep -q "^  speed_m_per_s  *3201  *20  *21  *20.5" "$dir/out.txt" || { echo "speed statistics"; cat "$dir/out.txt"; exit 1; }
for k in 1 2 3; do
  grep -q "^lap $k: 10.000 s" "$dir/out.txt" || { echo "lap $k"; cat "$dir/out.txt"; exit 1; }
done
! grep -q "^lap 4" "$dir/out.txt" || { echo "a partial fourth lap was counted"; exit 1; }
