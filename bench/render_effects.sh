#!/usr/bin/env bash
# Frame time per effect at 1280x720: all effects on, each one off in turn, all off, and the slow preset.
# Rows use anisotropy = 1 (under llvmpipe anisotropic filtering alone costs several times a frame; it has its
# own row), so the effects' costs are visible.
# Offscreen (SDL offscreen driver: EGL, Mesa llvmpipe without a GPU), glFinish after every frame, the mean over
# frames 10..N-1 (the first frames build the cube map and compile shaders). Usage:
#   bench/render_effects.sh [BUILD_DIR] [FRAMES]     (default build/release, 30)
set -euo pipefail
renderer=unknown
build="${1:-build/release}"
frames="${2:-30}"
apex="$build/src/apex"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run() {  # name, settings lines...
  local name="$1"; shift
  { [[ "$*" == *anisotropy* ]] || echo "anisotropy = 1"; printf '%s\n' "$@"; } > "$tmp/s.toml"
  local out
  out=$(SDL_VIDEODRIVER=offscreen "$apex" drive --offscreen --bench --frames "$frames" --width 1280 --height 720 \
        --no-vsync --settings "$tmp/s.toml" --speed-kmh 100 --throttle 0.5 2>&1 | grep "mean" || true)
  printf '| %-22s | %s | %s |\n' "$name" "$(echo "$out" | sed -E 's/.*median ([0-9.]+) ms.*/\1/')" \
    "$(echo "$out" | sed -E 's/.*min ([0-9.]+) ms.*/\1/')"
  renderer=$(echo "$out" | sed -E 's/.*[0-9]x[0-9]+ \((.*)\), mean.*/\1/')
}
echo "| settings               | median ms | min ms |"
echo "|------------------------|-----------|--------|"
run "all effects on"
run "shadows off" "shadows = false"
run "normal mapping off" "normal_mapping = false"
run "reflections off" "reflections = false"
run "bloom off" "bloom = false"
run "motion blur off" "motion_blur = false"
run "sky scattering off" "sky_scattering = false"
run "all off" "shadows = false" "normal_mapping = false" "reflections = false" "bloom = false" \
    "motion_blur = false" "sky_scattering = false"
run "slow preset" 'preset = "slow"'
run "all on, anisotropy 8" "anisotropy = 8"
echo "renderer: $renderer; $(nproc) cores; $(lscpu | sed -n 's/^Model name: *//p')"
