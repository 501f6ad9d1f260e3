#!/usr/bin/env bash
# Replaces the flag table in README.md and docs/cli.md with `cornrow help --markdown` of a built
# cornrow (a test requires them equal). Run it after changing a flag's text in app/options.cpp.
# usage: bash scripts/flag_table.sh [path/to/cornrow]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/app/cornrow}
table=$(mktemp)
trap 'rm -f "$table"' EXIT
"$exe" help --markdown >"$table"
for doc in README.md docs/cli.md; do
  # The table: from its header row to the last row of the block of lines starting with '|'.
  awk -v table="$table" '
    !done && /^\| flag \| value \|/ { while ((getline line < table) > 0) print line; skipping = 1; next }
    skipping && /^\|/ { next }
    { if (skipping) { skipping = 0; done = 1 } print }' "$doc" >"$doc.new"
  mv "$doc.new" "$doc"
done
