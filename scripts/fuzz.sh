#!/usr/bin/env bash
# Fuzzes every loader (tests/fuzz/fuzz_target.cpp) with libFuzzer, ASan and UBSan for SECONDS each (default 30):
#   scripts/fuzz.sh [SECONDS] [TARGET ...]
# Builds the fuzz preset (clang), seeds each target from the shipped files of its kind plus tests/corpus/TARGET/
# (the regression inputs: every earlier finding), first replays that regression corpus, then fuzzes. A finding
# (crash, sanitizer report, leak, timeout) stops with its input saved as build/fuzz/findings/TARGET-crash-...; add
# it to tests/corpus/TARGET/ with the fix. Exit 1 on any finding. Hours per target: docs/reliability.md.
# APEX_FUZZ_RUNS=N (CI): a fixed seed and at most N inputs per target, so a run explores the same inputs on every
# machine (a slower one a prefix of them) and CI cannot fail by chance.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
all=(car tire tir inputs scenario surfaces keyboard wheel sidecar telemetry mesh udp rules replay heightmap)
targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=("${all[@]}")
source scripts/deps.sh fuzz
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" >/dev/null
out=build/fuzz
mkdir -p "$out/findings"
# Leaks inside third-party libraries only (each one explained in the file).
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0"
# Undefined behaviour is a finding like a crash: without this UBSan prints its report and the run goes on (three
# float-to-int conversions of NaN or 6e105 went unnoticed through a whole campaign that way).
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"

# seed TARGET: the shipped files of the target's kind (the mesh target's first byte picks the format).
seed() {
  local t="$1" d="$out/seeds/$1"
  rm -rf "$d" && mkdir -p "$d"
  case "$t" in
    car) cp params/cars/*.toml "$d/" ;;
    tire) cp params/tires/*.toml "$d/" ;;
    tir) cp params/tires/*.tir tests/data/*.tir "$d/" ;;
    inputs) cp scenarios/timed_inputs_keyframes.toml "$d/" ;;
    scenario) cp scenarios/*.toml "$d/" ;;
    surfaces) cp params/surfaces.toml "$d/" ;;
    keyboard) cp params/input/keyboard.toml "$d/" ;;
    wheel) cp params/input/wheel.toml "$d/" ;;
    sidecar) find tracks -name '*.toml' -exec cp {} "$d/" \; ;;
    telemetry) ;;  # tests/corpus/telemetry holds a short CSV from apex run
    mesh) ;;  # tests/corpus/mesh holds small seeds of each format
    udp) cp params/telemetry/udp.toml "$d/" ;;
    rules) cp params/rules/*.toml "$d/" ;;
    replay) ;;  # tests/corpus/replay holds the first 60 KB of a recorded race
    heightmap) ;;  # tests/corpus/heightmap holds small 16- and 8-bit grey PNGs (the shipped map is 700 KB)
  esac
}

status=0
for t in "${targets[@]}"; do
  seed "$t"
  mkdir -p "tests/corpus/$t" "$out/work/$t"
  bin="$out/tests/fuzz/fuzz_$t"
  flags=(-timeout=10 -rss_limit_mb=2048 -max_len=65536 -artifact_prefix="$out/findings/$t-")
  [ -z "${APEX_FUZZ_RUNS:-}" ] || flags+=(-seed=1 -runs="$APEX_FUZZ_RUNS")
  # The regression corpus first: every input must pass as it is.
  if compgen -G "tests/corpus/$t/*" >/dev/null; then
    "$bin" "${flags[@]}" -runs=0 "tests/corpus/$t" >"$out/findings/$t-regression.log" 2>&1 ||
      { echo "fuzz $t: a regression input fails (see $out/findings/$t-regression.log)"; status=1; continue; }
  fi
  if "$bin" "${flags[@]}" -max_total_time="$seconds" -print_final_stats=1 "$out/work/$t" "$out/seeds/$t" \
       "tests/corpus/$t" >"$out/findings/$t.log" 2>&1; then
    echo "fuzz $t: ${seconds} s, $(grep -o 'stat::number_of_executed_units: [0-9]*' "$out/findings/$t.log" |
      grep -o '[0-9]*$') runs, no finding"
  else
    echo "fuzz $t: FINDING (see $out/findings/$t.log)"
    status=1
  fi
done
exit "$status"
