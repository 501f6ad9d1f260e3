#!/usr/bin/env bash
# Runs a command under its own X server (Xvfb), for the tests that open a window. Exit 77
# (skipped) without Xvfb; otherwise the command's exit code.
set -u
command -v Xvfb >/dev/null && command -v xdpyinfo >/dev/null || { echo "xvfb_run: needs xvfb and x11-utils"; exit 77; }
work=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
# Each test its own display, named: a server given a number takes its lock file (/tmp/.X<n>-lock)
# atomically before it opens a socket, and exits if another holds it. (A server left to choose with
# -displayfd probes the numbers below its own by opening and unlinking their socket files: a test
# starting beside a running one took that one's socket away, and its next client found no display.)
# Up to 20 s a server: a cold start reads its fonts.
started=""
for offset in $(seq 0 39); do
  display=$(( 100 + ($$ + offset * 7) % 800 ))
  # -noreset: by default the server resets when its last client leaves, and a client connecting
  # meanwhile finds no display (seen in CI between two windows of one test).
  Xvfb ":$display" -screen 0 1280x1024x24 -nolisten tcp -noreset >"$work/xvfb.log" 2>&1 &
  xvfb=$!
  for _ in $(seq 200); do
    kill -0 $xvfb 2>/dev/null || break
    # Ours only if our server holds the lock: a client can reach another test's server on this
    # number while ours is still on its way out (seen in CI: the other test ended, and with it the
    # display this one was using).
    if DISPLAY=":$display" xdpyinfo >/dev/null 2>&1; then
      [ "$(tr -d ' \n' <"/tmp/.X$display-lock" 2>/dev/null)" = "$xvfb" ] && started=$display
      break
    fi
    sleep 0.1
  done
  [ -n "$started" ] && break
  kill $xvfb 2>/dev/null; wait $xvfb 2>/dev/null; xvfb=""
done
[ -n "$started" ] || { echo "xvfb_run: no X server started"; cat "$work/xvfb.log"; exit 1; }
export DISPLAY=":$started"
"$@"
