#!/usr/bin/python3
"""Side-by-side report of scripts/reproduce_paper.sh: the paper's tables and key numbers next to ours.

usage: scripts/paper_report.py DIR [--quick 0|1] [--total-s S] [--table TABLE.h5]

Reads the outputs that reproduce_paper.sh left in DIR (ehl/*.json, bearing/*.json, bearing/sweep/sweep.csv,
the EHL table) and writes DIR/report.md and DIR/key_numbers.json (flat name -> value, checked by
tests/regression/check_paper.py against tests/regression/paper_golden.json).
"""
import argparse
import csv
import datetime
import importlib.util
import json
import math
import os
import platform
import subprocess

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
_spec = importlib.util.spec_from_file_location("plot_tables", os.path.join(HERE, "plot_tables.py"))
_pt = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(_pt)
delta_fit = _pt.fit  # the paper's corrected fits, eqs 6, 23-26 (docs/physics_conventions.md, Corrected equations)

TABLE1 = [("tilting", 0.8), ("axial", 3.3), ("radial", 9.0), ("flexural out-of-plane", 11.8),
          ("flexural in-plane", 12.7)]  # kHz, 60 N axial, 0 rpm
TABLE2 = [("tilting", 1.0, 0.001), ("axial", 3.8, 0.02), ("radial", 9.8, 0.06),
          ("flexural out-of-plane", 11.8, 0.01), ("flexural in-plane", 13.6, 0.07)]  # kHz, zeta; 100 N, c = 100
C_PAPER_FIG7 = 0.005  # C(M = 200, L = 10), Omega = 2.5, kappa = 1


def eq11(M, L):
    return (0.98 - L / 60.0) * M ** (-0.83 - L / 125.0)


def load(path):
    with open(path) as f:
        return json.load(f)


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}g}"


def ratio(a, b):
    return a / b if (a is not None and b not in (None, 0)) else None


def first_by_label(modes, need_excited=False):
    out = {}
    for m in modes:
        if need_excited and not m.get("excited", True):
            continue
        out.setdefault(m["label"], m)
    return out


