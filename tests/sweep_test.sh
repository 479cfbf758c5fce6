#!/bin/sh
# apex sweep over three CG heights on the steady-state circle: the lateral load transfer per g (front + rear, per
# wheel, at each run's peak) grows linearly with the CG height: equal steps within 5 %, and each step within 15 %
# of the closed form's (roll stiffness of suspension and tires in series, with the roll-gravity couple; see
# docs/analysis.md). Measured: the simulated step is 8 % above the closed form's (487 vs 451 N/g) while each case's
# transfer matches within 2 %: the closed form's derivative in h leaves out how the ride height and the tires'
# camber-driven overturning couples change with h.
set -e
apex="$1"
src="$2"
out="${TMPDIR:-/tmp}/apex_sweep_$$.csv"
"$apex" sweep "$src/scenarios/steady_state_circle.toml" --set chassis.cg_height_m=0.40,0.45,0.50 --out "$out" > /dev/null
awk -F, '
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
  ay = $col["peak_window_ay_g"]
  t[NR - 1] = ($col["front_lateral_transfer_per_wheel_N"] + $col["rear_lateral_transfer_per_wheel_N"]) / ay
  c[NR - 1] = ($col["front_lateral_transfer__closed_form_N"] + $col["rear_lateral_transfer__closed_form_N"]) / ay
}
END {
  d1 = t[2] - t[1]; d2 = t[3] - t[2]; c1 = c[2] - c[1]
  printf "transfer per g: %.0f %.0f %.0f N (steps %.0f, %.0f; closed form step %.0f)\n", t[1], t[2], t[3], d1, d2, c1
  if (NR != 4) { print "expected 3 cases"; exit 1 }
  if (d1 <= 0 || d2 <= 0) { print "transfer does not grow with CG height"; exit 1 }
  r = d2 / d1; if (r < 0.95 || r > 1.05) { print "not linear"; exit 1 }
  q = d1 / c1; if (q < 0.95 || q > 1.15) { print "step differs from the closed form"; exit 1 }
}' "$out"
rm -f "$out"
