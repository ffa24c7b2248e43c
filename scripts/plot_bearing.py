#!/usr/bin/python3
"""Plots of a bearing_sim speed sweep (sweep.h5): the paper's Figures 10-12.

usage: scripts/plot_bearing.py RESULTS_DIR [--out DIR] [--dynamic DYN_DIR] [--damping DAMP_DIR]

Writes fig10_frequency_ratio.png (eigenfrequencies lubricated over dry vs shaft speed),
fig11_contact_angle.png and fig12_contact_force.png (with and without centrifugal force).
With --dynamic, Figure 10 also shows (dashed) the ratios of a second sweep run with
contact.stiffness = dynamic (each mode at its own frequency with the contacts' k(w)); speeds where a
contact had no impedance data (static stiffness kept) are left out of those curves, points where a contact's
w lay above the table's last node are drawn open.
When a sweep holds modal damping ratios (analysis.modal_damping = constant or dynamic: /modes/zeta_lubricated),
modal_damping.png shows zeta vs speed per mode: RESULTS_DIR's solid, --damping DAMP_DIR's (a second sweep with
zeta, e.g. the other damping setting) dashed; points where a contact had no C(w) (contact.damping used) or w
lay above the table's last node are drawn open.
"""
import argparse
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="directory with sweep.h5 (bearing_sim sweep/run output)")
    ap.add_argument("--out", help="directory for the PNGs (default: RESULTS)")
    ap.add_argument("--dynamic", help="directory with the sweep.h5 of a contact.stiffness = dynamic run")
    ap.add_argument("--damping", help="directory with the sweep.h5 of a second run with modal damping (dashed)")
    a = ap.parse_args()
    path = os.path.join(a.results, "sweep.h5")
    if not os.path.exists(path):
        sys.exit(f"plot_bearing: {path} not found (run bearing_sim sweep first)")
    out = a.out or a.results
    os.makedirs(out, exist_ok=True)
    with h5py.File(path, "r") as f:
        speed = f["/speed_rpm"][()]
        keys = f["/modes/f_lubricated_hz"].attrs["keys"]
        keys = keys.decode() if isinstance(keys, bytes) else keys
        keys = keys.split(",")
        flub = f["/modes/f_lubricated_hz"][()]
        fdry = f["/modes/f_dry_hz"][()]
        c = {k: f["/contact/" + k][()] for k in f["/contact"].keys()}
        model = f.attrs["contact_model"]
        model = model.decode() if isinstance(model, bytes) else model

    dyn = None
    if a.dynamic:
        dpath = os.path.join(a.dynamic, "sweep.h5")
        if not os.path.exists(dpath):
            sys.exit(f"plot_bearing: {dpath} not found")
        with h5py.File(dpath, "r") as f:
            if "/modes/dynamic_flags" not in f:
                sys.exit(f"plot_bearing: {dpath} is not a contact.stiffness = dynamic sweep")
            dk = f["/modes/f_lubricated_hz"].attrs["keys"]
            dk = dk.decode() if isinstance(dk, bytes) else dk
            dyn = {"speed": f["/speed_rpm"][()], "keys": dk.split(","), "flub": f["/modes/f_lubricated_hz"][()],
                   "fdry": f["/modes/f_dry_hz"][()], "flags": f["/modes/dynamic_flags"][()]}

    # Figure 10: one curve per distinct mode (degenerate pairs share a curve).
    fig, ax = plt.subplots(figsize=(7, 4.5))
    seen = set()
    for j, k in enumerate(keys):
        label = k.rsplit(" ", 1)[0]
        f0 = fdry[0, j]
        if f0 <= 0:
            continue
        tag = (label, round(f0, 0))
        if tag in seen:
            continue
        seen.add(tag)
        ok = (fdry[:, j] > 0) & (flub[:, j] > 0)
        line, = ax.plot(speed[ok], flub[ok, j] / fdry[ok, j], marker="o", ms=3,
                        label=f"{label} ({f0/1e3:.2f} kHz)")
        if dyn is not None and k in dyn["keys"]:
            jd = dyn["keys"].index(k)
            fl = dyn["flags"][:, jd]
            okd = (dyn["fdry"][:, jd] > 0) & (dyn["flub"][:, jd] > 0) & ((fl & 512) == 0) & (dyn["speed"] > 0)
            y = np.where(okd, dyn["flub"][:, jd] / np.where(dyn["fdry"][:, jd] > 0, dyn["fdry"][:, jd], 1.0), np.nan)
            ax.plot(dyn["speed"], y, ls="--", marker="s", ms=2.5, color=line.get_color())
            clamped = okd & ((fl & 256) != 0)
            ax.plot(dyn["speed"][clamped], y[clamped], ls="none", marker="s", ms=5, mfc="white",
                    color=line.get_color())
    if dyn is not None:
        ax.plot([], [], "k--", marker="s", ms=2.5, label="dashed: dynamic contact stiffness k(w)")
        ax.plot([], [], "ks", ms=5, mfc="white", label="open: w above the table, k(w = 3) used")
    ax.axhline(1.0, color="k", lw=0.5)
    ax.set_xlabel("shaft speed [rpm]")
    ax.set_ylabel("eigenfrequency lubricated / dry [-]")
    ax.set_title(f"Figure 10: eigenfrequencies vs speed ({model} contacts)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig10_frequency_ratio.png"), dpi=130)

    deg = 180.0 / np.pi
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(speed, c["alpha_inner_nocf"] * deg, "b-", label="inner, no centrifugal")
    ax.plot(speed, c["alpha_outer_nocf"] * deg, "r-", label="outer, no centrifugal")
    ax.plot(speed, c["alpha_inner"] * deg, "b--", label="inner, centrifugal")
    ax.plot(speed, c["alpha_outer"] * deg, "r--", label="outer, centrifugal")
    ax.plot(speed, c["alpha_dry"] * deg, "k:", label="dry contacts (inner)")
    ax.set_xlabel("shaft speed [rpm]")
    ax.set_ylabel("contact angle [deg]")
    ax.set_title("Figure 11: contact angle vs speed")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig11_contact_angle.png"), dpi=130)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(speed, c["Q_inner_nocf_N"], "b-", label="inner, no centrifugal")
    ax.plot(speed, c["Q_outer_nocf_N"], "r-", label="outer, no centrifugal")
    ax.plot(speed, c["Q_inner_N"], "b--", label="inner, centrifugal")
    ax.plot(speed, c["Q_outer_N"], "r--", label="outer, centrifugal")
    ax.plot(speed, c["Q_dry_N"], "k:", label="dry contacts (inner)")
    ax.set_xlabel("shaft speed [rpm]")
    ax.set_ylabel("contact force [N]")
    ax.set_title("Figure 12: contact force vs speed")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig12_contact_force.png"), dpi=130)
    written = ["fig10_frequency_ratio.png", "fig11_contact_angle.png", "fig12_contact_force.png"]

    # Modal damping vs speed (analysis.modal_damping): one curve per distinct mode.
    runs = []
    for d, style in ((a.results, "-"), (a.damping, "--")):
        if not d:
            continue
        pth = os.path.join(d, "sweep.h5")
        if not os.path.exists(pth):
            sys.exit(f"plot_bearing: {pth} not found")
        with h5py.File(pth, "r") as f:
            if "/modes/zeta_lubricated" not in f:
                if d == a.damping:
                    sys.exit(f"plot_bearing: {pth} has no modal damping (analysis.modal_damping = none)")
                continue
            zk = f["/modes/zeta_lubricated"].attrs["keys"]
            zk = zk.decode() if isinstance(zk, bytes) else zk
            meaning = f["/modes/zeta_lubricated"].attrs["meaning"]
            meaning = meaning.decode() if isinstance(meaning, bytes) else meaning
            runs.append({"speed": f["/speed_rpm"][()], "keys": zk.split(","), "zeta": f["/modes/zeta_lubricated"][()],
                         "flags": f["/modes/damping_flags"][()] if "/modes/damping_flags" in f else None,
                         "style": style, "dynamic": "C(w)" in meaning})
    if runs:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        colors = {}
        seen = set()
        for j, k in enumerate(keys):
            label = k.rsplit(" ", 1)[0]
            f0 = fdry[0, j]
            tag = (label, round(f0, 0))
            if f0 <= 0 or tag in seen:
                continue
            seen.add(tag)
            for r in runs:
                if k not in r["keys"]:
                    continue
                jr = r["keys"].index(k)
                z = r["zeta"][:, jr]
                ok = np.isfinite(z) & (z > 0)
                kw = {"color": colors[tag]} if tag in colors else {"label": f"{label} ({f0/1e3:.2f} kHz)"}
                line, = ax.semilogy(r["speed"][ok], z[ok], ls=r["style"], marker="o", ms=2.5, **kw)
                colors.setdefault(tag, line.get_color())
                if r["flags"] is not None:
                    fl = r["flags"][:, jr]
                    odd = ok & ((fl & (1024 | 256)) != 0)
                    ax.plot(r["speed"][odd], z[odd], ls="none", marker="o", ms=5, mfc="white", color=colors[tag])
        for r in runs:
            ax.plot([], [], "k", ls=r["style"], label=("solid: " if r["style"] == "-" else "dashed: ") +
                    ("C(w) at each mode's frequency" if r["dynamic"] else "constant contact dampers"))
        if any(r["flags"] is not None for r in runs):
            ax.plot([], [], "ko", ms=5, mfc="white", label="open: no C(w) there or w above the table")
        ax.set_xlabel("shaft speed [rpm]")
        ax.set_ylabel("modal damping ratio zeta [-]")
        ax.set_title(f"Modal damping vs speed ({model} contacts)")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3, which="both")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "modal_damping.png"), dpi=130)
        written.append("modal_damping.png")
    print(f"plot_bearing: wrote {', '.join(written)} in {out}")


if __name__ == "__main__":
    main()
