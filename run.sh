#!/usr/bin/env bash
# The main job: installs what is missing, builds (release) and runs apex: the driving window (apex drive) when
# there is a display; otherwise the headless demo (a 0-100 km/h launch, braking to rest, a skidpad lap and a lap
# of the default circuit by the driver model).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/release/src/apex drive "$@"
fi
./build/release/src/apex drive || true   # says there is no display (exit 2)
echo "apex: running the headless demo instead of the driving window."
exec ./build/release/src/apex demo "$@"
