#!/usr/bin/env bash
# Sweep throughput benchmark: the same small sweep (48 converging cases, grid $GRID, default 129) on 1 and 2
# ranks; prints cases per minute, the speed-up, and the overhead per case two ways:
#  - direct: the time each rank spends outside the solver per case (journal write + fsync, scheduling
#    messages), as the sweep itself reports it on stderr;
#  - from the wall clock: (wall x ranks - sum of case solve times) / cases, with and without the fixed cost
#    of a sweep (measured by the same sweep with one case: MPI start-up, journal, table writing); this also
#    holds the idle time of the ranks that finish first at the end of the sweep (up to one case each).
# usage: scripts/bench_sweep.sh [ehl_tables]   (run on an otherwise idle machine)
set -euo pipefail
case "${1:-}" in -h | --help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;; esac
cd "$(dirname "$0")/.."
exe="${1:-build/release/ehl_tables/ehl_tables}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/bench.toml" <<'TOML'
[axes]
M = [20.0, 30.0, 50.0, 70.0, 100.0, 150.0]
L = [2.5, 5.0, 10.0, 15.0]
kappa = [0.2, 1.0]
[solver]
grid = GRID_VALUE
[sweep]
retry = false
TOML
sed -i "s/GRID_VALUE/${GRID:-129}/" "$work/bench.toml"
# the fixed cost of a sweep (MPI start-up, config, journal, table writing): the same sweep with one case
sed 's/^M = .*/M = [20.0]/; s/^L = .*/L = [2.5]/; s/^kappa = .*/kappa = [1.0]/' "$work/bench.toml" > "$work/one.toml"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
launch() { # ranks config out (stderr kept in out.log)
    if [ "$1" -eq 1 ]; then "$exe" sweep "$2" --out "$3" 2> "$3.log"
    else mpirun -n "$1" --oversubscribe "$exe" sweep "$2" --out "$3" 2> "$3.log"; fi
}
run() {
    local ranks=$1 out="$work/t$1.h5"
    local s0=$(date +%s.%N)
    launch "$ranks" "$work/one.toml" "$work/one$1.h5"
    local s1=$(date +%s.%N)
    local t0=$(date +%s.%N)
    launch "$ranks" "$work/bench.toml" "$out"
    local t1=$(date +%s.%N)
    /usr/bin/python3 - "$out" "$ranks" "$t0" "$t1" "$s0" "$s1" "$work/one$1.h5" <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r"); ranks = int(sys.argv[2]); wall = float(sys.argv[4]) - float(sys.argv[3])
one = float(sys.argv[6]) - float(sys.argv[5]) - float(h5py.File(sys.argv[7], "r")["/stiffness/wall_s"][()].sum())
w = f["/stiffness/wall_s"][()].ravel(); st = f["/stiffness/status"][()].ravel()
n = w.size; solve = w.sum()
over = (wall * ranks - solve) / n
sched = ((wall - one) * ranks - solve) / n
print(f"{ranks} rank(s): {n} cases ({(st == 0).sum()} converged) in {wall:.2f} s = {60 * n / wall:.1f} cases/min; "
      f"mean case {solve / n:.3f} s; overhead per case {over:.4f} s = {100 * over / (solve / n):.2f} % "
      f"(with the fixed cost); fixed cost {one:.2f} s; without it {sched:.4f} s = "
      f"{100 * sched / (solve / n):.2f} % per case")
print(f"WALL {wall} {wall - one}")
PY
    echo "$ranks rank(s), direct: $(sed -n 's/^sweep: time outside the solver per case/time outside the solver per case/p' "$out.log")"
}
r1=$(run 1 | tee /dev/stderr | sed -n 's/^WALL //p')
r2=$(run 2 | tee /dev/stderr | sed -n 's/^WALL //p')
/usr/bin/python3 -c "a = '$r1'.split(); b = '$r2'.split(); print(f'speed-up on 2 ranks: {float(a[0]) / float(b[0]):.2f} (wall), {float(a[1]) / float(b[1]):.2f} (without the fixed cost)')"
