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
