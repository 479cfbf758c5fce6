#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test through CTest.
set -euo pipefail
cd "$(dirname "$0")"
source scripts/deps.sh test
cmake --preset headless >/dev/null
cmake --build --preset headless -j"$(nproc)"
ctest --preset headless -j"$(nproc)" "$@"
