#!/usr/bin/env bash
# The main job: installs what is missing, builds (release) and runs apex. Until the renderer lands this is the
# headless demo: a 0-100 km/h launch, braking to rest and a skidpad lap of the default car (Corvette C5).
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
if [ -z "${DISPLAY:-}" ]; then
  echo "apex: no display (DISPLAY is unset); running the headless demo instead of the driving window."
else
  echo "apex: the driving window (apex drive) is not built yet; running the headless demo."
fi
exec ./build/release/src/apex demo "$@"
