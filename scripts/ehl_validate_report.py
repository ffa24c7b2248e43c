#!/usr/bin/python3
"""Markdown report of scripts/ehl_validate.sh results (numpy only; no solver logic here).

Usage: ehl_validate_report.py OUTDIR > report.md
References implemented independently here: corrected Delta_inf fits (docs/physics_conventions.md,
Corrected equations), Nijenbanning central film (docs/physics_conventions.md, Validation formulas), Hertz
relation D(kappa) via the AGM elliptic integrals.

Solves that produced no JSON (ehl_validate.sh writes {"failed_args": "<solve arguments>"} for them) are
listed per section as "failed to run", with M, L, kappa and grid read back from their arguments.
"""
import argparse
import json
import math
import os

SECTIONS = ("grid", "nijenbanning", "fits", "closure", "domain", "inlet", "sweep")

# `ehl_tables solve` flags of failed_args that are read back into a row (flag -> key, type)
FLAGS = {"--M": ("M", float), "--L": ("L", float), "--kappa": ("kappa", float), "--grid": ("grid", int),
         "--alpha-ref": ("alpha_ref", float), "--viscosity": ("viscosity", str), "--density": ("density", str),
         "--x-in": ("x_in", float), "--x-out": ("x_out", float), "--y-half": ("y_half", float)}


def failed_row(args):
    """Row of a solve that printed no JSON: the inputs parsed from its argument string."""
    row = {"failed_args": args, "status": "FAILED TO RUN", "converged": False}
    tok = args.split()
    for i, t in enumerate(tok[:-1]):
        if t in FLAGS:
            key, typ = FLAGS[t]
            try:
                row[key] = typ(tok[i + 1])
            except ValueError:
                pass
    return row


def load(outdir, name):
    """Rows of OUTDIR/<name>.jsonl; failed solves and unreadable lines become failed_row()s."""
    path = os.path.join(outdir, name + ".jsonl")
    if not os.path.exists(path):
        return []
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                r = json.loads(line)
            except ValueError:
                rows.append(failed_row("(line %d of %s is not JSON)" % (n, os.path.basename(path))))
                continue
            if not isinstance(r, dict):
                rows.append(failed_row("(line %d of %s is not a JSON object)" % (n, os.path.basename(path))))
            elif "failed_args" in r or "delta_inf" not in r:
                rows.append(failed_row(str(r.get("failed_args", "(no solver output)"))))
            else:
                rows.append(r)
    return rows


def split(rows):
    """(solved, failed): rows with solver output, rows of solves that failed to run."""
    return [r for r in rows if "failed_args" not in r], [r for r in rows if "failed_args" in r]


def num(v):
    """Table cell of an optional number."""
    return "?" if v is None else ("%g" % v if isinstance(v, (int, float)) else str(v))


def print_failed(failed):
    """Lists the solves that failed to run (nothing if there are none)."""
    if not failed:
        return
    print("**%d solve(s) failed to run** (no JSON output; rerun `ehl_tables solve <arguments>` to see the "
          "error):\n" % len(failed))
    print(table(["kappa", "M", "L", "grid", "arguments"],
                [[num(r.get("kappa")), num(r.get("M")), num(r.get("L")), num(r.get("grid")),
                  "`%s`" % r["failed_args"]] for r in failed]))
    print()


def ellip(kappa):
    a, g, m = 1.0, kappa, 1.0 - kappa * kappa
    s, p = 0.5 * m, 0.5
    for _ in range(64):
        c = 0.5 * (a - g)
        p *= 2.0
        s += p * c * c
        a, g = 0.5 * (a + g), math.sqrt(a * g)
        if abs(c) < 1e-17 * a:
            break
    K = math.pi / (2 * a)
    return K, K * (1 - s)


def radii_ratio(kappa):
    if kappa == 1.0:
        return 1.0
    K, E = ellip(kappa)
    return kappa * kappa * (K - E) / (E - kappa * kappa * K)


def fit_pq(L, which):
    if which == 1.0:
        return ((4 - 0.2 * L) ** 7 + (3.5 + 0.1 * L) ** 7) ** (1 / 7), -(0.6 + 0.6 * (L + 3) ** -0.5)
    if which == 0.22:
        return ((13.6 - 0.6 * L) ** 5 + (10 + 0.14 * L) ** 5) ** 0.2, -((0.19 + (0.88 - 0.028 * L) ** 5) ** 0.2)
    return (47.6 - 3.35 * L + 0.2 * L * L - 0.0036 * L ** 3,
            -(((0.752 - 0.04 * L + 0.0005 * L * L) ** 3 + (0.8 - 0.002 * L) ** 3) ** (1 / 3)))


