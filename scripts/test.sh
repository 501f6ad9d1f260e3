#!/usr/bin/env bash
# Set up and build as scripts/setup.sh does, then run the whole test suite through ctest.
# mricron-data provides the Colin27 MRI (ch2.nii.gz) that the data tests load.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh mricron-data xvfb xauth xdotool
build=${CORNROW_BUILD_DIR:-build}
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
