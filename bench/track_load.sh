#!/usr/bin/env bash
# Track load benchmark: time and peak memory to import a mesh of 100k, 1M and 5M triangles and make it
# collision-ready (apex track info does import, clean-up, spawn and the ODE trimesh build, and reports both).
#   bench/track_load.sh [BUILD_DIR]     (default build/release; needs bench and apex built there)
set -euo pipefail
build="${1:-build/release}"
dir="${TMPDIR:-/tmp}/apex_track_load"
mkdir -p "$dir"
for n in 100000 1000000 5000000; do
  f="$dir/grid_$n.glb"
  [ -f "$f" ] || "$build/bench/make_grid_mesh" "$n" "$f" >/dev/null
  echo "== $n triangles ($(du -h "$f" | cut -f1))"
  /usr/bin/time -f "  wall %e s, max RSS %M KB" "$build/src/apex" track info "$f" | grep -E "triangles:|load "
done
