#!/usr/bin/env bash
# scripts/refit_damping.py (CTest label unit, ~25 s). 1. Against the C++ fit: a short real run (ehl_tables
# transient, 65^2, M = 200, L = 10, Omega = 2.5, T = 4): the script's independent Newmark + Newton model and least
# squares with the run's own spring must reproduce the run's C to 1e-4 relative. 2. A synthetic transient file: the
# Delta(T) history is the
# spring-damper model eq 8 with the paper's eq 6 spring and a known C (made by the script's own Newmark model,
# at the run's time levels), the file's "solver" spring samples are eq 6 values at loads around M. Both refits
# must recover C (eq6: to 1e-5 relative; solver: its cubic in ln M stands in for eq 6, to 1e-3), the spring
# equilibria must be eq 6's Delta_inf(M), and a file without the histories must be refused with a message.
# usage: refit_damping_test.sh <ehl_tables> <workdir>
set -euo pipefail
exe="$1"
work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
PY=/usr/bin/python3
rm -rf "$work"
mkdir -p "$work"
"$exe" transient --M 200 --L 10 --kappa 1 --omega 2.5 --grid 65 --t-end 4 --out "$work/cxx.h5" > /dev/null
"$PY" "$here/../../scripts/refit_damping.py" "$work/cxx.h5" --csv "$work/cxx.csv"
"$PY" - "$work" <<'PY'
import csv, sys, h5py
w = sys.argv[1]
rows = {r["spring"]: r for r in csv.DictReader(open(f"{w}/cxx.csv"))}
C_cxx = float(h5py.File(f"{w}/cxx.h5", "r").attrs["C"])
C_py = float(rows["solver"]["C"])
assert C_cxx > 0 and abs(C_py / C_cxx - 1) < 1e-4, (C_py, C_cxx)
print(f"refit_damping_test: C of the C++ fit {C_cxx:.8g}, of the script {C_py:.8g}")
PY
"$PY" - "$work" "$here/../../scripts" <<'PY'
import sys
sys.path.insert(0, sys.argv[2])
import h5py, numpy as np
import refit_damping as rd
w = sys.argv[1]
M, L, omega, C, dT = 200.0, 10.0, 2.5, 0.0070, 0.046875
T = np.arange(0, 214) * dT
dinf = lambda Mp: rd.eq6_delta_inf(Mp, L)
force = rd.make_spring(dinf, M)
D = rd.simulate(force, omega, C, T, dinf(M)[0] - 0.05, 0.0)
Ms = M * np.array([0.9, 0.95, 1.0, 1.05, 1.1])
with h5py.File(f"{w}/run.h5", "w") as f:
    f["history/T"] = T
    f["history/delta"] = D
    f["history/velocity"] = np.zeros_like(T)
    f["spring/M"] = Ms
    f["spring/delta_inf"] = np.array([dinf(m)[0] for m in Ms])
    for k, v in dict(M=M, L=L, kappa=1.0, omega=omega, C=C).items():
        f.attrs[k] = v
with h5py.File(f"{w}/bad.h5", "w") as f:
    f["history/T"] = T
PY
"$PY" "$here/../../scripts/refit_damping.py" "$work/run.h5" --csv "$work/refit.csv" | tee "$work/refit.log"
"$PY" - "$work" <<'PY'
import csv, sys
rows = {r["spring"]: r for r in csv.DictReader(open(f"{sys.argv[1]}/refit.csv"))}
C = 0.0070
eq6 = 1 - ((4 - 2.0) ** 7 + (3.5 + 1.0) ** 7) ** (1 / 7) * 200.0 ** -(0.6 + 0.6 * 13 ** -0.5)
assert set(rows) == {"solver", "eq6"}, rows
assert abs(float(rows["eq6"]["C"]) / C - 1) < 1e-5, rows["eq6"]
assert abs(float(rows["solver"]["C"]) / C - 1) < 1e-3, rows["solver"]
for r in rows.values():
    assert abs(float(r["equilibrium"]) - eq6) < 1e-6, r
    assert float(r["fit_rms"]) < 1e-4, r
print("refit_damping_test: C recovered:", {k: r["C"] for k, r in rows.items()})
PY
set +e
"$PY" "$here/../../scripts/refit_damping.py" "$work/bad.h5" > "$work/bad.out" 2> "$work/bad.err"
rc=$?
set -e
test $rc -ne 0 && grep -q "has no /history/delta" "$work/bad.err" ||
    { echo "a file without the histories was not refused"; cat "$work/bad.err"; exit 1; }
echo "refit_damping_test: passed"