def read_csv(path):
    """Numeric columns of a CSV file written by the tools (text columns, e.g. notes, are left out)."""
    rows = list(csv.reader(line for line in open(path) if not line.startswith("#")))
    names, body = rows[0], [r for r in rows[1:] if r]
    out = {}
    for i, n in enumerate(names):
        try:
            out[n] = np.array([float(r[i]) for r in body])
        except ValueError:
            continue
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="output directory of scripts/reproduce_paper.sh (its --out)")
    ap.add_argument("--quick", type=int, default=0, help="1 for a --quick run (coarse grids), 0 for full (default 0)")
    ap.add_argument("--total-s", type=float, default=None, help="total run time [s] to state in the report")
    ap.add_argument("--table", default=None, help="EHL table (HDF5) the run used: its nodes are compared with the "
                    "fits, and its damping section gives the Figure 8 points when DIR/ehl/fig8.jsonl is absent")
    a = ap.parse_args()
    d = a.dir
    key = {}
    md = []
    mode = "quick (coarse grids)" if a.quick else "full"
    commit = subprocess.run(["git", "-C", HERE, "rev-parse", "--short=12", "HEAD"], capture_output=True,
                            text=True).stdout.strip() or "unknown"
    md.append("# Paper reproduction report\n")
    md.append(f"Wijnant, Wensing & van Nijen, *The influence of lubrication on the dynamic behaviour of ball "
              f"bearings* (J. Sound Vib. 1999), reproduced by `scripts/reproduce_paper.sh` ({mode} mode). "
              f"Generated {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC, commit {commit}, "
              f"{platform.node()} ({os.cpu_count()} cores)"
              + (f", total {a.total_s:.0f} s" if a.total_s is not None else "") + ".\n")
    md.append("Paper values are read from the scanned paper (its errata: docs/physics_conventions.md, Corrected "
              "equations); the 6202 geometry is a reconstruction (the paper does not give it; "
              "docs/physics_conventions.md, Reference bearing 6202), so differences of some percent in the "
              "structural numbers are expected. Nothing here is tuned to the paper.\n")
    table = a.table
    if table:
        md.append(f"EHL table: `{os.path.relpath(table, os.path.dirname(HERE))}`.\n")

    # --- Table 1
    t1 = load(os.path.join(d, "bearing", "table1.json"))
    m1 = first_by_label(t1["modes"])
    md.append("## Table 1: eigenfrequencies of the 6202, 60 N axial, 0 rpm\n")
    md.append("| mode | paper [kHz] | ours [kHz] | ours / paper |\n|---|---|---|---|")
    for label, fp in TABLE1:
        f = m1[label]["f_hz"] / 1e3 if label in m1 else None
        key[f"table1.{label}.f_khz"] = f
        md.append(f"| {label} | {fp} | {fmt(f)} | {fmt(ratio(f, fp))} |")
    md.append("")

    # --- Table 2
    t2 = load(os.path.join(d, "bearing", "table2.json"))
    m2 = first_by_label(t2["modes"], need_excited=True)
    md.append("## Table 2: modal damping, 100 N axial, 0 rpm, c = 100 N s/m per contact\n")
    md.append(f"Newmark run: {t2['newmark']['steps']} steps of {t2['newmark']['dt_s'] * 1e6:.3g} us "
              f"({t2['newmark']['steps_per_s']:.0f} steps/s), random force on {t2['excitation']}, FRF "
              f"resolution {t2['frf_resolution_hz']:.3g} Hz. `*`: the half-power band spans fewer than 4 FRF "
              "lines, so the FRF estimates are an upper bound set by the resolution; the eigenvalue value "
              "(complex modes of the linearised damped system) is then the one to read.\n")
    md.append("| mode | paper f [kHz] | ours f [kHz] | paper zeta | zeta eigen | zeta real part (eq 22) | "
              "zeta half power | eigen / paper |\n|---|---|---|---|---|---|---|---|")
    for label, fp, zp in TABLE2:
        m = m2.get(label)
        if m is None:
            md.append(f"| {label} | {fp} | - | {zp} | - | - | - | - |")
            continue
        star = "" if m.get("resolved") else "*"
        key[f"table2.{label}.f_khz"] = m["f_hz"] / 1e3
        key[f"table2.{label}.zeta_eigen"] = m["zeta_eigen"]
        md.append(f"| {label} | {fp} | {m['f_hz'] / 1e3:.3g} | {zp} | {fmt(m['zeta_eigen'])} | "
                  f"{fmt(m['zeta_real_part'])}{star if m['zeta_real_part'] is not None else ''} | "
                  f"{fmt(m['zeta_half_power'])}{star if m['zeta_half_power'] is not None else ''} | "
                  f"{fmt(ratio(m['zeta_eigen'], zp))} |")
    md.append("")

    # --- EHL key numbers
    md.append("## Key EHL numbers\n")
    md.append("| quantity | paper | ours | ours / paper | note |\n|---|---|---|---|---|")
    f7 = load(os.path.join(d, "ehl", "fig7.json"))
    key["fig7.C"] = f7["C"]
    note = f"grid {f7['grid']}^2, dT {f7['dt']:.3g}, fit rms {f7['C_fit_rms']:.2g}"
    if "numerical_error" in f7 and f7.get("numerical_error"):
        note += f", estimated numerical part {f7['numerical_error']:.2g} (status {f7['status']})"
    md.append(f"| C(M = 200, L = 10), Omega = 2.5, kappa = 1 | {C_PAPER_FIG7} | {f7['C']:.3g} | "
              f"{f7['C'] / C_PAPER_FIG7:.3g} | {note} |")
    md.append(f"| same, eq 11 (fit at Omega = 5.13) | {eq11(200, 10):.3g} | {f7['C']:.3g} | "
              f"{f7['C'] / eq11(200, 10):.3g} | eq 11 is the paper's fit of its Figure 8 |")
    f3 = load(os.path.join(d, "ehl", "fig3.json"))
    key["fig3.delta_inf"] = f3["delta_inf"]
    key["fig3.hc"] = f3["hc"]
    dfit = delta_fit(250.0, 10.0, 0.05)
    md.append(f"| Delta_inf(250, 10, kappa 0.05) (Figure 3 case) | {dfit:.3g} (eq 23-26 fit) | "
              f"{f3['delta_inf']:.3g} | {f3['delta_inf'] / dfit:.3g} | grid {f3['grid']}^2, "
              f"{'converged' if f3['converged'] else 'NOT converged'} |")
    if table:
        with h5py.File(table, "r") as f:
            M, L, K = f["/axes/M"][()], f["/axes/L"][()], f["/axes/kappa"][()]
            dl, st = f["/stiffness/delta_inf"][()], f["/stiffness/status"][()]
        for kappa in (1.0, 0.22, 0.05):
            if not np.any(np.isclose(K, kappa)):
                continue
            ik = int(np.argmin(abs(K - kappa)))
            for Mq, Lq in ((50.0, 5.0), (200.0, 10.0), (1000.0, 10.0)):
                iM = int(np.argmin(abs(np.log(M / Mq))))
                iL = int(np.argmin(abs(L - Lq)))
                fitv = delta_fit(M[iM], L[iL], kappa)
                if st[ik, iL, iM] != 0:
                    md.append(f"| Delta_inf({M[iM]:.4g}, {L[iL]:g}, kappa {kappa:g}) | {fitv:.3g} | failed | - | "
                              "table case not converged |")
                    continue
                v = dl[ik, iL, iM]
                key[f"table.delta_inf.k{kappa:g}.M{M[iM]:.4g}.L{L[iL]:g}"] = float(v)
                md.append(f"| Delta_inf({M[iM]:.4g}, {L[iL]:g}, kappa {kappa:g}) | {fitv:.3g} (fit) | {v:.3g} | "
                          f"{v / fitv:.3g} | table node; 1 - Delta: ours / fit {(1 - v) / (1 - fitv):.3g} |")
    md.append("")

    # --- C vs eq 11
    rows = []
    jl = os.path.join(d, "ehl", "fig8.jsonl")
    if os.path.exists(jl) and os.path.getsize(jl) > 0:
        for line in open(jl):
            r = json.loads(line)
            if r.get("converged"):
                rows.append((r["M"], r["L"], r["C"], r.get("numerical_error", 0.0), r.get("status", "")))
    elif table:
        with h5py.File(table, "r") as f:
            if "/damping" in f:
                M, L, K = f["/axes/M"][()], f["/axes/L"][()], f["/axes/kappa"][()]
                ik = int(np.argmin(abs(K - 1.0)))
                C, st, ne = (f["/damping/" + n][()][ik] for n in ("C", "status", "numerical_error"))
                for iL in range(len(L)):
                    for iM in range(len(M)):
                        if st[iL, iM] in (0, 4):
                            rows.append((M[iM], L[iL], C[iL, iM], ne[iL, iM],
                                         "flagged" if st[iL, iM] == 4 else "converged"))
    if rows:
        md.append("## C against eq 11 (Figure 8 points, kappa = 1, Omega = 5.13)\n")
        md.append("| M | L | C ours | numerical part | C eq 11 | ours / eq 11 | status |\n|---|---|---|---|---|---|---|")
        rs, rs_in = [], []  # all points; those in the target range M in [19.9, 500] (the 19.9 node ~ 20)
        for M_, L_, C_, e_, s_ in sorted(rows, key=lambda r: (r[1], r[0])):
            q = C_ / eq11(M_, L_)
            rs.append(q)
            if 19.0 <= M_ <= 500.0 and L_ <= 10.0:
                rs_in.append(q)
            key[f"fig8.C.M{M_:.4g}.L{L_:g}"] = float(C_)
            md.append(f"| {M_:.4g} | {L_:g} | {C_:.3g} | {e_:.2g} | {eq11(M_, L_):.3g} | {q:.3g} | {s_} |")
        md.append(f"\nours / eq 11 over {len(rs)} points: {min(rs):.3g} .. {max(rs):.3g}"
                  + (f"; over the {len(rs_in)} points with M <= 500: {min(rs_in):.3g} .. {max(rs_in):.3g}" if rs_in else "")
                  + " (acceptance target: within 30 % for M in [20, 500], L in [0, 10]).\n")

    # --- Figure 10 numbers
    sw = read_csv(os.path.join(d, "bearing", "sweep", "sweep.csv"))
    sp = sw["speed_rpm"]
    md.append("## Figure 10: lubricated / dry eigenfrequency ratio\n")
    dpath = os.path.join(d, "bearing", "sweep_dynamic", "sweep.csv")
    dw = read_csv(dpath) if os.path.exists(dpath) else None
    if dw is not None:
        md.append("Ours with the static contact spring (the paper's model) and with the contacts' dynamic stiffness "
                  "k(w) at each mode's own frequency (`contact.stiffness = dynamic`, the table's impedance "
                  "section; docs/paper_reproduction.md, Figures 10-12).\n")
        md.append("| mode | paper at 6000 rpm (read from Figure 10) | ours at 6000 rpm | ours at 12000 rpm "
                  "| ours, dynamic k(w), 6000 rpm | ours, dynamic k(w), 12000 rpm |\n|---|---|---|---|---|---|")
    else:
        md.append("| mode | paper at 6000 rpm (read from Figure 10) | ours at 6000 rpm | ours at 12000 rpm |\n|---|---|---|---|")
    paper10 = {"tilting_1": "> 1", "axial_1": "< 1", "radial_1": "> 1", "flexural_in_plane_1": "~ 1",
               "flexural_out_of_plane_1": "~ 1"}
    for name, pv in paper10.items():
        col = "ratio_" + name
        if col not in sw:
            continue
        r6 = float(np.interp(6000.0, sp, sw[col]))
        r12 = float(sw[col][-1])
        key[f"fig10.{name}.ratio_6000"] = r6
        row = f"| {name.replace('_', ' ')} | {pv} | {r6:.4f} | {r12:.4f} |"
        if dw is not None and col in dw:
            d6 = float(np.interp(6000.0, dw["speed_rpm"], dw[col]))
            key[f"fig10.{name}.ratio_dynamic_6000"] = d6
            row += f" {d6:.4f} | {float(dw[col][-1]):.4f} |"
        md.append(row)
    md.append("")

    # --- Captions
    cap = os.path.join(HERE, "paper_captions.md")
    md.append(open(cap).read())
    t = os.path.join(d, "timings.txt")
    if os.path.exists(t):
        md.append("## Time per step\n")
        md.append("| step | wall s |\n|---|---|")
        for line in open(t):
            name, _, s = line.strip().rpartition(":")
            md.append(f"| {name} | {s} |")
        md.append("")
    with open(os.path.join(d, "report.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    clean = {k: (float(v) if v is not None else None) for k, v in key.items()}
    with open(os.path.join(d, "key_numbers.json"), "w") as f:
        json.dump(clean, f, indent=1, sort_keys=True)
    print("wrote", os.path.join(d, "report.md"), "and key_numbers.json")


if __name__ == "__main__":
    main()
