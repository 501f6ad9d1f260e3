#!/usr/bin/env bash
# The layers' measurements (README "Overlays and classification by gradient magnitude"): every GPU
# mode at its default step against the reference, 256x256, lit, 5 frames, on Debian's Colin27:
#   ch2 with a synthetic 2 mm activation map on its own grid (two Gaussian blobs at MNI positions),
#   seen from above with the top cut away: mixed, masked, and the intensity alone;
#   ch2bet from the left at azimuths 0 and 30: a 2D function picking the surface by gradient
#   magnitude (docs/brain-surface-2d.json), Levoy's gradient opacity, and the 1D function alone.
# Each bench writes out/layers-NAME/; the table printed is mode, ms and PSNR per scene.
# usage: bash scripts/bench_layers.sh [path/to/cornrow]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-${CORNROW_BUILD_DIR:-build}/app/cornrow}
mri=/usr/share/mricron/templates/ch2.nii.gz
bet=/usr/share/mricron/templates/ch2bet.nii.gz
[ -f "$mri" ] && [ -f "$bet" ] || { echo "bench_layers: needs mricron-data"; exit 1; }
activation="synthetic:blobs:dims=91x109x91,spacing=2,2,2,origin=-90,-126,-72,at=40,-40,55,-35,25,40,radius=12,value=6"
common=(--modes axis2d,axis3d,view,ray --steps 1 --size 256x256 --frames 5 --lighting on)
above=(--volume "$mri" --tf mri-brain --view superior --clip 0,0,0,1,1,0.72 --azimuths 0 --elevation 0)
side=(--volume "$bet" --view left --azimuths 0,30 --elevation 20)
mkdir -p out
run() { local name=$1; shift; "$exe" bench "${common[@]}" "$@" --out "out/layers-$name" >/dev/null; }
run mixed "${above[@]}" --overlay "$activation" --overlay-window 3,6
run masked "${above[@]}" --overlay "$activation" --overlay-window 3,6 --overlay-op mask --overlay-threshold 1
run alone "${above[@]}"
run tf2d "${side[@]}" --tf2d docs/brain-surface-2d.json
run gradient-opacity "${side[@]}" --tf brain-surface --gradient-opacity on
run surface "${side[@]}" --tf brain-surface
for name in mixed masked alone tf2d gradient-opacity surface; do
  # mode, azimuth, median ms, PSNR: the CSV's columns 2, 6, 7 and 12 (no comma comes before them).
  awk -F, -v name="$name" 'NR > 1 { printf "%-17s %-7s az %-5s %8.1f ms  %6.2f dB\n", name, $2, $6, $7, $12 }' "out/layers-$name/results.csv"
done
