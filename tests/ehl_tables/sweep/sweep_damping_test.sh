#!/usr/bin/env bash
# Damping section of the sweep (CTest label mpi): a tiny table with [damping] computed on 1 rank,
# then killed (SIGKILL) after its two damping jobs and resumed on 2 MPI ranks; both tables must hold identical
# stiffness and damping results (C, status, numerical_error, fit_rms). A stiffness-only config must keep the
# journal fingerprint of earlier versions (the [damping] section is left out of it when disabled); damping
# added to a finished stiffness table with --stiffness-from gives the same table; --damping-from reuses the
# damping jobs of a finished table and computes only those of an added kappa; --retry-failed recomputes the
# failed cases of the source table.
# usage: sweep_damping_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"
mkdir -p "$work"
cat > "$work/damp.toml" <<'TOML'
[axes]
M = [10.0, 20.0]
L = [2.5]
kappa = [0.5, 1.0]
[solver]
grid = 33
[damping]
enabled = true
kappa = [1.0]
t_end = 1.0
TOML
compare() {
    /usr/bin/python3 - "$1" "$2" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
for d in ["/stiffness/delta_inf", "/stiffness/status", "/damping/C", "/damping/status", "/damping/numerical_error",
          "/damping/fit_rms"]:
    if not np.array_equal(a[d][()], b[d][()]):
        sys.exit(f"differs: {d}: {a[d][()]} vs {b[d][()]}")
if a["/damping"].attrs["omega"] != b["/damping"].attrs["omega"] or a["/stiffness/failures"][()] != b["/stiffness/failures"][()]:
    sys.exit("differs: omega or failures attribute")
s = a["/damping/status"][()]
if not (s[0, 0] == -1).all():
    sys.exit(f"kappa = 0.5 has no damping jobs, expected status -1: {s[0, 0]}")
if not (s[1, 0] != -1).all():
    sys.exit(f"kappa = 1 damping jobs missing: {s[1, 0]}")
if not ((s[1, 0] == 0) & (a["/damping/C"][()][1, 0] > 0)).any():
    sys.exit(f"no converged positive damping value: {a['/damping/C'][()]}, status {s}")
print("identical:", sys.argv[1], sys.argv[2], "damping C", a["/damping/C"][()][1, 0], "status", s[1, 0])
PY
}
echo "== damping sweep, 1 rank"
"$exe" sweep "$work/damp.toml" --out "$work/one.h5"
"$exe" info "$work/one.h5"
echo "== 1 rank killed after 2 jobs (the damping jobs go first), then resumed on 2 ranks"
set +e
EHLB_SWEEP_KILL_AFTER=2 "$exe" sweep "$work/damp.toml" --out "$work/res.h5"
rc=$?
set -e
test $rc -ne 0 || { echo "expected the killed run to fail"; exit 1; }
test ! -e "$work/res.h5" || { echo "a killed run must not leave a table"; exit 1; }
journaled=$(cat "$work"/res.h5.journal/part-*.jsonl | wc -l)
echo "journaled after kill: $journaled of 6 jobs"
test "$journaled" -eq 2 || { echo "expected exactly the 2 damping jobs journaled before the kill"; exit 1; }
grep -c '"kind":"damping"' "$work"/res.h5.journal/part-*.jsonl | grep -q ':2$\|^2$' || { echo "the journaled jobs are not the damping jobs"; exit 1; }
mpirun -n 2 "$exe" sweep "$work/damp.toml" --out "$work/res.h5" --resume
compare "$work/one.h5" "$work/res.h5"
echo "== a stiffness-only config has no damping section and no [damping] text in its recorded config"
sed '/^\[damping\]/,$d' "$work/damp.toml" > "$work/stiff.toml"
"$exe" sweep "$work/stiff.toml" --out "$work/stiff.h5"
/usr/bin/python3 - "$work/stiff.h5" <<'PY'
import sys, h5py
f = h5py.File(sys.argv[1], "r")
if "/damping" in f:
    sys.exit("stiffness-only table has a damping group")
cfg = f.attrs["sweep_config"]
cfg = cfg.decode() if isinstance(cfg, bytes) else cfg
if "[damping]" in cfg:
    sys.exit("stiffness-only config text records [damping]")
