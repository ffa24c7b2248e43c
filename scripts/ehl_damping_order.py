#!/usr/bin/python3
"""Observed order of convergence of the damping C, from `scripts/ehl_damping_validate.sh order`.

  ehl_damping_order.py <order.jsonl> <runs.csv> <summary.csv>

Reads the runs (one `ehl_tables transient --json` object per line, tagged with "series"), writes every run to
<runs.csv> and, for each Omega and series (space: grids 65, 129, 257 at the fixed 129^2 dT; both: the three
grids at their own dT = dX; time: 129^2 at dT, dT/2, dT/4, and dT/2, dT/4, dT/8 where dT/8 was run), the
three C values, the observed order
p = log2((C1 - C2)/(C2 - C3)) and the error of the 129^2, dT = dX value (the base run of the table) as
the stored estimate assumes it (Richardson with order 2 from the first two levels, as estimate_damping) and
as the three levels give it (Richardson with the observed p: C_inf = C3 - (C2 - C3)/(2^p - 1)) to
<summary.csv>, with a row "total" per Omega: the stored estimate (time + space part, order 2) against the
same sum with the observed orders; prints the summary as a Markdown table.
"""
import csv
import json
import math
import sys


def load(path):
    runs = []
    for line in open(path):
        if line.strip():
            d = json.loads(line)
            if "failed_args" in d:
                print("failed run: %s (%s)" % (d["failed_args"], d.get("series")), file=sys.stderr)
                continue
            runs.append(d)
    return runs


def close(a, b):
    return abs(a - b) <= 1e-9 * max(abs(a), abs(b))


def main(src, runs_csv, summary_csv):
    runs = load(src)
    cols = ["omega", "series", "grid", "dt", "dx", "C", "C_energy", "C_fit_rms_relative", "zeta", "steps",
            "cycles_per_step", "converged", "wall_s", "alpha_ref", "lift", "t_end", "commit"]
    with open(runs_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for d in runs:
            w.writerow([d.get(c) for c in cols])
    out = []
    for om in sorted({d["omega"] for d in runs}, reverse=True):
        rs = [d for d in runs if d["omega"] == om and d.get("converged")]
        base = [d for d in rs if d["grid"] == 129 and close(d["dt"], d["dx"])]
        if not base:
            print("Omega = %g: no converged 129^2 base run" % om, file=sys.stderr)
            continue
        b = base[-1]
        dt0 = b["dt"]

        def find(grid, dt):
            m = [d for d in rs if d["grid"] == grid and close(d["dt"], dt)]
            return m[-1] if m else None

        def own(grid):
            m = [d for d in rs if d["grid"] == grid and close(d["dt"], d["dx"])]
            return m[-1] if m else None

        series = {
            # coarse -> fine; index of the base run (129^2, dT = dX) in each series (None: not in it)
            "space": ([find(65, dt0), b, find(257, dt0)], 1, "grid 65/129/257, dT %.6g" % dt0),
            "both": ([own(65), b, own(257)], 1, "grid 65/129/257, dT = dX"),
            "time": ([b, find(129, dt0 / 2), find(129, dt0 / 4)], 0, "129^2, dT %.6g/2/4" % dt0),
        }
        if find(129, dt0 / 8):  # optional finer level (ORDER_TIME_FACTORS): the next triple
            series["time (finer)"] = ([find(129, dt0 / 2), find(129, dt0 / 4), find(129, dt0 / 8)], None,
                                      "129^2, dT %.6g/2/4/8" % dt0)
        for name, (r3, ib, label) in series.items():
            row = {"omega": om, "series": name, "levels": label}
            if any(r is None for r in r3):
                row["note"] = "missing or failed run"
                out.append(row)
                continue
            C = [r["C"] for r in r3]
            row.update({"C1": C[0], "C2": C[1], "C3": C[2],
                        "h1": r3[0]["grid"] if name != "time" else r3[0]["dt"],
                        "h2": r3[1]["grid"] if name != "time" else r3[1]["dt"],
                        "h3": r3[2]["grid"] if name != "time" else r3[2]["dt"]})
            d12, d23 = C[0] - C[1], C[1] - C[2]
            row["ratio"] = d12 / d23 if d23 != 0.0 else float("nan")
            # the stored estimate: order 2 from the base and its coarser (space) or finer (time) neighbour
            if ib is not None:
                row["base_error_p2"] = d12 / 3.0 if name != "time" else d12 / 0.75
            if row["ratio"] > 0.0:
                p = math.log2(row["ratio"])
                row["p_observed"] = p
                c_inf = C[2] - d23 / (2.0 ** p - 1.0)
                row["C_extrapolated"] = c_inf
                if ib is not None:
                    row["base_error_observed"] = C[ib] - c_inf
            else:
                row["p_observed"] = float("nan")
                row["note"] = "differences change sign: not in the asymptotic range"
            out.append(row)
        # the stored estimate of the table (estimate_damping): time part + space part, both with order 2
        parts = {r["series"]: r for r in out if r["omega"] == om and "C1" in r}
        if "time" in parts and "space" in parts:
            t, sp = parts["time"], parts["space"]
            row = {"omega": om, "series": "total", "levels": "time + space parts",
                   "base_error_p2": t["base_error_p2"] + sp["base_error_p2"]}
            if "base_error_observed" in t and "base_error_observed" in sp:
                row["base_error_observed"] = t["base_error_observed"] + sp["base_error_observed"]
            if "base_error_observed" in parts.get("both", {}):
                row["note"] = "both series (three levels, observed p): %+.3e" % parts["both"]["base_error_observed"]
            out.append(row)
    keys = ["omega", "series", "levels", "h1", "h2", "h3", "C1", "C2", "C3", "ratio", "p_observed",
            "C_extrapolated", "base_error_p2", "base_error_observed", "note"]
    with open(summary_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in out:
            w.writerow({k: r.get(k, "") for k in keys})

    def g(x, fmt):
        return "-" if x is None or x == "" else fmt % x

    print("| Omega | series | levels | C1 | C2 | C3 | (C1-C2)/(C2-C3) | p | error of the 129^2 C: "
          "order 2 assumed | with observed p | note |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in out:
        print("| %.4g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["omega"], r["series"], r["levels"], g(r.get("C1"), "%.6f"), g(r.get("C2"), "%.6f"),
            g(r.get("C3"), "%.6f"), g(r.get("ratio"), "%.3f"), g(r.get("p_observed"), "%.2f"),
            g(r.get("base_error_p2"), "%+.2e"), g(r.get("base_error_observed"), "%+.2e"), r.get("note", "")))


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if sys.argv[1:] in (["-h"], ["--help"]) else 2)
    main(*sys.argv[1:])
