#!/usr/bin/env bash
# The main job on the built-in default scene: set up, build, describe the volume, render it headless.
# Writes out/default.png, out/default.tif (float) and out/default.json (stats).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
build=${CORNROW_BUILD_DIR:-build}
mkdir -p out
"$build/app/cornrow" info
"$build/app/cornrow" render --out out/default.png --out-float out/default.tif --stats out/default.json
