#!/usr/bin/env bash
# Regenerates the shipped default EHL table configs/tables/ehl_default.h5 from configs/sweep_default.toml
# with the sweep itself. usage: scripts/make_default_table.sh [ranks] [--resume]
# (ranks default: number of cores). An interrupted run resumes with --resume.
set -euo pipefail
cd "$(dirname "$0")/.."
ranks="${1:-$(nproc)}"
shift || true
./scripts/build.sh release
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s)
mpirun -n "$ranks" --oversubscribe ./build/release/ehl_tables/ehl_tables sweep configs/sweep_default.toml \
    --out configs/tables/ehl_default.h5 "$@"
echo "make_default_table: $(( $(date +%s) - start )) s on $ranks ranks"
./build/release/ehl_tables/ehl_tables info configs/tables/ehl_default.h5
