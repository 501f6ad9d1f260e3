#!/usr/bin/env bash
# Renders the README's pictures of the six named views of the Colin27 MRI (Debian's mricron-data),
# each with its orientation letters, and the three slices in radiological convention, into
# docs/images/. Run after a change that alters them; the viewer's picture comes from its own
# test harness (W in cornrow-view writes the whole window).
# usage: bash scripts/readme_pictures.sh [path/to/cornrow]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/cornrow}
mri=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$mri" ] || { echo "readme_pictures: needs mricron-data ($mri)"; exit 1; }
mkdir -p docs/images
for view in anterior posterior left right superior inferior; do
  "$exe" render --volume "$mri" --mode ray --tf brain-surface --lighting --view "$view" --labels \
    --size 240x240 --out "docs/images/view_$view.png" >/dev/null
done
for plane in axial coronal sagittal; do
  "$exe" render --volume "$mri" --mode slice --slice-axis "$plane" --size 240x240 --out "docs/images/slice_$plane.png" >/dev/null
done
# The stiff scene at 30 degrees (issue 31): the reference, and pre-integrated ray casting at step 1
# with the texture unit's filter and with the exact one (--filter auto takes it for the narrow band).
bet=/usr/share/mricron/templates/ch2bet.nii.gz
stiff=(--volume "$bet" --tf narrow-band --projection ortho --view superior --elevation 0 --azimuth 30 --size 181x217)
"$exe" render "${stiff[@]}" --mode reference --out docs/images/stiff_oblique_reference.png >/dev/null
"$exe" render "${stiff[@]}" --mode ray --classification preintegrated --filter hardware \
  --out docs/images/stiff_oblique_hardware.png >/dev/null
"$exe" render "${stiff[@]}" --mode ray --classification preintegrated --filter exact \
  --out docs/images/stiff_oblique_exact.png >/dev/null
# Label volumes: AAL over Colin27, the cerebellum as surfaces within the brain, the tissue tinted
# by region (the top cut away), and the axial slice with every region outlined.
aal=/usr/share/mricron/templates/aal.nii.gz
"$exe" render --volume "$mri" --labelmap "$aal" --show-labels 'Cerebelum*' --mode ray --lighting --view posterior \
  --elevation -25 --size 320x320 --out docs/images/labels_cerebellum.png >/dev/null
"$exe" render --volume "$mri" --labelmap "$aal" --label-style tint --tf mri-brain --mode ray --lighting \
  --view superior --clip 0,0,0,1,1,0.6 --size 320x320 --out docs/images/labels_tint.png >/dev/null
"$exe" render --volume "$mri" --labelmap "$aal" --mode slice --slice-position 0.45 --size 320x320 \
  --out docs/images/labels_slice.png >/dev/null
"$exe" render --volume "$mri" --labelmap "$aal" --label-style mask --show-labels 'Frontal*,Temporal*' --tf brain-surface \
  --mode ray --lighting --view left --azimuth 20 --elevation 15 --size 320x320 --out docs/images/labels_mask.png >/dev/null
# Overlays: a synthetic 2 mm activation map (two Gaussian blobs at MNI positions) on its own grid,
# mixed into Colin27 with the top cut away, and the T1 masked by it; ch2bet's surface picked by a
# 2D function over value and gradient magnitude, and by Levoy's gradient opacity.
activation="synthetic:blobs:dims=91x109x91,spacing=2,2,2,origin=-90,-126,-72,at=40,-40,55,-35,25,40,radius=12,value=6"
"$exe" render --volume "$mri" --overlay "$activation" --overlay-window 3,6 --tf mri-brain --mode ray --lighting \
  --view superior --clip 0,0,0,1,1,0.72 --size 320x320 --out docs/images/overlay_mixed.png >/dev/null
"$exe" render --volume "$mri" --overlay "$activation" --overlay-window 3,6 --overlay-op mask --overlay-threshold 0.1 \
  --tf mri-brain --mode ray --lighting --view superior --azimuth 20 --elevation 30 --size 320x320 \
  --out docs/images/overlay_masked.png >/dev/null
"$exe" render --volume "$mri" --overlay "$activation" --overlay-window 3,6 --mode slice --slice-axis axial \
  --slice-position 0.72 --size 320x320 --out docs/images/overlay_slice.png >/dev/null
bet=/usr/share/mricron/templates/ch2bet.nii.gz
"$exe" render --volume "$bet" --tf2d docs/brain-surface-2d.json --mode ray --lighting --view left --azimuth 30 --elevation 20 \
  --size 320x320 --out docs/images/tf2d_surface.png >/dev/null
"$exe" render --volume "$bet" --tf brain-surface --gradient-opacity --mode ray --lighting --view left --azimuth 30 \
  --elevation 20 --size 320x320 --out docs/images/gradient_opacity.png >/dev/null

# The viewer's whole window (W), under its own X server: the split view, and the layers (an
# activation map as an overlay, a 2D function over the 2D histogram).
viewer="$(dirname "$exe")/cornrow-view"
if [ -x "$viewer" ] && command -v Xvfb >/dev/null && command -v xdotool >/dev/null; then
  shot() {  # NAME KEYS ARGS...: the window after KEYS, into docs/images/NAME.png
    local name=$1 keys=$2 shots
    shift 2
    shots=$(mktemp -d)
    bash tests/app/xvfb_run.sh bash -c '
      dir=$1 keys=$2; shift 2
      "$@" --screenshot-dir "$dir" >/dev/null 2>&1 &
      app=$!
      for _ in $(seq 200); do w=$(xdotool search --name "cornrow-view - " 2>/dev/null | head -1); [ -n "$w" ] && break; sleep 0.1; done
      for _ in $(seq 600); do case "$(xdotool getwindowname "$w")" in *" ms"*) break ;; esac; sleep 0.1; done
      sleep 2; [ -z "$keys" ] || { xdotool key --window "$w" $keys; sleep 6; }; xdotool key --window "$w" w
      for _ in $(seq 100); do [ -s "$dir/cornrow-window-0001.png" ] && break; sleep 0.1; done
      sleep 0.5; xdotool key --window "$w" Escape; wait $app' _ "$shots" "$keys" "$viewer" "$@"
    cp "$shots/cornrow-window-0001.png" "docs/images/$name.png"
    rm -rf "$shots"
  }
  shot viewer_split d /usr/share/mricron/templates/ch2bet.nii.gz --mode ray --tf brain-surface --lighting --azimuth 30 \
    --elevation 15 --size 1200x520
  shot viewer_layers "" "$mri" --overlay "$activation" --overlay-window 3,6 --tf mri-brain --lighting --view superior \
    --clip 0,0,0,1,1,0.72 --mode ray --size 1280x900 \
    --tf2d '{"boxes": [{"t": [0.3, 1.0], "g": [0.1, 1.0], "rgba": [0.9, 0.8, 0.7, 0.3], "soft": 0.3}]}'
else
  echo "readme_pictures: the viewer's pictures need cornrow-view, xvfb and xdotool; kept docs/images/viewer_*.png"
fi
