#!/bin/sh
# apex validate runs the standard maneuvers and writes the Markdown table with every published figure's row.
set -e
apex="$1"
out="${TMPDIR:-/tmp}/apex_validate_$$.md"
"$apex" validate --hz 120 --out "$out" > /dev/null
for row in "0-60 mph" "quarter mile" "top speed" "60-0 mph" "skidpad" "longitudinal transfer" "lateral transfer" "coast-down"; do
  grep -q "^| $row\|^| .*$row" "$out" || { echo "missing row: $row"; exit 1; }
done
rm -f "$out"
