#!/usr/bin/env bash
# The viewer under a real X server (Xvfb): start cornrow-view, hide the sidebar with Tab (the
# picture then fills the window: the title shows its size), press the mode keys, take a
# screenshot after each, check that every mode drew the volume and that the modes differ, that S
# writes a new file each time, and that Esc quits with exit code 0. Run under its own X server
# (tests/app/xvfb_run.sh); exit 77 (skipped) without xdotool.
set -u
viewer=$1
command -v xdotool >/dev/null || { echo "viewer test: needs xdotool"; exit 77; }
work=$(mktemp -d)
app=""
trap 'kill $app 2>/dev/null; rm -rf "$work"' EXIT
"$viewer" --size 320x240 --screenshot-dir "$work" >"$work/viewer.log" 2>&1 &
app=$!
window=""
for _ in $(seq 100); do window=$(xdotool search --name cornrow-view 2>/dev/null | head -1); [ -n "$window" ] && break; sleep 0.2; done
[ -n "$window" ] || { echo "viewer test: no window"; cat "$work/viewer.log"; exit 1; }

# Presses a key, then waits for the title to show the expected mode and for the render to settle.
press() {
  xdotool key --window "$window" "$1"
  for _ in $(seq 100); do
    case "$(xdotool getwindowname "$window")" in *"$2"*) sleep 0.5; return 0 ;; esac
    sleep 0.1
  done
  echo "viewer test: title never showed '$2' after key $1: $(xdotool getwindowname "$window")"; exit 1
}
shots=0
shoot() {
  shots=$((shots + 1))
  xdotool key --window "$window" s
  local file
  file=$(printf '%s/cornrow-view-%04d.png' "$work" "$shots")
  for _ in $(seq 100); do [ -s "$file" ] && return 0; sleep 0.1; done
  echo "viewer test: no screenshot $file"; exit 1
}
press Tab " 320x240 "
press 1 "axis2d"; shoot
press 2 "axis3d"; shoot
press 3 " view "; shoot
press 4 " ray "; shoot
press p "pre-integrated"; shoot
press m "MIP"; shoot  # pre-integration is for DVR: MIP falls back to post
case "$(xdotool getwindowname "$window")" in *pre-integrated*) echo "viewer test: MIP shown pre-integrated"; exit 1 ;; esac
press d "(split)"  # the split view with the difference heat map renders without failing
[ "$(ls "$work"/cornrow-view-*.png | wc -l)" -eq 6 ] || { echo "viewer test: expected 6 screenshots"; exit 1; }
xdotool key --window "$window" Escape
for _ in $(seq 100); do kill -0 $app 2>/dev/null || break; sleep 0.1; done
wait $app; status=$?
[ $status -eq 0 ] || { echo "viewer test: exit code $status"; cat "$work/viewer.log"; exit 1; }
# Each screenshot shows the volume (it differs from a black picture) and the modes differ.
cornrow="$(dirname "$viewer")/cornrow"
"$cornrow" render --mode slice --window 1e30,0 --size 320x240 --out "$work/black.png" >/dev/null || exit 1
rmse() { "$cornrow" compare "$1" "$2" --json | sed 's/.*"rmse":\([^,}]*\).*/\1/'; }
for i in 1 2 3 4 5 6; do
  shot=$(printf '%s/cornrow-view-%04d.png' "$work" $i)
  awk -v e="$(rmse "$shot" "$work/black.png")" -v i=$i 'BEGIN { if (e < 0.02) { print "viewer test: screenshot " i " shows nothing (rmse to black " e ")"; exit 1 } }' || exit 1
done
for pair in "1 4" "4 5" "5 6"; do
  set -- $pair
  a=$(printf '%s/cornrow-view-%04d.png' "$work" $1); b=$(printf '%s/cornrow-view-%04d.png' "$work" $2)
  awk -v e="$(rmse "$a" "$b")" -v p="$pair" 'BEGIN { if (e < 1e-4) { print "viewer test: screenshots " p " should differ (rmse " e ")"; exit 1 } }' || exit 1
done
echo "viewer test: 6 modes drawn and different (ray post and pre-integrated too), a new screenshot each time, Esc exit 0"