def delta_fit(M, L, kappa):
    vals = {}
    for k in (1.0, 0.22, 0.05):
        p, q = fit_pq(L, k)
        vals[k] = 1 - p * M ** q
    if kappa in vals:
        return vals[kappa]
    lk = math.log(kappa)
    if kappa >= 0.22:
        t = (lk - math.log(0.22)) / (0 - math.log(0.22))
        return vals[0.22] + t * (vals[1.0] - vals[0.22])
    t = (lk - math.log(0.05)) / (math.log(0.22) - math.log(0.05))
    return vals[0.05] + t * (vals[0.22] - vals[0.05])


def nijenbanning(M, L, D):
    c1 = 1 + 0.006 * math.log(D) + 0.63 * D ** (4 / 7)
    HRI = 145 * (1 + 0.796 * D ** (14 / 15)) ** (-15 / 7) / D / M ** 2
    HEI = 3.18 * c1 ** (-14 / 25) * D ** (-1 / 15) * M ** (-2 / 15)
    HRP = 1.29 * (1 + 0.691 * D) ** (-2 / 3) * L ** (2 / 3)
    HEP = 1.48 * c1 ** (-7 / 20) * D ** (-1 / 24) * M ** (-1 / 12) * L ** 0.75
    H00 = 1.8 / D
    s = 1.5 * (1 + math.exp(-1.2 * HEI / HRI))
    inner = HRI ** 1.5 + (HEI ** -4 + H00 ** -4) ** (-3 / 8)
    return (inner ** (2 * s / 3) + (HRP ** -8 + HEP ** -8) ** (-s / 8)) ** (1 / s)


def status(r):
    return r.get("status", "FAILED TO RUN")


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


# inlets X_in scanned by `ehl_validate.sh inlet`, which reads this list (the default-rule solve is the extra
# one per case)
FIXED_INLETS = (-2.5, -3.0, -3.5, -4.0, -5.0, -6.0, -8.0, -12.0)


def is_scanned_inlet(x):
    """True for an X_in of FIXED_INLETS; the other solve of a case is its default-rule one."""
    return any(abs(x - v) < 1e-6 for v in FIXED_INLETS)


def fit_inlet(pairs, fit):
    """X_in at which Delta_inf equals the fit, by linear interpolation between the scanned inlets
    (pairs of (x_in, Delta_inf) of converged solves); several crossings are all returned, none -> []."""
    pts = sorted(pairs, reverse=True)  # from the shortest inlet (x_in nearest 0) outwards
    out = []
    for (x0, d0), (x1, d1) in zip(pts, pts[1:]):
        e0, e1 = d0 - fit, d1 - fit
        if e0 == 0.0:
            out.append(x0)
        elif e0 * e1 < 0.0:
            out.append(x0 + (x1 - x0) * e0 / (e0 - e1))
    if pts and pts[-1][1] == fit:
        out.append(pts[-1][0])
    return out


def print_inlet(rows):
    """Delta_inf against the inlet extent, and the inlet at which it meets the fit (eqs 5-6, 23-26)."""
    rows = [r for r in rows if isinstance(r.get("domain"), dict) and "x_in" in r["domain"]]
    keys = sorted({(r["kappa"], r["M"], r["L"]) for r in rows}, key=lambda t: (-t[0], t[1], t[2]))
    print("## Inlet scan: Delta_inf - fit against the inlet X_in (x_out, y_half of the rule)\n")
    print("`fit inlet` = the X_in at which Delta_inf equals eqs 5-6 / 23-26 (linear interpolation between the "
          "converged solves; `none` = no crossing in the scanned range); `default` = the rule's X_in and its "
          "deviation; `(nc)` = not converged (value at stop, not used for the crossing).\n")

    table_rows = []
    for kk in keys:
        sel = [r for r in rows if (r["kappa"], r["M"], r["L"]) == kk]
        fit = delta_fit(kk[1], kk[2], kk[0])

        def cell(r):
            return "%+.3f" % (r["delta_inf"] - fit) + ("" if r.get("converged") else " (nc)")

        cross = fit_inlet([(r["domain"]["x_in"], r["delta_inf"]) for r in sel if r.get("converged")], fit)
        cells = []
        for x in FIXED_INLETS:
            at = [r for r in sel if abs(r["domain"]["x_in"] - x) < 1e-6]
            cells.append(cell(at[0]) if at else "")
        dflt = [r for r in sel if not is_scanned_inlet(r["domain"]["x_in"])]
        dcell = ("%.2f: %s" % (dflt[0]["domain"]["x_in"], cell(dflt[0]))) if dflt else ""
        table_rows.append(["%g" % kk[0], "%g" % kk[1], "%g" % kk[2], "%.4f" % fit] + cells + [
            dcell, ", ".join("%.2f" % c for c in cross) if cross else "none"])
    print(table(["kappa", "M", "L", "fit"] + ["%g" % x for x in FIXED_INLETS] + ["default", "fit inlet"],
                table_rows))
    print()


