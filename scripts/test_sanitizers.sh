#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (preset `asan`).
# usage: scripts/test_sanitizers.sh [ctest args...]
# Leak checking is on for our code; Open MPI's and HDF5's own one-time allocations at exit are
# suppressed (scripts/lsan.supp), and off for the MPI tests (LSan cannot name the stacks of Open MPI's
# unloaded plugins). UBSan stops at the first error (-fno-sanitize-recover).
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
start=$(date +%s)
./scripts/install_deps.sh
./scripts/build.sh asan
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# keep Open MPI's plugins loaded at exit, so that LSan can name (and lsan.supp suppress) their one-time allocations
export OMPI_MCA_mca_base_component_disable_dlclose=1
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Everything but the MPI tests with leak checking; the MPI tests (label mpi) with leak checking off:
# Open MPI's dlopen'ed plugins leave one-time allocations whose stacks LSan cannot name once the plugins are
# unloaded, so they cannot be suppressed selectively. ASan's memory errors and UBSan stay on for them.
ctest --test-dir build/asan --output-on-failure -j2 --timeout 1800 -LE mpi "$@"
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --test-dir build/asan --output-on-failure -j2 --timeout 1800 -L mpi "$@"
echo "test_sanitizers.sh: passed in $(( $(date +%s) - start )) s"
