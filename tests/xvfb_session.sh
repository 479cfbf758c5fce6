# shellcheck shell=bash
# Sourced by the tests that run apex in a real X window (Xvfb) driven by key events (xdotool):
#   . "$(dirname "$0")/xvfb_session.sh"
# Sourcing it skips the test (exit 77) when Xvfb or xdotool is not installed, makes the scratch folder $dir and
# installs the EXIT trap that ends the program under test (the test sets $apid to its pid, and back to "" once it
# has waited for it), then the X server, and removes $dir.
# start_xvfb FIRST LAST starts Xvfb on the first free display number from FIRST to LAST, waits until it takes
# clients (up to 10 s) and exports DISPLAY; a number another server took meanwhile makes it try the next one.
# Skipped (exit 77) when no number is free or the server does not start.
if ! command -v Xvfb >/dev/null || ! command -v xdotool >/dev/null; then
  echo "Xvfb or xdotool not installed: skipped"
  exit 77
fi
dir=$(mktemp -d)
xpid="" apid=""
xvfb_session_cleanup() {
  [ -n "$apid" ] && kill "$apid" 2>/dev/null
  [ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
  rm -rf "$dir"
}
trap xvfb_session_cleanup EXIT

start_xvfb() {
  local n
  for n in $(seq "$1" "$2"); do
    [ -e "/tmp/.X$n-lock" ] && continue
    Xvfb ":$n" -screen 0 1024x600x24 -nolisten tcp >/dev/null 2>&1 &
    xpid=$!
    for _ in $(seq 50); do
      kill -0 "$xpid" 2>/dev/null || break  # exited: the number was taken after all, or Xvfb cannot start
      if DISPLAY=":$n" xdotool getdisplaygeometry >/dev/null 2>&1; then
        export DISPLAY=":$n"
        return 0
      fi
      sleep 0.2
    done
    kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
    xpid=""
    [ -e "/tmp/.X$n-lock" ] || { echo "Xvfb did not start on :$n: skipped"; exit 77; }
  done
  echo "no free X display number from :$1 to :$2: skipped"
  exit 77
}
