#!/usr/bin/env bash
# The main job: set up and build, describe the built-in default scene's volume, render it headless
# (out/default.png, .tif, .json), and run the default bench: Marschner-Lobb 64^3 and, when
# mricron-data is installed, the Colin27 MRI, every mode, steps 2 to 1/4 voxel, azimuths 0, 22.5
# and 45, against the reference. Prints the Pareto tables; writes out/bench/REPORT.md,
# results.csv, results.json and error_vs_time.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${CORNROW_BUILD_DIR:-build}
mkdir -p out
"$build/app/cornrow" info
"$build/app/cornrow" render --mode view --tf mid-band --lighting --azimuth 30 --elevation 25 \
  --out out/default.png --out-float out/default.tif --stats out/default.json
volumes=(--volume synthetic:marschner-lobb:n=64)
mri=/usr/share/mricron/templates/ch2.nii.gz
[ -f "$mri" ] && volumes+=(--volume "$mri")
"$build/app/cornrow" bench "${volumes[@]}" --modes axis2d,axis3d,view,ray --steps 2,1,0.5,0.25 \
  --azimuths 0,22.5,45 --frames 3 --size 256x256 --out out/bench
