#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`).
# usage: scripts/test_sanitizers.sh [ctest args...]
# Leak checking is on for our code; Open MPI's and HDF5's own one-time allocations at exit are
# suppressed (scripts/lsan.supp). UBSan stops at the first error (-fno-sanitize-recover).
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
./scripts/install_deps.sh
./scripts/build.sh asan
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build/asan --output-on-failure -j2 --timeout 1800 "$@"
echo "test_sanitizers.sh: passed in $(( $(date +%s) - start )) s"
