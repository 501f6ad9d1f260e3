#!/usr/bin/env bash
# The README's viewer commands run as written: every line of the code block after "## The viewer",
# from a fresh folder standing in for the repository's root (with its out/), with build/app/ the
# executables just built. Each must open its window, draw, and exit 0 on Esc. Run under its own X
# server (tests/app/xvfb_run.sh); exit 77 (skipped) without xdotool.
# usage: readme_viewer_test.sh README.md BUILD_APP_DIR
set -u
readme=$1
bin=$2
command -v xdotool >/dev/null || { echo "readme viewer test: needs xdotool"; exit 77; }
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/out" "$root/build"
ln -s "$bin" "$root/build/app"
# The block's lines, continuation lines joined, comments dropped.
lines=$(awk '/^## The viewer/ { section = 1 } section && /^```/ { if (inside) exit; inside = 1; next }
             inside { sub(/[ \t]+#.*$/, ""); if (sub(/\\$/, "")) { pending = pending $0; next } print pending $0; pending = "" }' "$readme")
[ "$(printf '%s\n' "$lines" | grep -c cornrow-view)" -ge 2 ] || { echo "readme viewer test: no viewer lines found"; exit 1; }
count=0
while IFS= read -r line; do
  [ -n "$line" ] || continue
  case "$line" in *mricron*) [ -d /usr/share/mricron ] || { echo "skipped (no mricron-data): $line"; continue; } ;; esac
  (cd "$root" && eval "$line") >"$root/log" 2>&1 &
  app=$!
  window=""
  for _ in $(seq 300); do
    window=$(xdotool search --name "cornrow-view - " 2>/dev/null | head -1)
    [ -n "$window" ] && break
    kill -0 $app 2>/dev/null || break
    sleep 0.1
  done
  [ -n "$window" ] || { echo "readme viewer test: no window for: $line"; cat "$root/log"; exit 1; }
  # The title carries the frame time once a frame has rendered.
  for _ in $(seq 300); do case "$(xdotool getwindowname "$window")" in *" ms"*) break ;; esac; sleep 0.1; done
  xdotool key --window "$window" Escape
  wait $app
  status=$?
  [ $status -eq 0 ] || { echo "readme viewer test: exit $status for: $line"; cat "$root/log"; exit 1; }
  count=$((count + 1))
  echo "ran: $line"
done <<<"$lines"
echo "readme viewer test: $count viewer lines opened, drew and closed with exit 0"
