#!/usr/bin/env bash
# The project's test command (CI runs exactly this, via .ci/run): install dependencies, configure,
# build the release preset and run the whole CTest suite. Extra arguments go to ctest (e.g. -L unit).
# usage: scripts/test.sh [ctest args...]
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
start=$(date +%s)
./scripts/install_deps.sh
./scripts/build.sh release
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
ctest --test-dir build/release --output-on-failure -j2 "$@"
echo "test.sh: passed in $(( $(date +%s) - start )) s"
