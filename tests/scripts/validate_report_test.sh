#!/usr/bin/env bash
# scripts/ehl_validate_report.py on a synthetic scripts/ehl_validate.sh output (CTest label unit): every
# section with solves that failed to run ({"failed_args": ...} lines, as ehl_validate.sh writes them) and an
# unreadable line must give a report that lists them, instead of a KeyError; the inlet scan must find the
# inlet at which Delta_inf crosses the fit (or none).
# usage: validate_report_test.sh <workdir>
set -euo pipefail
work="$1"
here="$(cd "$(dirname "$0")" && pwd)"
PY=/usr/bin/python3
rm -rf "$work"
mkdir -p "$work"
"$PY" - "$work" "$here/../../scripts" <<'PY'
import json, sys
w = sys.argv[1]


def ok(M, L, k, g, a=2.2e-8, d=0.9, **kw):
    r = dict(M=M, L=L, kappa=k, grid=g, alpha_ref=a, delta_inf=d, hc=0.1, hmin=0.05, pmax=1.1, hc_moes=1.0,
             converged=True, status="converged", cycles=10, wall_s=0.1,
             domain=dict(x_in=-4.5, x_out=1.5, y_half=3.0))
    r.update(kw)
    return json.dumps(r)


def bad(a):
    return json.dumps({"failed_args": a})


files = {
    "grid": [ok(200, 10, 1, 65, d=0.937), ok(200, 10, 1, 129, d=0.924), bad("--M 200 --L 10 --kappa 1 --grid 257")],
    "nijenbanning": [ok(20, 5, 1, 257), bad("--M 50 --L 5 --kappa 1 --grid 257 --viscosity barus")],
    "fits": [ok(20, 0, 1, 257), bad("--M 50 --L 0 --kappa 1 --grid 257"), bad("--M 50 --L 1 --kappa 0.22 --grid 257")],
    "closure": [ok(200, 10, 1, 257), bad("--M 200 --L 10 --kappa 1 --grid 257 --alpha-ref 4.4e-8")],
    "domain": [bad("--M 50 --L 5 --kappa 0.05 --grid 257 --x-in -6"), "{truncated"],
    "sweep": [ok(5, 0, 1, 129), bad("--M 10 --L 0 --kappa 1 --grid 129")],
}
# inlet scan (lines shuffled, as xargs -P writes them): case M = 200 crosses the fit once between -3 (+0.02)
# and -3.5 (-0.005) -> -3.40 by linear interpolation (the midpoint would give -3.25); its non-converged solve at
# -5 (+0.05) must not add crossings; M = 500 stays above the fit (none) with a non-converged default; M = 1000
# crosses twice (-2.75, -4.50); plus the default-rule solves (x_in -4.6) and a failed solve
sys.path.insert(0, sys.argv[2])
import random
from ehl_validate_report import delta_fit, FIXED_INLETS
cases = {200: ((0.03, 0.02, -0.005, -0.02, 0.05, -0.04, -0.05, -0.06), -0.025, True),
         500: ((0.12, 0.11, 0.1, 0.1, 0.1, 0.1, 0.1, 0.09), 0.075, False),
         1000: ((0.01, -0.01, -0.02, -0.01, 0.01, 0.02, 0.02, 0.02), 0.0, False)}
lines = []
for M, (devs, dflt, dflt_conv) in cases.items():
    f = delta_fit(M, 10, 1.0)
    for x, e in zip(FIXED_INLETS, devs):
        conv = not (M == 200 and x == -5.0)
        lines.append(ok(M, 10, 1.0, 257, d=f + e, converged=conv, status="converged" if conv else "max_cycles",
                        domain=dict(x_in=x, x_out=1.5, y_half=3.0)))
    lines.append(ok(M, 10, 1.0, 257, d=f + dflt, converged=dflt_conv, domain=dict(x_in=-4.6, x_out=1.5, y_half=3.0)))
lines.append(bad("--M 200 --L 10 --kappa 1 --grid 257 --x-in -12"))
random.Random(1).shuffle(lines)
files["inlet"] = lines
for name, lines in files.items():
    open("%s/%s.jsonl" % (w, name), "w").write("\n".join(lines) + "\n")
PY
"$PY" "$here/../../scripts/ehl_validate_report.py" "$work" > "$work/report.md"
fail=0
expect() { # count, pattern
    local n
    n=$(grep -cF -- "$2" "$work/report.md" || true)
    if [ "$n" -ne "$1" ]; then echo "FAIL: '$2' found $n times, expected $1"; fail=1; fi
}
expect 6 "solve(s) failed to run"
expect 1 "| -4.60: -0.025 | -3.40 |"
expect 1 "| +0.050 (nc) |"
expect 1 "| -4.60: +0.075 (nc) | none |"
expect 1 "| -2.75, -4.50 |"
expect 1 '`--M 200 --L 10 --kappa 1 --grid 257`'
expect 1 '| 0.22 | 50 | 1 | 257 | `--M 50 --L 1 --kappa 0.22 --grid 257` |'
expect 2 "| failed to run |"
expect 1 "(line 2 of domain.jsonl is not JSON)"
expect 1 "1 converged, 1 failed to run"
if [ $fail -ne 0 ]; then sed 's/^/    | /' "$work/report.md"; exit 1; fi
# the inlet-scan plot of the same synthetic scan (skips the failed solve)
"$PY" "$here/../../scripts/ehl_plot_inlet.py" "$work" | grep -q "(24 solves)" || { echo "FAIL: ehl_plot_inlet.py"; exit 1; }
[ -s "$work/inlet_scan.png" ] || { echo "FAIL: no inlet_scan.png"; exit 1; }
echo "validate report: failed solves listed"
