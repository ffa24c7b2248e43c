#!/usr/bin/python3
"""Plots an `ehl_tables solve --out case.h5` file: centre-line profiles of P and H (Y = 0 along X and
X = 0 along Y) and the 2-D fields, as one PNG (Figure 3 of the paper for M = 250, L = 10, kappa = 0.05).

Usage: ehl_plot_case.py case.h5 out.png
"""
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    src, dst = sys.argv[1], sys.argv[2]
    with h5py.File(src, "r") as f:
        P, H, X, Y = f["P"][()], f["H"][()], f["X"][()], f["Y"][()]
        a = {k: f.attrs[k] for k in f.attrs}
    def s(k):
        v = a.get(k)
        return v.decode() if isinstance(v, bytes) else v
    j0 = int(np.argmin(np.abs(Y)))
    i0 = int(np.argmin(np.abs(X)))
    title = "M = %g, L = %g, kappa = %g, %s + %s, grid %d^2: Delta = %.4f, hc = %.4f, hmin = %.4f (%s)" % (
        s("M"), s("L"), s("kappa"), s("viscosity"), s("density"), s("grid"), s("delta_inf"), s("hc"), s("hmin"),
        s("status"))
    fig, ax = plt.subplots(2, 2, figsize=(12, 9))
    ax[0, 0].plot(X, P[j0, :], "b-", label="P (Y = 0)")
    ax[0, 0].set_xlabel("X = x/a (flow from left to right)")
    ax[0, 0].set_ylabel("P = p/p_h")
    t = ax[0, 0].twinx()
    t.plot(X, H[j0, :], "r-", label="H (Y = 0)")
    t.set_ylabel("H = h/c")
    t.set_ylim(0, max(4 * float(s("hc")), 1e-3))
    ax[0, 0].set_title("centre line Y = 0")
    ax[0, 1].plot(Y, P[:, i0], "b-")
    ax[0, 1].set_xlabel("Y = y/b")
    ax[0, 1].set_ylabel("P")
    t2 = ax[0, 1].twinx()
    t2.plot(Y, H[:, i0], "r-")
    t2.set_ylim(0, max(4 * float(s("hc")), 1e-3))
    t2.set_ylabel("H")
    ax[0, 1].set_title("X = 0")
    c = ax[1, 0].contourf(X, Y, P, 30, cmap="viridis")
    fig.colorbar(c, ax=ax[1, 0], label="P")
    ax[1, 0].set_xlabel("X")
    ax[1, 0].set_ylabel("Y")
    Hc = np.minimum(H, 3 * float(s("hc")))
    c2 = ax[1, 1].contourf(X, Y, Hc, 30, cmap="magma")
    fig.colorbar(c2, ax=ax[1, 1], label="H (clipped at 3 hc)")
    ax[1, 1].set_xlabel("X")
    ax[1, 1].set_ylabel("Y")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print("wrote", dst)


if __name__ == "__main__":
    main()