def main():
    ap = argparse.ArgumentParser(
        description="Markdown report (on stdout) of the scripts/ehl_validate.sh results in OUTDIR.",
        epilog="reads OUTDIR/<section>.jsonl for the sections %s (missing files are skipped); one "
               "`ehl_tables solve --json` object per line, or {\"failed_args\": ...} for a solve that failed "
               "to run" % ", ".join(SECTIONS))
    ap.add_argument("outdir", help="output directory of scripts/ehl_validate.sh (its $OUT)")
    outdir = ap.parse_args().outdir
    if not os.path.isdir(outdir):
        ap.error("no such directory: %s" % outdir)
    print("# Steady EHL solver validation\n")
    print("Generated by `scripts/ehl_validate.sh` from `ehl_tables solve --json` results in `%s`.\n" % outdir)
    grid_all = load(outdir, "grid")
    grid, grid_failed = split(grid_all)
    if grid_all:
        print("## Grid convergence (M = 200, L = 10, kappa = 1, Roelands + Dowson-Higginson, alpha_ref = 2.2e-8)\n")
        rows = []
        g = sorted(grid, key=lambda r: r["grid"])
        for i, r in enumerate(g):
            order_d = order_h = ""
            # observed order only over three successive refinements (a solve missing in between: none)
            if i >= 2 and g[i - 1]["grid"] == 2 * g[i - 2]["grid"] - 1 and r["grid"] == 2 * g[i - 1]["grid"] - 1:
                a, b, c = g[i - 2], g[i - 1], r
                try:
                    order_d = "%.2f" % math.log2((a["delta_inf"] - b["delta_inf"]) / (b["delta_inf"] - c["delta_inf"]))
                    order_h = "%.2f" % math.log2((a["hc"] - b["hc"]) / (b["hc"] - c["hc"]))
                except (ValueError, ZeroDivisionError):
                    pass
            rows.append([r["grid"], status(r), "%.6f" % r["delta_inf"], "%.6f" % r["hc"], "%.6f" % r["hmin"],
                         "%.4f" % r["pmax"], order_d, order_h, r["cycles"], "%.3f" % r["wall_s"]])
        if rows:
            print(table(["grid", "status", "Delta_inf", "hc", "hmin", "pmax", "order Delta", "order hc", "cycles",
                         "wall [s]"], rows))
            print()
        print_failed(grid_failed)
    nij_all = load(outdir, "nijenbanning")
    nij, nij_failed = split(nij_all)
    if nij_all:
        print("## Central film vs Nijenbanning-Venner-Moes (Barus, incompressible, kappa = 1), Moes units\n")
        rows, worst = [], 0.0
        for r in nij:
            ref = nijenbanning(r["M"], r["L"], 1.0)
            dev = r["hc_moes"] / ref - 1
            worst = max(worst, abs(dev)) if r.get("converged") else worst
            rows.append([r["M"], r["L"], r["grid"], status(r), "%.4f" % r["hc_moes"], "%.4f" % ref, "%+.2f %%" % (100 * dev)])
        if rows:
            print(table(["M", "L", "grid", "status", "hc_moes (solver)", "hc_moes (formula)", "deviation"], rows))
            print("\nLargest |deviation| of converged cases: %.2f %% (criterion 5 %%).\n" % (100 * worst))
        print_failed(nij_failed)
    fits_all = load(outdir, "fits")
    fits, fits_failed = split(fits_all)
    if fits_all:
        print("## Delta_inf vs the corrected fits of docs/physics_conventions.md "
              "(Roelands + Dowson-Higginson, alpha_ref = 2.2e-8)\n")
        for k, tol in ((1.0, 0.01), (0.22, 0.03), (0.05, 0.03)):
            sub = [r for r in fits if abs(r["kappa"] - k) < 1e-12]
            if not sub:
                continue
            rows, worst, bias = [], 0.0, []
            for r in sorted(sub, key=lambda r: (r["L"], r["M"])):
                f = delta_fit(r["M"], r["L"], k)
                dev = r["delta_inf"] - f
                if r.get("converged"):
                    worst = max(worst, abs(dev))
                    bias.append(dev)
                rows.append([r["M"], r["L"], status(r), "%.4f" % r["delta_inf"], "%.4f" % f, "%+.4f" % dev,
                             "%.4f" % r["hc"], "[%.2f, %.2f] x %.2f" % (r["domain"]["x_in"], r["domain"]["x_out"], r["domain"]["y_half"]),
                             r["cycles"], "%.2f" % r["wall_s"]])
            print("### kappa = %g (criterion |dev| <= %g)\n" % (k, tol))
            print(table(["M", "L", "status", "Delta_inf", "fit", "dev", "hc", "domain X x Y_half", "cycles", "wall [s]"], rows))
            if bias:
                print("\nLargest |dev| %.4f, mean dev %+.4f over %d converged cases.\n" % (worst, sum(bias) / len(bias), len(bias)))
            else:
                print("\nNo converged case.\n")
        print_failed(fits_failed)
    if fits_all:
        print("### Compact: Delta_inf - fit (rows M, columns L; `n/c` = not converged, value at stop in brackets)\n")
        for k in (1.0, 0.22, 0.05):
            sub = [r for r in fits_all if "kappa" in r and "M" in r and "L" in r and abs(r["kappa"] - k) < 1e-12]
            if not sub:
                continue
            Ls = sorted({r["L"] for r in sub})
            Ms = sorted({r["M"] for r in sub})
            rows = []
            for M in Ms:
                row = ["%g" % M]
                for L in Ls:
                    c = [r for r in sub if r["M"] == M and r["L"] == L]
                    if not c:
                        row.append("")
                        continue
                    solved = [x for x in c if "failed_args" not in x]
                    r = solved[0] if solved else c[0]
                    if "failed_args" in r:
                        row.append("failed to run")
                        continue
                    d = r["delta_inf"] - delta_fit(M, L, k)
                    row.append(("%+.4f" % d) if r.get("converged") else ("n/c (%+.3f)" % d))
                rows.append(row)
            print("kappa = %g:\n" % k)
            print(table(["M \\ L"] + ["%g" % L for L in Ls], rows))
            print()
    clo_all = load(outdir, "closure")
    clo, clo_failed = split(clo_all)
    if clo_all:
        print("## Closure sensitivity: Delta_inf for alpha_ref halved and doubled (p_h = alpha_bar/alpha_ref)\n")
        rows = []
        keys = sorted({(r["kappa"], r["M"], r["L"]) for r in clo}, key=lambda t: (-t[0], t[1]))
        for kk in keys:
            c = {r["alpha_ref"]: r for r in clo if (r["kappa"], r["M"], r["L"]) == kk}
            base = c.get(2.2e-8)
            if not base:
                continue
            def d(a):
                return ("%+.4f" % (c[a]["delta_inf"] - base["delta_inf"])) if a in c else ""
            rows.append([kk[0], kk[1], kk[2], "%.4f" % base["delta_inf"], d(1.1e-8), d(4.4e-8),
                         " ".join(status(c[a])[:4] for a in sorted(c))])
        if rows:
            print(table(["kappa", "M", "L", "Delta_inf (2.2e-8)", "change at 1.1e-8", "change at 4.4e-8", "status"], rows))
            print()
        print_failed(clo_failed)
    dom_all = load(outdir, "domain")
    dom, dom_failed = split(dom_all)
    if dom_all:
        print("## Domain sensitivity (inlet X_in, half width Y)\n")
        rows = [[r["kappa"], r["M"], r["L"], "%.2f" % r["domain"]["x_in"], "%.2f" % r["domain"]["x_out"],
                 "%.2f" % r["domain"]["y_half"], status(r), "%.4f" % r["delta_inf"], "%.4f" % r["hc"],
                 "%.4f" % delta_fit(r["M"], r["L"], r["kappa"])] for r in dom]
        if rows:
            print(table(["kappa", "M", "L", "x_in", "x_out", "y_half", "status", "Delta_inf", "hc", "fit"], rows))
            print()
        print_failed(dom_failed)
    inl_all = load(outdir, "inlet")
    inl, inl_failed = split(inl_all)
    if inl_all:
        print_inlet(inl)
        print_failed(inl_failed)
    sw = load(outdir, "sweep")
    if sw:
        ok = [r for r in sw if r.get("converged")]
        failed = [r for r in sw if "failed_args" in r]
        print("## Robustness sweep (%d cases, grid %s): %d converged, %d failed to run\n"
              % (len(sw), sw[0].get("grid", "?"), len(ok), len(failed)))
        bad = [r for r in sw if not r.get("converged")]
        if bad:
            rows = [[r.get("kappa", ""), r.get("M", ""), r.get("L", ""), status(r), r.get("reason", r.get("failed_args", ""))]
                    for r in bad]
            print(table(["kappa", "M", "L", "status", "reason"], rows))
        print()


if __name__ == "__main__":
    main()
