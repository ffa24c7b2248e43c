#!/usr/bin/env bash
# Sweep integration test (CTest label mpi): a tiny table computed on 1 rank, on 2 MPI ranks, and on 2 ranks
# killed (SIGKILL) after a few cases then resumed; the three tables must hold identical results.
# usage: sweep_mpi_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"
mkdir -p "$work"
cat > "$work/tiny.toml" <<'TOML'
[axes]
M = [10.0, 20.0, 40.0, 80.0]
L = [2.5, 10.0]
kappa = [0.5, 1.0]
[solver]
grid = 33
TOML
compare() {
    /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
for d in ["/axes/M", "/axes/L", "/axes/kappa", "/stiffness/delta_inf", "/stiffness/hc", "/stiffness/hmin",
          "/stiffness/pmax", "/stiffness/status", "/stiffness/residual"]:
    if not np.array_equal(a[d][()], b[d][()]):
        sys.exit(f"differs: {d}: {a[d][()]} vs {b[d][()]}")
if a.attrs["failures"] != b.attrs["failures"]:
    sys.exit("differs: failures attribute")
print("identical:", sys.argv[1], sys.argv[2])
PY
}
echo "== 1 rank, no mpirun"
"$exe" sweep "$work/tiny.toml" --out "$work/one.h5"
"$exe" info "$work/one.h5"
test ! -e "$work/one.h5.journal"
echo "== 2 ranks"
mpirun -n 2 "$exe" sweep "$work/tiny.toml" --out "$work/two.h5"
compare "$work/one.h5" "$work/two.h5"
echo "== 2 ranks, rank 0 killed after 3 cases"
set +e
EHLB_SWEEP_KILL_AFTER=3 EHLB_SWEEP_KILL_RANK=0 mpirun -n 2 "$exe" sweep "$work/tiny.toml" --out "$work/res.h5"
rc=$?
set -e
test $rc -ne 0 || { echo "expected the killed run to fail"; exit 1; }
test ! -e "$work/res.h5" || { echo "a killed run must not leave a table"; exit 1; }
journaled=$(cat "$work"/res.h5.journal/part-*.jsonl | wc -l)
echo "journaled after kill: $journaled"
test "$journaled" -lt 16 || { echo "kill came too late to test resume"; exit 1; }
echo "== without --resume the journal is protected"
if "$exe" sweep "$work/tiny.toml" --out "$work/res.h5" 2> "$work/err.txt"; then echo "expected refusal"; exit 1; fi
grep -q "run with --resume" "$work/err.txt"
echo "== resume on 1 rank, killed again after 1 case"
set +e
EHLB_SWEEP_KILL_AFTER=1 "$exe" sweep "$work/tiny.toml" --out "$work/res.h5" --resume
set -e
test ! -e "$work/res.h5"
echo "== resume on 2 ranks to completion"
mpirun -n 2 "$exe" sweep "$work/tiny.toml" --out "$work/res.h5" --resume
compare "$work/one.h5" "$work/res.h5"
test ! -e "$work/res.h5.journal"
echo "== a changed config cannot resume a foreign journal"
mkdir -p "$work/x" && cp "$work/tiny.toml" "$work/x/"
set +e
EHLB_SWEEP_KILL_AFTER=1 "$exe" sweep "$work/x/tiny.toml" --out "$work/x/t.h5"
set -e
if "$exe" sweep "$work/x/tiny.toml" --out "$work/x/t.h5" --resume --set solver.grid=65 2> "$work/err2.txt"; then
    echo "expected refusal"; exit 1; fi
grep -q "different sweep config" "$work/err2.txt"
echo "sweep_mpi_test: passed"