print("stiffness-only table: no damping section, config text without [damping]")
PY
echo "== damping added to the finished stiffness table (--stiffness-from, written in place)"
cp "$work/stiff.h5" "$work/added.h5"
"$exe" sweep "$work/damp.toml" --out "$work/added.h5" --stiffness-from "$work/added.h5" 2>&1 | tee "$work/added.log"
grep -q "4 stiffness cases taken from" "$work/added.log" || { echo "the stiffness cases were not reused"; exit 1; }
compare "$work/one.h5" "$work/added.h5"
echo "== damping for one more kappa added to the finished table (--stiffness-from and --damping-from)"
sed 's/^kappa = \[1.0\]$/kappa = [0.5, 1.0]/' "$work/damp.toml" > "$work/damp2.toml"
"$exe" sweep "$work/damp2.toml" --out "$work/grown.h5" --stiffness-from "$work/one.h5" --damping-from "$work/one.h5" 2>&1 | tee "$work/grown.log"
grep -q "2 of 4 damping jobs taken from" "$work/grown.log" || { echo "the kappa = 1 damping jobs were not reused"; exit 1; }
grep -q "4 stiffness cases taken from" "$work/grown.log" || { echo "the stiffness cases were not reused"; exit 1; }
/usr/bin/python3 - "$work/one.h5" "$work/grown.h5" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
for d in ["/damping/C", "/damping/status", "/damping/numerical_error", "/damping/fit_rms", "/damping/estimate_grid"]:
    if not np.array_equal(a[d][()][1], b[d][()][1]):
        sys.exit(f"kappa = 1 damping changed: {d}: {a[d][()][1]} vs {b[d][()][1]}")
if not np.array_equal(a["/stiffness/delta_inf"][()], b["/stiffness/delta_inf"][()]):
    sys.exit("stiffness changed")
s = b["/damping/status"][()][0, 0]
if (s == -1).any() or not (b["/damping/C"][()][0, 0] > 0).any():
    sys.exit(f"kappa = 0.5 damping not computed: status {s}, C {b['/damping/C'][()][0, 0]}")
print("kappa = 1 damping reused exactly; kappa = 0.5 computed: C", b["/damping/C"][()][0, 0], "status", s)
PY
echo "== --stiffness-from refuses a table of other solver settings"
sed 's/^grid = 33/grid = 65/' "$work/damp.toml" > "$work/damp65.toml"
set +e
"$exe" sweep "$work/damp65.toml" --out "$work/bad.h5" --stiffness-from "$work/stiff.h5" 2> "$work/bad.log"
rc=$?
set -e
test $rc -ne 0 && grep -q "stiffness-from" "$work/bad.log" && test ! -e "$work/bad.h5" ||
    { echo "a mismatched --stiffness-from table was not refused cleanly"; cat "$work/bad.log"; exit 1; }
echo "== --retry-failed stiffness recomputes the failed cases of the source table and reuses the others"
cat > "$work/fail.toml" <<'TOML'
[axes]
M = [20.0, 5000.0]
L = [0.0]
kappa = [1.0]
[solver]
grid = 33
TOML
"$exe" sweep "$work/fail.toml" --out "$work/fail.h5"
"$exe" sweep "$work/fail.toml" --out "$work/retried.h5" --stiffness-from "$work/fail.h5" --retry-failed stiffness 2>&1 | tee "$work/retried.log"
grep -q "1 stiffness cases taken from" "$work/retried.log" && grep -q "1 failed cases (stiffness) not taken" "$work/retried.log" &&
    grep -q "1 already journaled, 1 to run" "$work/retried.log" ||
    { echo "the failed case (M = 5000 on 33^2) was not left out of the reused cases"; exit 1; }
/usr/bin/python3 - "$work/fail.h5" "$work/retried.h5" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r") for p in sys.argv[1:3])
s = a["/stiffness/status"][()].ravel()
if not (s[0] == 0 and s[1] != 0):
    sys.exit(f"expected M = 20 converged and M = 5000 failed on 33^2: status {s}")
for d in ["/stiffness/delta_inf", "/stiffness/status", "/stiffness/hc", "/stiffness/failures"]:
    if not np.array_equal(a[d][()], b[d][()]):
        sys.exit(f"differs after the retry: {d}: {a[d][()]} vs {b[d][()]}")
print("retried (deterministic) table equals the original: status", b["/stiffness/status"][()].ravel())
PY
set +e
"$exe" sweep "$work/stiff.toml" --out "$work/bad2.h5" --retry-failed stiffness 2> "$work/bad2.log"
rc=$?
set -e
test $rc -ne 0 && grep -q "retry-failed" "$work/bad2.log" && test ! -e "$work/bad2.h5" ||
    { echo "--retry-failed without a source table was not refused"; cat "$work/bad2.log"; exit 1; }
echo "sweep_damping_test: passed"
