#!/usr/bin/env bash
# Transient performance benchmark: Newmark steps per second of the default 6202 model (118 DOF)
# and the whole `bearing_sim transient` analysis of 0.5 s of bearing time sampled at 200 kHz.
# Prints machine, date and load; wall and CPU times (they differ when other jobs share the cores).
# usage: scripts/bench_transient.sh [build dir]   (default build/release; run on an otherwise idle machine)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
build="${1:-build/release}"
exe="$build/bench/bench_transient"
[ -x "$exe" ] || { echo "bench_transient: $exe not built (cmake --build $build --target bench_transient)" >&2; exit 1; }
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; $(uname -sr)"
echo "date: $(date -Is); load average: $(cut -d' ' -f1-3 /proc/loadavg)"
steps() { echo "== Newmark steps/s: $1"; shift; "$exe" steps "$@" | grep -E 'dofs|dt_s|steps|wall|cpu|corrections|residuals|solves|tangent|tabulated'; }
steps "configs/6202.toml as shipped (60 N, 0 rpm, eq 11 damping = none at 0 rpm)"
steps "Table 2 setting (100 N, 0 rpm, c = 100 N s/m)" --set operating.axial_load=100 --set contact.damping=fixed
steps "6000 rpm, ehl-fit contacts (tabulated), eq 11 damping" --set operating.shaft_speed=6000 --set transient.segment=16384
echo "== whole transient analysis: 0.5 s of bearing time at 200 kHz (transient.store = none)"
"$exe" run --set operating.axial_load=100 --set contact.damping=fixed --set transient.store=none | grep -E '=|\('
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
