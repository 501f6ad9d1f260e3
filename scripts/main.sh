#!/usr/bin/env bash
# The main job on the built-in default scene (Marschner-Lobb 64^3): set up, build, describe the
# volume, and render it headless with the view-aligned slicer, lit, its half-value band shown.
# Writes out/default.png, out/default.tif (float) and out/default.json (stats).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${CORNROW_BUILD_DIR:-build}
mkdir -p out
"$build/app/cornrow" info
"$build/app/cornrow" render --mode view --tf mid-band --lighting --azimuth 30 --elevation 25 \
  --out out/default.png --out-float out/default.tif --stats out/default.json
