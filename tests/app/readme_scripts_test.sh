#!/usr/bin/env bash
# The README's measurement scripts run as written: every line of the code block after
# "## Performance", from the repository's root, with the build under test. Each must exit 0 and
# leave its REPORT.md under out/. Long (minutes each): labelled slow, run alone.
# usage: readme_scripts_test.sh SOURCE_DIR BUILD_DIR
set -u
source_dir=$1
export CORNROW_BUILD_DIR=$2
cd "$source_dir" || exit 1
lines=$(awk '/^## Performance/ { section = 1 } section && /^```/ { if (inside) exit; inside = 1; next }
             inside { sub(/[ \t]+#.*$/, ""); print }' README.md)
[ "$(printf '%s\n' "$lines" | grep -c 'scripts/')" -ge 2 ] || { echo "readme scripts test: no script lines found"; exit 1; }
while IFS= read -r line; do
  [ -n "$line" ] || continue
  start=$(date +%s)
  eval "$line" >/tmp/readme_scripts_test.$$ 2>&1 || { echo "readme scripts test: failed: $line"; tail -20 /tmp/readme_scripts_test.$$; rm -f /tmp/readme_scripts_test.$$; exit 1; }
  echo "ran in $(( $(date +%s) - start )) s: $line"
done <<<"$lines"
rm -f /tmp/readme_scripts_test.$$
for report in out/p1/REPORT.md out/ch2/REPORT.md; do
  [ -s "$report" ] || { echo "readme scripts test: no $report"; exit 1; }
done
echo "readme scripts test: every Performance line ran, reports written"
