#!/usr/bin/python3
"""Plots of the transient EHL runs, Agg backend, PNG output.

  ehl_plot_transient.py fig7 <run.h5> <out.png>      Figure 7: Delta(T) of the transient (solid) and of the
                                                     fitted spring-damper model eq 8 (dashed)
  ehl_plot_transient.py fig6 <run.h5> <out.png>      Figure 6: P and H at the last snapshot (centre line Y = 0
                                                     and a map of H): film modulations travelling through
  ehl_plot_transient.py fig8 <fig8.jsonl> <out.png>  Figure 8: C vs M per L (points with their estimated
                                                     numerical part as error bars) against eq 11
  ehl_plot_transient.py fig8 <table.h5> <out.png>    the same from a table's /damping section (kappa = 1)

Inputs are written by `ehl_tables transient --out run.h5` and `--json` (scripts/ehl_damping_validate.sh).
"""
import json
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def attr(f, name, default=None):
    v = f.attrs.get(name, default)
    return v.decode() if isinstance(v, bytes) else v


def fig7(path, out):
    f = h5py.File(path, "r")
    T = f["/history/T"][()]
    D = f["/history/delta"][()]
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    ax.plot(T, D, "-", color="k", lw=1.4, label="EHL (transient, eqs 1, 3, 4)")
    if "/fit/delta" in f:
        ax.plot(T, f["/fit/delta"][()], "--", color="tab:red", lw=1.2,
                label="spring-damper eq 8, C = %.4g" % f["/fit"].attrs["C"])
    ax.axhline(attr(f, "delta_inf"), color="0.6", lw=0.8, ls=":", label="equilibrium $\\Delta_\\infty$")
    ax.set_xlabel("T")
    ax.set_ylabel("$\\Delta$")
    ax.set_title("Figure 7: M = %g, L = %g, $\\Omega$ = %g, $\\kappa$ = %g, grid %d$^2$, dT = %.4g" % (
        attr(f, "M"), attr(f, "L"), attr(f, "omega"), attr(f, "kappa"), attr(f, "grid"), attr(f, "dt")), fontsize=10)
    ax.legend(fontsize=8, loc="lower right")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print("wrote", out)


