#!/usr/bin/python3
"""Plots an `ehl_tables solve --out case.h5` file: centre-line profiles of P and H (Y = 0 along X and
X = 0 along Y) and the 2-D fields, as one PNG (Figure 3 of the paper for M = 250, L = 10, kappa = 0.05).

Usage: ehl_plot_case.py case.h5 [out.png | outdir/]   (default: case.png next to case.h5)
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def output_path(src, out):
    """PNG path: `out` if it names a file, <out>/<stem>.png if it is a directory, else <src stem>.png."""
    stem = os.path.splitext(os.path.basename(src))[0] + ".png"
    if out is None:
        return os.path.join(os.path.dirname(src), stem)
    if out.endswith(os.sep) or os.path.isdir(out):
        return os.path.join(out, stem)
    return out


def parse_args(argv=None):
    ap = argparse.ArgumentParser(
        description="Plot an `ehl_tables solve --out case.h5` file: centre-line profiles of P and H "
                    "(Y = 0 along X, X = 0 along Y) and the 2-D P and H fields, as one PNG.",
        epilog="examples:\n  ehl_plot_case.py case.h5              # writes case.png next to case.h5\n"
               "  ehl_plot_case.py case.h5 fig3.png     # explicit file\n"
               "  ehl_plot_case.py case.h5 figures/     # writes figures/case.png",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", help="HDF5 file written by `ehl_tables solve --out` (datasets P, H, X, Y)")
    ap.add_argument("out", nargs="?", default=None,
                    help="output PNG file, or an existing directory (or a path ending in '/') to write "
                         "<case stem>.png into (default: <case stem>.png next to the input)")
    ap.add_argument("--dpi", type=int, default=110, help="resolution of the PNG, 20-1200 (default: %(default)s)")
    a = ap.parse_args(argv)
    if not 20 <= a.dpi <= 1200:
        ap.error("--dpi = %d is out of range [20, 1200]" % a.dpi)
    if not os.path.isfile(a.case):
        ap.error("no such file: %s" % a.case)
    return a


def main():
    args = parse_args()
    src, dst = args.case, output_path(args.case, args.out)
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
    if os.path.dirname(dst):
        os.makedirs(os.path.dirname(dst), exist_ok=True)
    fig.savefig(dst, dpi=args.dpi)
    print("wrote", dst)


if __name__ == "__main__":
    main()
