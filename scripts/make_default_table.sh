#!/usr/bin/env bash
# Regenerates the shipped default EHL table configs/tables/ehl_default.h5 from configs/sweep_default.toml
# with the sweep itself (stiffness cases, the damping section of the kappa values in [damping] and the
# impedance section of [impedance]).
# usage: scripts/make_default_table.sh [ranks] [--resume | --damping-only | --add-damping | --add-impedance |
#                                              --stiffness-only | --retry-failed]
#   ranks          MPI ranks (default: number of cores)
#   --resume       continue an interrupted run from its journal
#   --damping-only keep the stiffness cases of the existing table and compute only the damping jobs
#                  (ehl_tables sweep --stiffness-from; the [solver]/[axes] settings must be unchanged)
#   --add-damping  keep the stiffness cases and the damping jobs the existing table holds, compute only the
#                  damping jobs the config adds (more kappa, L or M; --damping-from; same damping run settings)
#   --add-impedance keep the stiffness cases, damping jobs and impedance jobs of the existing table, compute
#                  only the impedance jobs the config adds (--impedance-from; same forced-run settings)
#   --stiffness-only recompute the stiffness cases (e.g. after a solver change), keep the damping and
#                  impedance jobs the existing table holds (--damping-from, --impedance-from; those runs do not
#                  use the stiffness cases)
#   --retry-failed keep every converged stiffness case and valid or flagged damping job of the existing table
#                  and recompute only the failed ones (after a solver improvement; --retry-failed all)
# Every option but --resume keeps the impedance jobs the existing table holds (--impedance-from); a run
# without options (or its --resume) computes the whole table. Durations of the runs that made the shipped table: docs/contact_tables.md.
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
ranks="$(nproc)"
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then ranks="$1"; shift; fi
table=configs/tables/ehl_default.h5
extra=()
for a in "$@"; do
    case "$a" in
        -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
        --resume) extra+=(--resume) ;;
        --damping-only) extra+=(--stiffness-from "$table" --impedance-from "$table") ;;
        --add-damping) extra+=(--stiffness-from "$table" --damping-from "$table" --impedance-from "$table") ;;
        --add-impedance) extra+=(--stiffness-from "$table" --damping-from "$table" --impedance-from "$table") ;;
        --stiffness-only) extra+=(--damping-from "$table" --impedance-from "$table") ;;
        --retry-failed) extra+=(--stiffness-from "$table" --damping-from "$table" --impedance-from "$table" --retry-failed all) ;;
        *) echo "make_default_table: unknown argument '$a'" >&2; exit 2 ;;
    esac
done
./scripts/build.sh release
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
start=$(date +%s)
mpirun -n "$ranks" --oversubscribe ./build/release/ehl_tables/ehl_tables sweep configs/sweep_default.toml \
    --out configs/tables/ehl_default.h5 "${extra[@]}"
echo "make_default_table: $(( $(date +%s) - start )) s on $ranks ranks"
./build/release/ehl_tables/ehl_tables info configs/tables/ehl_default.h5
