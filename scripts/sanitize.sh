#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer, in build-sanitize/.
# Run it after touching memory-handling code. Leak checking is off: Mesa's llvmpipe keeps
# compiled shaders for the life of the process by design.
set -euo pipefail
cd "$(dirname "$0")/.."
export CORNROW_BUILD_DIR=build-sanitize CORNROW_SANITIZE=ON
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
bash scripts/test.sh "$@"
