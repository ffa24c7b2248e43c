#!/usr/bin/env bash
# Newcomer's first command: install dependencies, build, and run the main job on the reference
# 6202 bearing (configs/6202.toml). Results go to results/6202/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
./scripts/build.sh release
out=results/6202
./build/release/bearing_sim/bearing_sim contact configs/6202.toml --out "$out"
echo
echo "quickstart: results are in $(pwd)/$out"
