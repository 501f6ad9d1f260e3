#!/usr/bin/env bash
# Issue 8's second scene: the Colin27 MRI, brain extracted (ch2bet from Debian's mricron-data, as
# ch2 itself wears its scalp over the brain), perspective, lit, 512x512, azimuths 0, 30 and 60,
# the brain-surface preset, every mode at steps 1 to 1/2 voxel (in eighths: each mode finds its
# cheapest step at each error level), into DIR (default out/ch2).
# Flags after -- replace the default steps, e.g. -- --steps 2,1.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=out/ch2
if [[ $# -gt 0 && $1 != -- ]]; then
    dir=$1
    shift
fi
[[ ${1:-} == -- ]] && shift
mri=/usr/share/mricron/templates/ch2bet.nii.gz
if [[ ! -f $mri ]]; then
    echo "bench_ch2: $mri is missing: apt-get install mricron-data" >&2
    exit 2
fi
flags=("$@")
[[ ${#flags[@]} -gt 0 ]] || flags=(--steps 1,0.875,0.75,0.625,0.5)
exec "${CORNROW_BUILD_DIR:-build}/app/cornrow" bench --volume "$mri" --modes axis2d,axis3d,view,ray \
  --projection perspective --azimuths 0,30,60 --elevation 20 --lighting on --tf brain-surface \
  --size 512x512 --frames 5 --out "$dir" "${flags[@]}"
