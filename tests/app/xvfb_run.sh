#!/usr/bin/env bash
# Runs a command under its own X server (Xvfb) on a free display, for the tests that open a
# window. Exit 77 (skipped) without Xvfb; otherwise the command's exit code.
set -u
command -v Xvfb >/dev/null || { echo "xvfb_run: needs xvfb"; exit 77; }
log=$(mktemp)
xvfb=""
trap '[ -n "$xvfb" ] && kill $xvfb 2>/dev/null; rm -f "$log"' EXIT
# A free display number (as viewer_test.sh finds one); another test may take it between the
# check and the start, so a server that dies at once is retried on the next number.
for n in $(seq 90 140); do
  [ -e /tmp/.X11-unix/X$n ] || [ -e /tmp/.X$n-lock ] && continue
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >"$log" 2>&1 &
  xvfb=$!
  # Up to 20 s: the first start on a cold machine reads its fonts.
  for _ in $(seq 200); do
    [ -e /tmp/.X11-unix/X$n ] && break
    kill -0 $xvfb 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 $xvfb 2>/dev/null && [ -e /tmp/.X11-unix/X$n ]; then
    export DISPLAY=:$n
    "$@"
    exit $?
  fi
  xvfb=""
done
echo "xvfb_run: no X server started"; cat "$log"; exit 1
