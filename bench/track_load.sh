#!/usr/bin/env bash
# Track load benchmark: for meshes of 100k, 1M and 5M triangles, each in its own process, the time from the
# command's start to the first physics step (import, clean-up, spawn, the car and the ground's collision pieces
# near the spawn), the time until the whole ground is collision-ready (the rest is built on a worker thread), and
# the peak memory: `apex track info FILE --collision-only` (it loads as apex run does, steps once, then waits).
#   bench/track_load.sh [BUILD_DIR]     (default build/release; needs bench and apex built there)
set -euo pipefail
build="${1:-build/release}"
dir="${TMPDIR:-/tmp}/apex_track_load"
mkdir -p "$dir"
for n in 100000 1000000 5000000; do
  f="$dir/grid_$n.glb"
  [ -f "$f" ] || "$build/bench/make_grid_mesh" "$n" "$f" >/dev/null
  echo "== $n triangles ($(du -h "$f" | cut -f1))"
  /usr/bin/time -f "  wall %e s, max RSS %M KB" "$build/src/apex" track info "$f" --collision-only |
    grep -E "triangles:|load |first step"
done
