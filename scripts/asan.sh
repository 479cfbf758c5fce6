#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset: Debug assertions at
# -O1, every CTest timeout scaled by 6; leak suppressions for third-party libraries only, tests/sanitizer/lsan.supp).
#   scripts/asan.sh [CTEST ARGS...]     e.g. scripts/asan.sh -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh test
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$(nproc)" >/dev/null
ctest --preset asan -j"$(nproc)" "$@"
