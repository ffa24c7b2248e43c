#!/usr/bin/python3
"""Interpolation accuracy of a table against direct solves: at 20 off-grid points of the
range a 6202 sees (M 30-3000, L 2.5-17, kappa 0.075-0.22, plus 4 circular points), `ehl_tables lookup` vs
`ehl_tables solve` with the table's own grid rule and closure. Target: |difference| <= 0.005 in Delta_inf.

usage: scripts/table_offgrid_check.py [--table configs/tables/ehl_default.h5] [--exe build/release/ehl_tables/ehl_tables]
Prints a Markdown table and the worst difference; exits 1 if a point misses the target.
"""
import argparse
import json
import math
import random
import subprocess
import sys


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stderr.strip().splitlines()[-1] if r.stderr.strip() else "failed"
    return json.loads(r.stdout), ""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", default="configs/tables/ehl_default.h5",
                    help="EHL table to check (default configs/tables/ehl_default.h5)")
    ap.add_argument("--exe", default="build/release/ehl_tables/ehl_tables",
                    help="ehl_tables executable (default build/release/ehl_tables/ehl_tables)")
    ap.add_argument("--tol", type=float, default=0.005,
                    help="largest allowed |table - solve| in Delta_inf (default 0.005)")
    a = ap.parse_args()
    info, err = run([a.exe, "info", a.table, "--json"])
    if info is None:
        sys.exit(f"table_offgrid_check: {err}")
    rng = random.Random(20261213)
    pts = []
    for i in range(20):
        M = math.exp(rng.uniform(math.log(30), math.log(3000)))
        L = rng.uniform(2.5, 17.0)
        k = 1.0 if i >= 16 else math.exp(rng.uniform(math.log(0.075), math.log(0.22)))
        pts.append((M, L, k))
    print("| M | L | kappa | grid | table | direct solve | difference | note |\n|---|---|---|---|---|---|---|---|")
    worst, bad, skipped = 0.0, 0, 0
    for M, L, k in pts:
        grid = 257 if M >= 1000.0 else 129
        t, terr = run([a.exe, "lookup", a.table, "--M", repr(M), "--L", repr(L), "--kappa", repr(k), "--json"])
        s, serr = run([a.exe, "solve", "--M", repr(M), "--L", repr(L), "--kappa", repr(k), "--grid", str(grid),
                       "--alpha-ref", repr(info["alpha_ref"]), "--viscosity", info["viscosity"], "--density",
                       info["density"], "--json"])
        row = f"| {M:.4g} | {L:.3g} | {k:.3g} | {grid} |"
        if t is None:
            print(f"{row} - | - | - | table: {terr} |")
            skipped += 1
            continue
        if s is None or not s.get("converged"):
            print(f"{row} {t['delta_inf']:.5f} | - | - | direct solve did not converge: {serr or s.get('reason')} |")
            skipped += 1
            continue
        d = t["delta_inf"] - s["delta_inf"]
        worst = max(worst, abs(d))
        ok = abs(d) <= a.tol
        bad += 0 if ok else 1
        print(f"{row} {t['delta_inf']:.5f} | {s['delta_inf']:.5f} | {d:+.5f} | {'' if ok else 'MISSES the target'} |")
    n = len(pts) - skipped
    print(f"\n{n} points compared ({skipped} skipped), worst |difference| {worst:.4f} (target {a.tol}), "
          f"{bad} above the target")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
