#!/bin/sh
# Contract of `apex telemetry FILE --to X.ld` on bad input and failed writes: one line on stderr naming the file
# and the reason; exit 2 for bad input (a missing file, no time_s, uneven times, an output that cannot be created)
# and 1 for a write that failed (a full device, a file size limit); never a crash, and never a half .ld file: the
# previous file stays as it was and no temporary is left.
set -u
apex="$1"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# expect CODE TEXT ARGS...: apex ARGS exits CODE with one line on stderr that contains TEXT.
expect() {
  code="$1"
  text="$2"
  shift 2
  "$apex" "$@" >"$dir/out.txt" 2>"$dir/err.txt"
  rc=$?
  [ "$rc" -eq "$code" ] || fail "apex $*: exit $rc, expected $code ($(head -c 300 "$dir/err.txt"))"
  grep -qF -- "$text" "$dir/err.txt" || fail "apex $*: stderr lacks '$text': $(head -c 300 "$dir/err.txt")"
  [ "$(wc -l < "$dir/err.txt")" -eq 1 ] || fail "apex $*: not one line: $(cat "$dir/err.txt")"
}

# 20 s at 1 kHz, two channels (the .ld is 171 kB): even times; the same at 30 Hz from 250 Hz steps: uneven.
awk 'BEGIN { print "time_s,speed_m_per_s,gear"
  for (i = 0; i < 20000; i++) printf "%.3f,%.6f,%d\n", i / 1000, 20 + sin(i / 100), 1 + int(i / 5000) }' > "$dir/even.csv"
awk 'BEGIN { print "time_s,speed_m_per_s"; next_t = 0
  for (i = 0; i < 500; i++) { t = i * 0.004; if (t >= next_t - 1e-9) { printf "%.3f,%.3f\n", t, t; next_t += 1 / 30 } } }' > "$dir/uneven.csv"
printf 'speed_m_per_s,gear\n1,2\n3,4\n' > "$dir/notime.csv"

"$apex" telemetry "$dir/even.csv" --to "$dir/even.ld" --venue "Apex Park" > "$dir/out.txt" || fail "even.csv: exit $?"
grep -q "even.ld: 2 channels, 20000 samples at 1000 Hz" "$dir/out.txt" || fail "summary line: $(cat "$dir/out.txt")"
[ "$(head -c 1 "$dir/even.ld" | od -An -tu1 | tr -d ' ')" = 64 ] || fail "even.ld does not start with the 0x40 marker"

expect 2 "$dir/missing.csv: cannot open file" telemetry "$dir/missing.csv" --to "$dir/m.ld"
expect 2 "$dir/notime.csv: no time_s channel" telemetry "$dir/notime.csv" --to "$dir/n.ld"
expect 2 "time_s: samples are not evenly spaced" telemetry "$dir/uneven.csv" --to "$dir/u.ld"
grep -qF -- "--rate HZ" "$dir/err.txt" || fail "uneven times: the message does not say --rate"
expect 2 "/nonexistent/x.ld: cannot create the file there: No such file or directory" \
  telemetry "$dir/even.csv" --to /nonexistent/x.ld
expect 2 "$dir: is a directory" telemetry "$dir/even.csv" --to "$dir"
expect 2 "--channels: nosuch: no such channel" telemetry "$dir/even.csv" --to "$dir/c.ld" --channels nosuch
"$apex" telemetry "$dir/even.csv" --rate 50 >/dev/null 2>"$dir/err.txt"; rc=$?
[ "$rc" -eq 2 ] && grep -q -- "--rate requires --to" "$dir/err.txt" || fail "--rate without --to: exit $rc, $(cat "$dir/err.txt")"
[ ! -e "$dir/m.ld" ] && [ ! -e "$dir/n.ld" ] && [ ! -e "$dir/u.ld" ] && [ ! -e "$dir/c.ld" ] || fail "a file after bad input"

# Resampled, the uneven file converts.
"$apex" telemetry "$dir/uneven.csv" --to "$dir/u.ld" --rate 30 > "$dir/out.txt" || fail "--rate 30: exit $?"
grep -q "u.ld: 1 channels, 60 samples at 30 Hz .*resampled" "$dir/out.txt" || fail "--rate 30: $(cat "$dir/out.txt")"

if [ -w /dev/full ]; then
  expect 1 "/dev/full: write failed: No space left on device" telemetry "$dir/even.csv" --to /dev/full
fi

# A file size limit (64 blocks: 32 or 64 kB) cuts the write: exit 1, the previous file intact, no temporary.
echo "the previous file" > "$dir/old.ld"
( ulimit -f 64; "$apex" telemetry "$dir/even.csv" --to "$dir/old.ld" >"$dir/out.txt" 2>"$dir/err.txt" ); rc=$?
[ "$rc" -eq 1 ] || fail "size limit: exit $rc, expected 1 ($(cat "$dir/err.txt"))"
grep -qF "$dir/old.ld: write failed: File too large" "$dir/err.txt" || fail "size limit: $(cat "$dir/err.txt")"
[ "$(cat "$dir/old.ld")" = "the previous file" ] || fail "size limit: the previous file was changed"
! ls "$dir" | grep -q '\.tmp\.' || fail "size limit: a temporary left behind: $(ls "$dir")"
# A text field longer than the .ld holds is the option's error, before anything is written.
long=$(printf 'v%.0s' $(seq 1 80))
"$apex" telemetry "$dir/even.csv" --to "$dir/long.ld" --vehicle "$long" >"$dir/out.txt" 2>"$dir/err.txt"; rc=$?
[ "$rc" -eq 2 ] || fail "long --vehicle: exit $rc, expected 2"
grep -q "^--vehicle: \"v*\" is 80 characters; the .ld field holds 63" "$dir/err.txt" || fail "long --vehicle: $(cat "$dir/err.txt")"
[ ! -e "$dir/long.ld" ] || fail "long --vehicle: a file was written"
exit 0
