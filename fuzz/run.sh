#!/usr/bin/env bash
# One fuzz target for SECONDS: the corpus grows in FUZZ_DIR/corpus/NAME (kept between runs), the
# seeds are read from FUZZ_DIR/seeds/NAME, and a crash, hang (10 s on one input), leak of more
# than 2 GiB or sanitizer report leaves its input in FUZZ_DIR/findings/ and fails the run.
# usage: run.sh FUZZER NAME SECONDS FUZZ_DIR [DICT]; CORNROW_FUZZ_SECONDS overrides SECONDS
# (scripts/fuzz.sh).
set -euo pipefail
fuzzer=$1 name=$2 seconds=${CORNROW_FUZZ_SECONDS:-$3} dir=$4 dict=${5:-}
mkdir -p "$dir/corpus/$name" "$dir/findings"
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
      -artifact_prefix="$dir/findings/$name-")
[ -z "$dict" ] || args+=(-dict="$dict")
# Leak checking stays off, as in the sanitized suite: libtiff and Mesa keep allocations by design.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
log=$dir/$name.log
if ! "$fuzzer" "${args[@]}" "$dir/corpus/$name" "$dir/seeds/$name" >"$log" 2>&1; then
  tail -40 "$log"
  echo "fuzz $name: finding (input under $dir/findings/)"
  exit 1
fi
grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb|^#[0-9]+.*DONE' "$log" || true
echo "fuzz $name: $seconds s, corpus $(find "$dir/corpus/$name" -type f | wc -l) files, no finding"
