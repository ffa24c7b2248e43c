#!/usr/bin/python3
"""Plots of `bearing_sim transient` results (paper section 6.2, Figure 13).

Usage: scripts/plot_transient.py <result dir with transient.h5> [--out DIR] [--mode LABEL] [--window W]

Writes into DIR (default: the result dir):
  mobility_<label>.png  Figure 13: modal mobility |Y| of the first mode with that label (default: tilting),
                        measured (Welch H1 / participation) against the linearised model
                        Y = i w phi^T M (K - w^2 M + i w C)^-1 b / p, with the receptance real part Re(Y/(i w))
                        and its extremes f1, f2 (eq 22) and the half-power points;
  mobility_modes.png    the modal mobilities of every excited mode (magnitude and coherence);
  time_signals.png      force, drive-point velocity and the natural coordinates of the excited ring modes.
Needs numpy, h5py, matplotlib (Agg backend, no display).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def load(path):
    f = h5py.File(path, "r")
    d = {
        "f": f["/frf/frequency_hz"][:],
        "H": f["/frf/h1_real"][:] + 1j * f["/frf/h1_imag"][:],
        "coh": f["/frf/coherence"][:],
        "fm": f["/modes/f_hz"][:],
        "labels": text(f["/modes/f_hz"].attrs["labels"]).split(","),
        "p": f["/modes/participation"][:],
        "shapes": f["/modes/shapes"][:],
        "b": f["/force_vector"][:],
        "time": f["/time"][:],
        "force": f["/force"][:],
        "drive": f["/drive_velocity"][:],
        "eta": f["/modal/eta"][:] if "/modal/eta" in f else None,
        "resolution": float(f["/frf"].attrs["frf_resolution_hz"]),
        "averages": int(f["/frf"].attrs["frf_averages"]),
        "f1": f["/damping/f1_hz"][:],
        "f2": f["/damping/f2_hz"][:],
        "fa": f["/damping/fa_hz"][:],
        "fb": f["/damping/fb_hz"][:],
        "zr": f["/damping/zeta_real_part"][:],
        "zh": f["/damping/zeta_half_power"][:],
        "ze": f["/damping/zeta_eigen"][:],
        "case": "%s, %s damping, F_a = %g N, %g rpm" % (
            text(f.attrs["contact_model"]), text(f.attrs["contact_damping"]), float(f.attrs["axial_load_N"]),
            float(f.attrs["speed_rpm"])),
    }
    if "/linear/mass" in f:
        d["M"] = f["/linear/mass"][:]
        d["K"] = f["/linear/stiffness"][:]
        d["C"] = f["/linear/damping"][:]
    return d


def linear_mobility(d, k, freqs):
    """Modal mobility of mode k of the linearised damped model on the frequencies [Hz]."""
    M, K, C, b = d["M"], d["K"], d["C"], d["b"]
    phiM = d["shapes"][k] @ M
    out = np.empty(len(freqs), dtype=complex)
    for i, fq in enumerate(freqs):
        w = 2 * np.pi * fq
        x = np.linalg.solve(K - w * w * M + 1j * w * C, b)
        out[i] = 1j * w * (phiM @ x) / d["p"][k]
    return out


def excited(d):
    pmax = np.max(np.abs(d["p"]))
    return [k for k in range(len(d["p"])) if abs(d["p"][k]) > 1e-6 * pmax]


def fmt(z):
    return "n/a" if not np.isfinite(z) else "%.3g" % z


def plot_mode(d, k, window, out):
    f, fn = d["f"], d["fm"][k]
    sel = (f >= fn * (1 - window)) & (f <= fn * (1 + window)) & (f > 0)
    Y = d["H"][:, k] / d["p"][k]
    fig, ax = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True, gridspec_kw={"height_ratios": [3, 2, 1]})
    ax[0].semilogy(f[sel], np.abs(Y[sel]), "b.-", ms=3, lw=0.8, label="transient simulation (Welch H1)")
    if "M" in d:
        ff = np.linspace(fn * (1 - window), fn * (1 + window), 1500)
        # dense around the resonance so that a very narrow peak is drawn
        ze = d["ze"][k] if np.isfinite(d["ze"][k]) else 0.0
        ff = np.union1d(ff, fn + np.linspace(-1, 1, 401) * min(window * fn, max(ze * fn * 8, d["resolution"])))
        Yl = linear_mobility(d, k, ff)
        ax[0].semilogy(ff, np.abs(Yl), "k-", lw=0.8, label="linearised model (exact)")
    ax[0].set_ylabel("|Y| modal mobility [s]")
    title = "Mobility of the first %s mode (%.0f Hz): %s" % (d["labels"][k], fn, d["case"])
    ax[0].set_title(title, fontsize=9)
    for x, s in ((d["fa"][k], "f_a"), (d["fb"][k], "f_b")):
        if np.isfinite(x):
            ax[0].axvline(x, color="g", ls=":", lw=0.8)
    ax[0].legend(fontsize=8)
    ax[0].text(0.01, 0.03, "zeta: real part %s, half power %s, eigenvalue %s; resolution %.3g Hz, %d averages"
               % (fmt(d["zr"][k]), fmt(d["zh"][k]), fmt(d["ze"][k]), d["resolution"], d["averages"]),
               transform=ax[0].transAxes, fontsize=8)
    w = 2 * np.pi * f[sel]
    R = Y[sel] / (1j * w)
    ax[1].plot(f[sel], R.real, "r.-", ms=3, lw=0.8, label="Re(Y/(i w)) (receptance)")
    for x, s in ((d["f1"][k], "f1"), (d["f2"][k], "f2")):
        if np.isfinite(x):
            ax[1].axvline(x, color="m", ls="--", lw=0.8)
            ax[1].text(x, ax[1].get_ylim()[1] * 0.8, s, fontsize=8, color="m")
    ax[1].set_ylabel("Re R [s^2]")
    ax[1].legend(fontsize=8)
    ax[2].plot(f[sel], d["coh"][sel, k], "k-", lw=0.8)
    ax[2].set_ylabel("coherence")
    ax[2].set_ylim(0, 1.05)
    ax[2].set_xlabel("frequency [Hz]")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def plot_all_modes(d, out):
    ks = [k for k in excited(d) if d["labels"][k] != "ball"]
    f = d["f"]
    fig, ax = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for k in ks:
        sel = (f > 0) & (f <= 1.3 * d["fm"][k]) & (f >= 0.7 * d["fm"][k])
        ax[0].semilogy(f[sel], np.abs(d["H"][sel, k] / d["p"][k]), lw=0.8,
                       label="%s %.0f Hz, zeta_eig %s" % (d["labels"][k], d["fm"][k], fmt(d["ze"][k])))
        ax[1].plot(f[sel], d["coh"][sel, k], lw=0.8)
    ax[0].set_ylabel("|Y| modal mobility [s]")
    ax[0].set_title("Modal mobilities of the excited ring modes: " + d["case"], fontsize=9)
    ax[0].legend(fontsize=7)
    ax[1].set_ylabel("coherence")
    ax[1].set_xlabel("frequency [Hz]")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def plot_time(d, out):
    t = d["time"]
    n = min(len(t), 4000)
    rows = [("random force [N]", d["force"][:n]), ("drive-point velocity [m/s]", d["drive"][:n])]
    if d["eta"] is not None:
        for k in [k for k in excited(d) if d["labels"][k] != "ball"][:4]:
            rows.append(("eta %s %.0f Hz [sqrt(kg) m]" % (d["labels"][k], d["fm"][k]), d["eta"][:n, k]))
    fig, ax = plt.subplots(len(rows), 1, figsize=(8, 1.6 * len(rows) + 0.8), sharex=True)
    for a, (name, y) in zip(ax, rows):
        a.plot(t[:n] * 1e3, y, lw=0.6)
        a.set_ylabel(name, fontsize=7)
    ax[0].set_title("Time signals (first %.1f ms): %s" % (t[n - 1] * 1e3, d["case"]), fontsize=9)
    ax[-1].set_xlabel("time [ms]")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="directory with transient.h5")
    ap.add_argument("--out", help="output directory (default: the results directory)")
    ap.add_argument("--mode", default="tilting", help="label of the mode of the mobility figure (default tilting)")
    ap.add_argument("--window", type=float, default=None,
                    help="relative half-width of the frequency axis (default: max(0.05, 4 zeta_eigen))")
    a = ap.parse_args()
    path = os.path.join(a.results, "transient.h5")
    if not os.path.exists(path):
        sys.exit("plot_transient.py: %s not found (run bearing_sim transient first)" % path)
    out = a.out or a.results
    os.makedirs(out, exist_ok=True)
    d = load(path)
    ks = [k for k in excited(d) if d["labels"][k] == a.mode]
    if not ks:
        sys.exit("plot_transient.py: no excited mode labelled '%s' (labels: %s)" % (a.mode, ", ".join(sorted(set(d["labels"])))))
    name = a.mode.replace(" ", "_").replace("-", "_")
    written = [os.path.join(out, "mobility_%s.png" % name), os.path.join(out, "mobility_modes.png"),
               os.path.join(out, "time_signals.png")]
    ze = d["ze"][ks[0]]
    window = a.window if a.window else max(0.05, 4 * ze if np.isfinite(ze) else 0.0)
    plot_mode(d, ks[0], window, written[0])
    plot_all_modes(d, written[1])
    plot_time(d, written[2])
    for w in written:
        print("wrote", w)


if __name__ == "__main__":
    main()
