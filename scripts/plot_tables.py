#!/usr/bin/python3
"""Figures 4 and 5 of the paper from this project's outputs.

usage: scripts/plot_tables.py --table configs/tables/ehl_default.h5 [--contact results/6202/contact] [--out DIR]

fig4_delta_inf.png: Delta_inf vs M per L for kappa = 1, 0.22, 0.05 (table points, converged cases only)
                    against the paper's corrected fits (eqs 6, 23-26).
fig5_stiffness.png: the 6202 inner-contact stiffness vs approach, EHL vs dry (from contact_stiffness.csv
                    of `bearing_sim contact`).
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def fit(M, L, kappa):
    if abs(kappa - 1.0) < 1e-9:
        p = ((4 - 0.2 * L) ** 7 + (3.5 + 0.1 * L) ** 7) ** (1 / 7)
        q = -(0.6 + 0.6 * (L + 3) ** -0.5)
    elif abs(kappa - 0.22) < 1e-9:
        p = ((13.6 - 0.6 * L) ** 5 + (10 + 0.14 * L) ** 5) ** (1 / 5)
        q = -((0.19 + (0.88 - 0.028 * L) ** 5) ** (1 / 5))
    else:
        p = 47.6 - 3.35 * L + 0.20 * L ** 2 - 0.0036 * L ** 3
        q = -(((0.752 - 0.04 * L + 0.0005 * L ** 2) ** 3 + (0.8 - 0.002 * L) ** 3) ** (1 / 3))
    return 1 - p * M ** q


def fig4(table, out):
    with h5py.File(table, "r") as f:
        M, L, K = f["/axes/M"][()], f["/axes/L"][()], f["/axes/kappa"][()]
        d, st = f["/stiffness/delta_inf"][()], f["/stiffness/status"][()]
    kappas = [k for k in (1.0, 0.22, 0.05) if np.any(np.isclose(K, k))]
    if not kappas:
        sys.exit("plot_tables: the table has none of kappa = 1, 0.22, 0.05")
    fig, axes = plt.subplots(1, len(kappas), figsize=(5 * len(kappas), 4.2), squeeze=False)
    Ms = np.geomspace(5, 2000, 100)
    for ax, kappa in zip(axes[0], kappas):
        ik = int(np.argmin(abs(K - kappa)))
        for iL, l in enumerate(L):
            if l not in (0.0, 1.0, 2.5, 5.0, 10.0, 25.0):
                continue
            ok = st[ik, iL] == 0
            (line,) = ax.plot(Ms, fit(Ms, l, kappa), "-", lw=1)
            ax.plot(M[ok], d[ik, iL, ok], "o", ms=3, color=line.get_color(), label=f"L = {l:g}")
        ax.set_xscale("log")
        ax.set_xlim(4, 2.5e4)
        ax.set_ylim(max(-2.0, ax.get_ylim()[0]), 1.05)
        ax.set_xlabel("M [-]")
        ax.set_ylabel(r"$\Delta_\infty$ [-]")
        ax.set_title(f"kappa = {kappa:g}: table (points) vs paper fit (lines)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out, "fig4_delta_inf.png")
    fig.savefig(path, dpi=130)
    print("plot_tables: wrote", path)


def fig5(contact, out):
    path = os.path.join(contact, "contact_stiffness.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_tables: {path} not found (run bearing_sim contact first)")
    with open(path) as fh:
        lines = [ln for ln in fh if not ln.startswith("#")]
    a = np.genfromtxt(lines, delimiter=",", names=True)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for rpm in np.unique(a["speed_rpm"]):
        s = a[a["speed_rpm"] == rpm]
        ax.plot(s["approach_m"] * 1e6, s["k_ehl_N_per_m"] / 1e6, "-",
                label=f"EHL, {rpm:g} rpm (L = {s['L'][0]:.1f})")
    s = a[a["speed_rpm"] == a["speed_rpm"][0]]
    ax.plot(s["approach_m"] * 1e6, s["k_dry_N_per_m"] / 1e6, "k--", label="dry (Hertz)")
    # the paper's window: negative approaches (film thicker than the elastic approach) down to about the
    # largest positive one; at vanishing load the EHL approach goes far negative (thick film) with ~0 stiffness
    amax = float(np.max(a["approach_m"])) * 1e6
    ax.set_xlim(-1.5 * amax, 1.05 * amax)
    ax.set_xlabel("approach [um]")
    ax.set_ylabel("contact stiffness [N/um]")
    ax.set_title("Figure 5: 6202 inner-contact stiffness, EHL vs dry")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    p = os.path.join(out, "fig5_stiffness.png")
    fig.savefig(p, dpi=130)
    print("plot_tables: wrote", p)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", help="EHL table (HDF5)")
    ap.add_argument("--contact", help="output directory of bearing_sim contact")
    ap.add_argument("--out", default=".", help="directory for the PNGs")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.table:
        fig4(a.table, a.out)
    if a.contact:
        fig5(a.contact, a.out)
    if not (a.table or a.contact):
        ap.error("give --table and/or --contact")


if __name__ == "__main__":
    main()
