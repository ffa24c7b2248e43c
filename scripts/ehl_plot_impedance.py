#!/usr/bin/python3
"""Dynamic stiffness k(w) and damping C(w) of the EHL contact from `ehl_tables impedance` runs.

Usage: scripts/ehl_plot_impedance.py DIR OUT.csv OUT.png

Reads DIR/impedance/g<grid>_w<w>.csv (one `ehl_tables impedance --out` file per grid and frequency, as
written by `scripts/ehl_damping_validate.sh impedance`), merges them into OUT.csv (grid, w, omega_equiv, k, C,
k0, C0, converged, ...) and plots C(w) and k(w) per grid, with the w -> 0 limits C0, k0 from steady solves
(the comment line of each file) at w = 0, and, where DIR/*.jsonl hold free-release fits of the same case
(M = 200, L = 10, kappa = 1: `ehl_tables transient --json`), their least-squares C and the C of their
logarithmic decrement (2 zeta_log sqrt(k)/Omega) at w = Omega sqrt(k).
"""
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_run(path):
    """Rows and the w -> 0 limits of one impedance CSV."""
    with open(path) as f:
        lines = f.read().splitlines()
    comments = [l[2:] for l in lines if l.startswith("# ")]
    body = [l for l in lines if not l.startswith("#")]
    rows = list(csv.DictReader(body))
    text = " ".join(comments)
    k0 = re.search(r"k0 = ([-+0-9.eE]+)", text)
    c0 = re.search(r"C0 = ([-+0-9.eE]+)", text)
    grid = re.search(r'"grid":\s*(\d+)', text)
    return rows, (float(k0.group(1)) if k0 else None), (float(c0.group(1)) if c0 else None), (
        int(grid.group(1)) if grid else None)


def free_release_points(d):
    """(grid, w, C, C_log, Omega) of free-release fits of M = 200, L = 10, kappa = 1 in d/*.jsonl."""
    pts = []
    for path in glob.glob(os.path.join(d, "*.jsonl")):
        for line in open(path):
            line = line.strip()
            if not line:
                continue
            try:
                j = json.loads(line)
            except ValueError:
                continue
            if j.get("command") != "transient" or not j.get("converged") or j.get("quasi_static"):
                continue
            if (j.get("M"), j.get("L"), j.get("kappa")) != (200.0, 10.0, 1.0) or not j.get("stiffness"):
                continue
            if abs(j.get("alpha_ref", 0) - 2.2e-8) > 1e-12 or j.get("velocity", 0) != 0:
                continue
            k = j["stiffness"]
            c_log = 2.0 * j.get("zeta_log", 0.0) * k ** 0.5 / j["omega"]  # log decrement as a C of eq 8
            pts.append((j["grid"], j["omega"] * k ** 0.5, j["C"], c_log, j["omega"]))
    return sorted(set(pts))


def main(argv):
    if len(argv) != 4 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) > 1 and argv[1] in ("-h", "--help") else 2
    d, out_csv, out_png = argv[1:]
    files = sorted(glob.glob(os.path.join(d, "impedance", "g*_w*.csv")))
    if not files:
        print(f"ehl_plot_impedance: no impedance runs in {d}/impedance", file=sys.stderr)
        return 1
    merged = []
    limits = {}
    for path in files:
        rows, k0, c0, grid = read_run(path)
        if grid is None:
            grid = int(re.search(r"g(\d+)_", os.path.basename(path)).group(1))
        limits[grid] = (k0, c0)
        for r in rows:
            merged.append({"grid": grid, "w": float(r["w"]), "omega_equiv": float(r["omega_equiv"]),
                           "k": float(r["k"]), "C": float(r["C"]), "k0": k0, "C0": c0,
                           "second_harmonic": float(r["second_harmonic"]), "fit_rms": float(r["fit_rms"]),
                           "steps": int(float(r["steps"])), "converged": int(float(r["converged"])),
                           "wall_s": float(r["wall_s"]), "reason": r.get("reason", "")})
    merged.sort(key=lambda r: (r["grid"], r["w"]))
    tmp = out_csv + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(merged[0].keys()))
        w.writeheader()
        w.writerows(merged)
    os.replace(tmp, out_csv)

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.5, 7.5), sharex=True)
    for grid in sorted(limits):
        rs = [r for r in merged if r["grid"] == grid and r["converged"]]
        k0, c0 = limits[grid]
        ws = ([0.0] if c0 is not None else []) + [r["w"] for r in rs]
        ax1.plot(ws, ([c0] if c0 is not None else []) + [r["C"] for r in rs], "o-", label=f"forced, {grid}$^2$")
        ax2.plot(ws, ([k0] if k0 is not None else []) + [r["k"] for r in rs], "o-", label=f"forced, {grid}$^2$")
    free = free_release_points(d)
    for grid in sorted({p[0] for p in free}):
        fp = [p for p in free if p[0] == grid]
        ax1.plot([p[1] for p in fp], [p[2] for p in fp], "k^" if grid == 129 else "kv", mfc="none",
                 label=f"free release, least-squares fit (paper's method), {grid}$^2$")
        ax1.plot([p[1] for p in fp if p[3] > 0], [p[3] for p in fp if p[3] > 0], "ks" if grid == 129 else "kD",
                 mfc="none", label=f"free release, logarithmic decrement, {grid}$^2$")
    ax1.axhline(0.005, color="grey", ls=":", label="paper, Figure 7 ($\\Omega$ = 2.5): C ~ 0.005")
    ax1.axhline(0.0066, color="grey", ls="--", label="eq 11 ($\\Omega$ = 5.13): 0.0066")
    ax1.set_ylabel("damping C(w) [-]")
    ax1.set_yscale("log")
    ax1.legend(fontsize=7)
    ax1.set_title("M = 200, L = 10, $\\kappa$ = 1: forced oscillation $\\Delta = \\Delta_\\infty + A \\sin wT$\n"
                  "(w = 0: quasi-static limit from steady solves)", fontsize=9)
    ax2.set_ylabel("dynamic stiffness k(w) = dI/d$\\Delta$ in phase [-]")
    ax2.set_xlabel("w [1/unit T]   (free oscillation of eq 8 at $\\Omega$: w $\\approx \\Omega \\sqrt{k}$; "
                   "$\\Omega$ = 2.5 -> 3.04, 5.13 -> 6.2)")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_png + ".tmp.png", dpi=120)
    os.replace(out_png + ".tmp.png", out_png)
    print(f"wrote {out_csv}, {out_png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
