#!/usr/bin/env bash
# The main job: set up and build, describe the built-in default scene's volume, render it headless
# (out/default.png, .tif, .json), and run the default bench: Marschner-Lobb 64^3 and, when
# mricron-data is installed, the Colin27 MRI, every mode, post-classified and pre-integrated, lit,
# mid-band, elevation 20,
# steps 2 to 1/4 voxel, azimuths 0, 22.5 and 45, against the reference (out/bench); then the stiff
# bench: the brain-extracted MRI with the narrow-band transfer function, seen along z (from
# above, --view superior) and at 30 degrees, one pixel per voxel column along z, each filter (out/bench-stiff), and in
# perspective at 30 degrees (out/bench-stiff-perspective). Prints the Pareto tables; each folder
# gets REPORT.md, results.csv, results.json and error_vs_time.png.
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
  --classifications post,preintegrated --tf mid-band --lighting on --elevation 20 --azimuths 0,22.5,45 --frames 3 \
  --size 256x256 --out out/bench
stiff=/usr/share/mricron/templates/ch2bet.nii.gz
[ -f "$stiff" ] || stiff=synthetic:marschner-lobb:n=64
size=181x217
[ "$stiff" = "${stiff#synthetic:}" ] || size=64x64
"$build/app/cornrow" bench --volume "$stiff" --modes axis2d,axis3d,view,ray --steps 2,1,0.5,0.25 \
  --classifications post,preintegrated --filters hardware,auto --tf narrow-band --lighting off --projection ortho \
  --view superior --elevation 0 --azimuths 0,30 --frames 3 --size "$size" --out out/bench-stiff
# And the same scene in perspective at 30 degrees, where every ray has its own direction.
"$build/app/cornrow" bench --volume "$stiff" --modes axis2d,axis3d,view,ray --steps 2,1,0.5,0.25 \
  --classifications post,preintegrated --filters hardware,auto --tf narrow-band --lighting off --projection perspective \
  --view superior --elevation 0 --azimuths 30 --frames 3 --size "$size" --out out/bench-stiff-perspective
