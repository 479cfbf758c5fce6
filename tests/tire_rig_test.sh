#!/bin/sh
# apex tire, the single-tire rig, as a user runs it on a .tir and on a tire TOML: --info names the version and the
# closed-form cornering stiffness (931 N/deg for the sample tyre at FNOMIN), a point prints Fx Fy Mz My Mx in the
# file's ISO-W signs, a right-side mounting mirrors Fy, --combined prints the 7 x 201-point envelope, a pressure
# outside the file's range and a pressure on a '89 tire exit 2 with the reason, and the '89 pure curve equals the
# formula with camber (-8664.96 N at 6 kN, -8 deg, 2 deg: the case). Inputs beyond the .tir's fit ranges
# (which the Magic Formula holds at their limits) are said: --info lists the ranges, a point outside one says which
# and at what value its forces are, and a sweep says it on stderr, the CSV left a table.
set -e
apex="$1"
src="$2"
fail() { echo "FAIL: $*"; exit 1; }
tir="$src/tests/data/sample_mf61.tir"
"$apex" tire "$tir" --info | grep -q "model: MF 6.1 (FITTYP 61), tyre side left" || fail "--info version"
"$apex" tire "$tir" --info | grep -q "(-931.2 N/deg)" || fail "--info cornering stiffness"
left=$("$apex" tire "$tir" --load-N 4000 --slip-angle-deg 3)
echo "$left" | grep -q "Fy -.* N, Mz .* N m, My -.* N m, Mx .* N m" || fail "point line: $left"
fy_l=$("$apex" tire "$tir" --load-N 4000 --slip-angle-deg -3 | sed 's/.*Fy \([-0-9.]*\) N.*/\1/')
fy_r=$("$apex" tire "$tir" --load-N 4000 --slip-angle-deg 3 --side right | sed 's/.*Fy \([-0-9.]*\) N.*/\1/')
awk -v l="$fy_l" -v r="$fy_r" 'BEGIN { d = l + r; if (d < -0.01 || d > 0.01) exit 1 }' || fail "mirror: $fy_l vs $fy_r"
n=$("$apex" tire "$tir" --combined | wc -l)
[ "$n" -eq 1408 ] || fail "--combined lines: $n"
if "$apex" tire "$tir" --pressure-kPa 500 2> /tmp/apex_rig_$$.txt; then fail "pressure out of range accepted"; fi
grep -q "outside the .tir's valid range \[170, 230\] kPa" /tmp/apex_rig_$$.txt || fail "pressure message"
if "$apex" tire "$src/params/tires/report_2010.toml" --pressure-kPa 200 2> /tmp/apex_rig_$$.txt; then fail "pressure on '89"; fi
grep -q "needs a Magic Formula tire" /tmp/apex_rig_$$.txt || fail "'89 pressure message"
"$apex" tire "$tir" --info | grep -q "fit ranges (inputs beyond are held at the limit): load 0 to 10000 N, slip ratio -1 to 1, slip angle -28.6479 to 28.6479 deg" \
  || fail "--info fit ranges"
out=$("$apex" tire "$tir" --load-N 20000 --slip-angle-deg 3)
echo "$out" | grep -q "note: load 20000 N is outside the file's fit range \[0, 10000\] N: the forces are those at 10000 N" \
  || fail "load beyond FZMAX: $out"
"$apex" tire "$tir" --sweep slip-ratio --camber-deg 20 2> /tmp/apex_rig_$$.txt | head -1 | grep -q "^fz_N," || fail "sweep CSV"
grep -q "note: inclination (the file's ISO-W) -20 deg is outside" /tmp/apex_rig_$$.txt || fail "sweep's note on stderr"
if "$apex" tire "$tir" --info --combined 2> /tmp/apex_rig_$$.txt; then fail "--info with --combined accepted"; fi
grep -q "excludes" /tmp/apex_rig_$$.txt || fail "--info --combined message: $(cat /tmp/apex_rig_$$.txt)"
rm -f /tmp/apex_rig_$$.txt
"$apex" tire "$src/params/tires/report_2010.toml" --load-N 6000 --slip-angle-deg -8 --camber-deg 2 | grep -q "Fy -8664.96 N" \
  || fail "'89 pure curve with camber"
echo "tire rig: ok"
