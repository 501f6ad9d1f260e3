#!/usr/bin/env bash
# Runs a command under its own X server (Xvfb), for the tests that open a window; the display is
# found as tests/app/viewer_test.sh finds it. Exit 77 (skipped) without Xvfb; otherwise the
# command's exit code.
set -u
command -v Xvfb >/dev/null || { echo "xvfb_run: needs xvfb"; exit 77; }
work=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill $xvfb 2>/dev/null; rm -rf "$work"' EXIT
# A free display, chosen by the server itself (-displayfd: it writes the number once it listens),
# so that tests starting at once never share one. Up to 20 s: a cold start reads its fonts.
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb=$!
for _ in $(seq 200); do [ -s "$work/display" ] && break; kill -0 $xvfb 2>/dev/null || break; sleep 0.1; done
[ -s "$work/display" ] || { echo "xvfb_run: Xvfb did not start"; cat "$work/xvfb.log"; exit 1; }
export DISPLAY=:$(head -1 "$work/display")
"$@"
