#!/usr/bin/env bash
# Replaces the bad-input table in README.md with the one tests/app/bad_input_test.cpp generates
# from its rows (the test requires them equal). Run it after changing a row.
# usage: bash scripts/bad_input_table.sh [build folder]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
"$build/tests/test_app_bad_input" "the README's bad-input table is generated from these rows" >/dev/null || true
table=$build/bad_input_table.md
[ -s "$table" ] || { echo "bad_input_table.sh: $table was not written"; exit 1; }
# The table: from its header row to the last row of the block of lines starting with '|'.
awk -v table="$table" '
  !done && /^\| input \| example \|/ { while ((getline line < table) > 0) print line; skipping = 1; next }
  skipping && /^\|/ { next }
  { if (skipping) { skipping = 0; done = 1 } print }' README.md >README.md.new
mv README.md.new README.md
