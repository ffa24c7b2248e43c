#!/usr/bin/env bash
# Sweep integration test (CTest label mpi): a tiny table computed on 1 rank, on 2 MPI ranks, and on 2 ranks
# killed (SIGKILL) after a few cases then resumed; the three tables must hold identical results.
# usage: sweep_mpi_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mountpoint -q "$work/fullfs" 2> /dev/null && umount "$work/fullfs" # left by a killed earlier run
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
if a["/stiffness/failures"][()] != b["/stiffness/failures"][()]:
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
echo "== random kills: 4 runs killed at random points (seeded), then resumed to completion"
RANDOM=20261213
rm -rf "$work/rnd.h5" "$work/rnd.h5.journal"
first=1
for k in 1 2 3 4; do
    n=$((RANDOM % 3 + 1))
    r=$((RANDOM % 2))
    ranks=$((RANDOM % 2 + 1))
    resume=()
    [ $first -eq 0 ] && resume=(--resume)
    first=0
    echo "   kill $k: rank $r after $n cases, $ranks rank(s)"
    set +e
    if [ "$ranks" -eq 1 ]; then
        EHLB_SWEEP_KILL_AFTER=$n "$exe" sweep "$work/tiny.toml" --out "$work/rnd.h5" "${resume[@]}" > /dev/null 2>&1
    else
        EHLB_SWEEP_KILL_AFTER=$n EHLB_SWEEP_KILL_RANK=$r mpirun -n 2 "$exe" sweep "$work/tiny.toml" --out "$work/rnd.h5" \
            "${resume[@]}" > /dev/null 2>&1
    fi
    set -e
    [ -e "$work/rnd.h5" ] && break
done
if [ ! -e "$work/rnd.h5" ]; then
    mpirun -n 2 "$exe" sweep "$work/tiny.toml" --out "$work/rnd.h5" --resume
fi
compare "$work/one.h5" "$work/rnd.h5"
echo "== disk full: the journal write fails with a clear error, finished cases survive, resume completes"
full="$work/fullfs"
mkdir -p "$full"
if mount -t tmpfs -o size=8k tmpfs "$full" 2> /dev/null; then
    trap 'umount "$full" 2> /dev/null || true' EXIT INT TERM
    echo "   real full file system: 8 KiB tmpfs"
    limit=()
else
    echo "   cannot mount a small file system here: injected ENOSPC after 3 records"
    limit=(env EHLB_SWEEP_DISK_FULL_AFTER=3)
fi
set +e
"${limit[@]}" "$exe" sweep "$work/tiny.toml" --out "$full/full.h5" > "$work/full.txt" 2>&1
rc=$?
set -e
test $rc -ne 0 || { echo "expected the run on a full disk to fail"; exit 1; }
grep -q "write failed (disk full?)" "$work/full.txt" || { cat "$work/full.txt"; exit 1; }
test ! -e "$full/full.h5"
saved=$(cat "$full"/full.h5.journal/part-*.jsonl | wc -l)
echo "   journaled before the disk filled: $saved"
test "$saved" -ge 1
mountpoint -q "$full" && mount -o remount,size=1m "$full"
"$exe" sweep "$work/tiny.toml" --out "$full/full.h5" --resume
compare "$work/one.h5" "$full/full.h5"
echo "== a changed config cannot resume a foreign journal"
mkdir -p "$work/x" && cp "$work/tiny.toml" "$work/x/"
set +e
EHLB_SWEEP_KILL_AFTER=1 "$exe" sweep "$work/x/tiny.toml" --out "$work/x/t.h5"
set -e
if "$exe" sweep "$work/x/tiny.toml" --out "$work/x/t.h5" --resume --set solver.grid=65 2> "$work/err2.txt"; then
    echo "expected refusal"; exit 1; fi
grep -q "different sweep config" "$work/err2.txt"
echo "sweep_mpi_test: passed"
