#!/usr/bin/env bash
# Fuzzes the config parsers and the table reader with libFuzzer (clang, ASan + UBSan), 100 000 inputs
# each by default. The committed seed corpus is tests/fuzz/corpus/{config,table}; new inputs found go to
# build/fuzz/corpus_* (not committed). usage: scripts/fuzz.sh [runs]
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
runs="${1:-100000}"
./scripts/install_deps.sh
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DEHLB_FUZZ=ON -DEHLB_SANITIZE=ON > /dev/null
cmake --build build/fuzz -j2 --target fuzz_config fuzz_table
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$(pwd)/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
for h in config table; do
    work="build/fuzz/corpus_$h"
    mkdir -p "$work"
    cp -n tests/fuzz/corpus/$h/* "$work/" 2> /dev/null || true
    start=$(date +%s)
    ./build/fuzz/tests/fuzz/fuzz_$h -runs="$runs" -max_len=65536 -timeout=20 -artifact_prefix=build/fuzz/ "$work" 2>&1 | tail -n 3
    echo "fuzz_$h: $runs inputs without a crash in $(( $(date +%s) - start )) s"
done