def fig6(path, out):
    f = h5py.File(path, "r")
    if "/snapshots/P" not in f:
        sys.exit("fig6: %s has no snapshots (run with --snapshot T)" % path)
    X = f["/X"][()]
    Y = f["/Y"][()]
    k = len(f["/snapshots/T"][()]) - 1
    T = f["/snapshots/T"][()][k]
    P = f["/snapshots/P"][()][k]
    H = f["/snapshots/H"][()][k]
    Hs = f["/steady/H"][()]
    j0 = int(np.argmin(np.abs(Y)))
    fig, axs = plt.subplots(1, 2, figsize=(11, 4.2))
    ax = axs[0]
    ax.plot(X, P[j0], "k-", lw=1.2, label="P (T = %.3g)" % T)
    ax.set_xlabel("X (flow from left to right)")
    ax.set_ylabel("P")
    ax.set_xlim(-2.0, 1.5)
    ax2 = ax.twinx()
    ax2.plot(X, H[j0], "-", color="tab:blue", lw=1.2, label="H (T = %.3g)" % T)
    ax2.plot(X, Hs[j0], ":", color="tab:blue", lw=1.0, label="H steady")
    ax2.set_ylabel("H", color="tab:blue")
    hc = Hs[j0][np.argmin(np.abs(X))]
    ax2.set_ylim(0.0, 4.0 * hc)
    ax.set_title("centre line Y = 0", fontsize=10)
    l1, n1 = ax.get_legend_handles_labels()
    l2, n2 = ax2.get_legend_handles_labels()
    ax.legend(l1 + l2, n1 + n2, fontsize=8, loc="upper left")
    ax = axs[1]
    inner = (X[None, :] ** 2 + Y[:, None] ** 2) < 0.8
    dH = np.where(P > 0.05, H - Hs, np.nan)
    dH -= np.nanmedian(np.where(inner, dH, np.nan))  # the uniform shift of the approach
    lim = np.nanpercentile(np.abs(np.where(inner, dH, np.nan)), 99)
    im = ax.pcolormesh(X, Y, dH, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="auto")
    ax.contour(X, Y, P, levels=[0.05], colors="k", linewidths=0.6)
    ax.set_xlim(-1.5, 1.3)
    ax.set_ylim(-1.3, 1.3)
    ax.set_aspect("equal")
    ax.set_xlabel("X")
    ax.set_ylabel("Y")
    ax.set_title("H - H_steady - median, where P > 0.05 (modulations move with the flow, +X)", fontsize=9)
    fig.colorbar(im, ax=ax, shrink=0.85)
    fig.suptitle("Figure 6: M = %g, L = %g, $\\Omega$ = %g, $\\kappa$ = %g, grid %d$^2$, dT = %.4g" % (
        attr(f, "M"), attr(f, "L"), attr(f, "omega"), attr(f, "kappa"), attr(f, "grid"), attr(f, "dt")), fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print("wrote", out)


def eq11(M, L):
    return (0.98 - L / 60.0) * M ** (-0.83 - L / 125.0)


def table_rows(path, kappa=1.0):
    """Damping points of an ehl_tables table (/damping/*, status 0 converged, 4 flagged) as run-like rows."""
    f = h5py.File(path, "r")
    M, L, k = (f["/axes/" + n][()] for n in ("M", "L", "kappa"))
    ik = int(np.argmin(abs(k - kappa)))
    C, st, err = (f["/damping/" + n][()][ik] for n in ("C", "status", "numerical_error"))
    rows = []
    for iL in range(len(L)):
        for iM in range(len(M)):
            if st[iL, iM] in (0, 4):
                rows.append({"M": float(M[iM]), "L": float(L[iL]), "C": float(C[iL, iM]), "converged": True,
                             "numerical_error": float(err[iL, iM]), "status": "flagged" if st[iL, iM] == 4
                             else "converged", "C_extrapolated": float(C[iL, iM] - err[iL, iM])})
    return rows


def fig8(path, out):
    if path.endswith(".h5"):
        rows = table_rows(path)
    else:
        rows = [json.loads(line) for line in open(path) if line.strip()]
    # Figure 8's range (eq 11 is fitted for L <= 10); a table may hold larger L too
    rows = [r for r in rows if "C" in r and r.get("converged") and r["L"] <= 10.0]
    fig, ax = plt.subplots(figsize=(7.5, 5))
    Ls = sorted({r["L"] for r in rows})
    marks = {0.0: "+", 1.0: "*", 2.5: "D", 5.0: "^", 7.5: "v", 10.0: "s", 25.0: "x"}
    Mline = np.logspace(np.log10(15), np.log10(700), 100)
    for i, L in enumerate(Ls):
        c = "C%d" % i
        rr = sorted([r for r in rows if r["L"] == L], key=lambda r: r["M"])
        M = np.array([r["M"] for r in rr])
        C = np.array([r["C"] for r in rr])
        err = np.array([abs(r.get("numerical_error", 0.0)) for r in rr])
        flagged = np.array([r.get("status") == "flagged" for r in rr])
        ax.errorbar(M[~flagged], C[~flagged], yerr=err[~flagged], fmt=marks.get(L, "o"), color=c, ms=6, mfc="none",
                    capsize=2, label="L = %g" % L)
        if flagged.any():
            ax.plot(M[flagged], C[flagged], marks.get(L, "o"), color=c, ms=6, alpha=0.4)
        if "C_extrapolated" in rr[0]:
            ax.plot(M, [r["C_extrapolated"] for r in rr], ".", color=c, ms=4)
        ax.plot(Mline, eq11(Mline, L), "-", color=c, lw=0.9)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("M")
    ax.set_ylabel("C")
    ax.set_title("Figure 8: C at $\\Omega$ = 5.13, $\\kappa$ = 1 (symbols: this solver, bars: estimated numerical\n"
                 "part, dots: C minus it; lines: eq 11)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    print("wrote", out)


def main(argv):
    if len(argv) == 2 and argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    if len(argv) != 4 or argv[1] not in ("fig6", "fig7", "fig8"):
        sys.exit(__doc__)
    {"fig6": fig6, "fig7": fig7, "fig8": fig8}[argv[1]](argv[2], argv[3])


if __name__ == "__main__":
    main(sys.argv)
