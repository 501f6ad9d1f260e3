#!/usr/bin/env bash
# Renders tests/golden/scenes.txt with a built `cornrow` into tests/golden/NAME.tif. Run it only
# when a change of picture is intended, and say so in the commit.
# usage: bash tests/golden/make.sh [path/to/cornrow]
set -euo pipefail
cd "$(dirname "$0")"
exe=${1:-../../build/app/cornrow}
common=$(grep '^common |' scenes.txt | cut -d'|' -f2)
grep -v '^#' scenes.txt | grep -v '^common |' | while IFS='|' read -r name flags; do
  name=$(echo $name)
  "$exe" render $common $flags --out-float "$name.tif" >/dev/null 2>&1
done
