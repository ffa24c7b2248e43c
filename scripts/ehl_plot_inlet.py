#!/usr/bin/python3
"""Delta_inf - fit against the inlet extent X_in, from `scripts/ehl_validate.sh inlet`.

Usage: scripts/ehl_plot_inlet.py OUTDIR [OUT.png]

Reads OUTDIR/inlet.jsonl (one `ehl_tables solve --json` object per line; lines without a solution, such as
{"failed_args": ...}, are skipped) and draws one panel per kappa: Delta_inf minus the paper's fit with its
corrections (eq 6 for kappa = 1, eqs 23-24 for 0.22, eqs 25-26 for 0.05, linear in ln kappa between them;
docs/physics_conventions.md, Corrected equations; delta_fit of ehl_validate_report.py) over X_in, one colour
per M, one line style per L, the +-0.03 band of the acceptance criterion |Delta_inf - fit| <= 0.03 shaded, the
default rule's inlet marked by a filled circle. Non-converged solves are left out of the lines. OUT.png
defaults to OUTDIR/inlet_scan.png.
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ehl_validate_report import delta_fit, is_scanned_inlet, load, split  # noqa: E402


def main():
    if len(sys.argv) not in (2, 3) or sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(sys.argv) == 2 else 2
    outdir = sys.argv[1]
    src = os.path.join(outdir, "inlet.jsonl")
    if not os.path.exists(src):
        print("ehl_plot_inlet: no %s (run scripts/ehl_validate.sh inlet first)" % src, file=sys.stderr)
        return 1
    rows = [r for r in split(load(outdir, "inlet"))[0] if r.get("converged")]
    if not rows:
        print("ehl_plot_inlet: no converged solve in %s" % src, file=sys.stderr)
        return 1
    out = sys.argv[2] if len(sys.argv) == 3 else os.path.join(outdir, "inlet_scan.png")
    kappas = sorted({r["kappa"] for r in rows}, reverse=True)
    Ms = sorted({r["M"] for r in rows})
    Ls = sorted({r["L"] for r in rows})
    styles = ["-", "--", ":", "-."]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    fig, axes = plt.subplots(1, len(kappas), figsize=(6.2 * len(kappas), 4.6), squeeze=False)
    for ax, k in zip(axes[0], kappas):
        ax.axhspan(-0.03, 0.03, color="0.9", zorder=0)
        ax.axhline(0.0, color="0.5", lw=0.8)
        for im, M in enumerate(Ms):
            for il, L in enumerate(Ls):
                sel = sorted((r for r in rows if (r["kappa"], r["M"], r["L"]) == (k, M, L)),
                             key=lambda r: r["domain"]["x_in"])
                if not sel:
                    continue
                fit = delta_fit(M, L, k)
                x = [r["domain"]["x_in"] for r in sel]
                y = [r["delta_inf"] - fit for r in sel]
                c = colours[im % len(colours)]
                ax.plot(x, y, styles[il % len(styles)], color=c, lw=1.3,
                        label=("M = %g" % M) if il == 0 else None)
                for r, yy in zip(sel, y):
                    if not is_scanned_inlet(r["domain"]["x_in"]):
                        ax.plot([r["domain"]["x_in"]], [yy], "o", color=c, ms=5)
        ax.set_xlabel("inlet X_in = x_in/a")
        ax.set_ylabel("Delta_inf - fit")
        ax.set_title("kappa = %g" % k)
        ax.grid(alpha=0.3)
        first = ax.legend(fontsize=8, loc="lower left")
        ax.add_artist(first)
        proxies = [ax.plot([], [], styles[i % len(styles)], color="k", lw=1.3)[0] for i in range(len(Ls))]
        ax.legend(proxies, ["L = %g" % L for L in Ls], fontsize=8, loc="upper right")
    fig.suptitle("Delta_inf vs the fits over the inlet extent (filled: default rule; shaded: +-0.03)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print("ehl_plot_inlet: wrote %s (%d solves)" % (out, len(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
