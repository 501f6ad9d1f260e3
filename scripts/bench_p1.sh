#!/usr/bin/env bash
# Scene P1 of issue 8: cornrow bench and VTK's two volume mappers side by side, into DIR
# (default out/p1). Flags after -- replace the default bench flags (--steps 8,4,2,1,0.5
# --render-scales 1,auto,1/4), e.g. -- --steps 2,1,0.5.
# Debian's python3, not pyenv's: python3-vtk9 lives there. Without VTK only cornrow runs (exit 0).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=out/p1
if [[ $# -gt 0 && $1 != -- ]]; then
    dir=$1
    shift
fi
exec /usr/bin/python3 scripts/vtk_side_by_side.py --out "$dir" "$@"
