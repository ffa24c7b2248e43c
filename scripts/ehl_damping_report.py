#!/usr/bin/python3
"""Markdown report of scripts/ehl_damping_validate.sh: reads <dir>/<section>.jsonl, prints the report.

  ehl_damping_report.py <dir> > <dir>/report.md

<dir> is the script's $OUT; the sections fig7, fig8, fig6, kappa, checks, convergence, sensitivity and bench
are read when present (one `ehl_tables transient --json` object per line), missing ones are skipped.
"""
import json
import os
import platform
import subprocess
import sys
import time


def load(d, name):
    p = os.path.join(d, name + ".jsonl")
    if not os.path.exists(p):
        return None
    return [json.loads(line) for line in open(p) if line.strip()]


def eq11(M, L):
    return (0.98 - L / 60.0) * M ** (-0.83 - L / 125.0)


def g(x, f="%.4g"):
    return "-" if x is None else f % x


def machine():
    cpu = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cores = os.cpu_count()
    try:
        load = open("/proc/loadavg").read().split()[:3]
    except OSError:
        load = ["?"]
    return "%s, %s cores, %s (load average at report time %s)" % (cpu, cores, platform.platform(), " ".join(load))


def est_cols(r):
    return [g(r.get("C"), "%.5f"), g(r.get("time_part"), "%+.2e"), g(r.get("space_part"), "%+.2e"),
            g(r.get("numerical_error"), "%+.2e"),
            g(100 * abs(r["numerical_error"]) / r["C"] if r.get("C") and "numerical_error" in r else None, "%.1f %%"),
            r.get("status", "-"), g(r.get("C_extrapolated"), "%.5f")]


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def main(d):
    print("# Transient EHL and damping validation\n")
    print("Generated %s by scripts/ehl_damping_report.py from %s.  " % (time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), d))
    print("Machine: %s.  " % machine())
    anyrun = None
    for s in ("fig7", "fig8", "bench", "kappa", "checks", "convergence", "fig6"):
        rr = load(d, s)
        if rr:
            anyrun = next((r for r in rr if "version" in r), None)
            if anyrun:
                break
    if anyrun:
        print("ehl_tables %s (commit %s); closure %s + %s, alpha_ref = %g 1/Pa.\n" % (
            anyrun["version"], anyrun["commit"], anyrun["viscosity"], anyrun["density"], anyrun["alpha_ref"]))
    print("C is the least-squares damping of eq 8 (self-consistent spring of eq 10 from the same solver's steady "
          "Delta_inf, Newmark + Newton, same time levels) over the whole run [0, T_end]. Numerical part = time part "
          "(C(dT) - C(dT/2))/(3/4) + space part (C(coarse grid) - C(grid))/3 (Richardson, second order assumed); "
          "C_extrapolated = C - numerical part; flagged when |numerical part| > 20 % of C. C_energy = "
          "int (F - I(Delta)) V dT / int V^2 dT (energy balance, independent of the phase).\n")

    f7 = load(d, "fig7")
    if f7:
        print("## Figure 7: M = 200, L = 10, Omega = 2.5, kappa = 1 (paper: C ~ 0.005)\n")
        rows = []
        for r in f7:
            if "C" not in r:
                rows.append(["failed: " + r.get("failed_args", "")] + [""] * 10)
                continue
            rows.append([r["grid"], g(r["dt"]), *est_cols(r), g(r["C_energy"], "%.5f"), g(r["C_fit_rms"], "%.2e"),
                         g(100 * r["C_fit_rms_relative"], "%.1f %%"), g(r["zeta"], "%.4f"), g(r["zeta_log"], "%.4f")])
        print(table(["grid", "dT", "C", "time part", "space part", "numerical", "abs(num)/C", "status", "C_extrap",
                     "C_energy", "fit rms", "rms/amplitude", "zeta", "zeta_log"], rows))
        print("\nPlot: fig7.png (EHL solid, fitted spring-damper dashed).\n")

    f8 = load(d, "fig8")
    if f8:
        print("## Figure 8: Omega = 5.13, kappa = 1: C vs eq 11 (target: within 30 % for M in [20, 500], "
              "L in [0, 10]; decreasing with M and L)\n")
        rows, ok30, n30, ok30x = [], 0, 0, 0
        good = [r for r in f8 if "C" in r and r.get("converged")]
        for r in sorted(good, key=lambda r: (r["L"], r["M"])):
            c11 = eq11(r["M"], r["L"])
            ratio = r["C"] / c11
            ratiox = r.get("C_extrapolated", r["C"]) / c11
            n30 += 1
            ok30 += abs(ratio - 1) <= 0.3
            ok30x += abs(ratiox - 1) <= 0.3
            rows.append([g(r["M"], "%g"), g(r["L"], "%g"), *est_cols(r), "%.5f" % c11, "%.3f" % ratio,
                         "%.3f" % ratiox, g(r["C_energy"], "%.5f"), g(100 * r["C_fit_rms_relative"], "%.1f %%")])
        print(table(["M", "L", "C", "time part", "space part", "numerical", "abs(num)/C", "status", "C_extrap",
                     "eq 11", "C/eq11", "C_extrap/eq11", "C_energy", "rms/ampl"], rows))
        bad = [r for r in f8 if not ("C" in r and r.get("converged"))]
        print("\nWithin 30 %% of eq 11: C %d of %d, C_extrapolated %d of %d. Not converged / failed: %d %s" % (
            ok30, n30, ok30x, n30, len(bad), "; ".join(r.get("reason", r.get("failed_args", "")) for r in bad)))
        # monotonicity
        def mono(key_fix, key_var):
            viol, pairs = [], 0
            fixed = sorted({r[key_fix] for r in good})
            for v in fixed:
                rr = sorted([r for r in good if r[key_fix] == v], key=lambda r: r[key_var])
                for a, b in zip(rr, rr[1:]):
                    pairs += 1
                    if not b["C"] < a["C"]:
                        viol.append("%s = %g: C(%s = %g) = %.5f >= C(%s = %g) = %.5f" % (
                            key_fix, v, key_var, b[key_var], b["C"], key_var, a[key_var], a["C"]))
            return pairs, viol
        pM, vM = mono("L", "M")
        pL, vL = mono("M", "L")
        print("\nC decreasing with M at fixed L: %d of %d neighbour pairs%s.  " % (pM - len(vM), pM,
              "" if not vM else " (violations: " + "; ".join(vM) + ")"))
        print("C decreasing with L at fixed M: %d of %d neighbour pairs%s.\n" % (pL - len(vL), pL,
              "" if not vL else " (violations: " + "; ".join(vL) + ")"))
        print("Plot: fig8.png.\n")

    f6 = load(d, "fig6")
    if f6:
        print("## Figure 6: M = 200, L = 10, Omega = 10 (film modulations)\n")
        rows = [[r.get("grid"), g(r.get("dt")), g(r.get("C"), "%.5f"), g(r.get("advection_amplitude_ratio"), "%.3f"),
                 r.get("converged")] for r in f6]
        print(table(["grid", "dT", "C", "advection amplitude ratio over 2 units", "converged"], rows))
        print("\nSnapshots at T = 6: fig6_129.png, fig6_257.png (right: H - H_steady in the pressurised zone).\n")

    kp = load(d, "kappa")
    if kp:
        print("## Elliptical contacts: M = 200, L = 10, Omega = 5.13\n")
        rows = []
        for r in kp:
            if "C" not in r:
                rows.append(["failed"] + [""] * 9)
                continue
            rows.append([g(r["kappa"], "%g"), r["grid"], *est_cols(r), g(r["C_energy"], "%.5f"),
                         r.get("converged"), r.get("reason", "") or r.get("status_reason", "")])
        print(table(["kappa", "grid", "C", "time part", "space part", "numerical", "abs(num)/C", "status", "C_extrap",
                     "C_energy", "converged", "note"], rows))
        print()

    ck = load(d, "checks")
    if ck:
        print("## Runs without physical damping, and a velocity release\n")
        rows = [[g(r.get("kappa"), "%g"), "quasi-static (no squeeze term)" if r.get("quasi_static") else
                 "velocity %g, lift %g" % (r.get("velocity", 0), r.get("lift", 0)), g(r.get("C"), "%.2e"),
                 g(r.get("C_energy"), "%.2e"), g(r.get("C_fit_rms"), "%.2e"),
                 g(r.get("advection_amplitude_ratio"), "%.3f"), r.get("converged")] for r in ck]
        print(table(["kappa", "run", "C", "C_energy", "fit rms", "advection amplitude ratio", "converged"], rows))
        print("\nThe quasi-static run has no dissipation mechanism (the force is a function of Delta only): its C is "
              "the method's own damping (time integration, coupling, spring, fit). The advection amplitude ratio is "
              "the scheme's own damping of film modulations (2nd-order upwind + BDF2 at this dX, dT and the run's "
              "frequency) over the contact length 2.\n")

    cv = load(d, "convergence")
    if cv:
        print("## Grid and time-step convergence of C: M = 200, L = 10, Omega = 5.13\n")
        rows = [[r.get("grid"), g(r.get("dt")), g(r.get("C"), "%.5f"), g(r.get("C_energy"), "%.5f"),
                 g(r.get("C_fit_rms"), "%.2e"), g(r.get("cycles_per_step"), "%.2f"), g(r.get("transient_cpu_s"), "%.1f")]
                for r in cv]
        print(table(["grid", "dT", "C", "C_energy", "fit rms", "cycles/step", "CPU s"], rows))
        print()

    se = load(d, "sensitivity")
    if se:
        print("## Sensitivity of C: closure, fit window, lift\n")
        rows = [[r.get("args", ""), g(r.get("C"), "%.5f"), g(r.get("C_energy"), "%.5f"),
                 g(100 * r.get("C_fit_rms_relative", 0), "%.1f %%"), g(r.get("zeta_log"), "%.4f"), r.get("converged")]
                for r in se]
        print(table(["run", "C", "C_energy", "rms/ampl", "zeta_log", "converged"], rows))
        print()

    bn = load(d, "bench")
    if bn:
        print("## Performance: 129^2, T = 10 (target <= 60 s on one core)\n")
        rows = [[r.get("grid"), g(r.get("dt")), r.get("steps"), g(r.get("cycles_per_step"), "%.2f"),
                 g(r.get("work_units_per_step"), "%.1f"), g(r.get("time_per_step_s"), "%.4f"),
                 g(r.get("cpu_per_step_s"), "%.4f"), g(r.get("transient_wall_s"), "%.1f"),
                 g(r.get("transient_cpu_s"), "%.1f"), g(r.get("wall_s"), "%.1f")] for r in bn]
        print(table(["grid", "dT", "steps", "cycles/step", "work units/step", "wall s/step", "CPU s/step",
                     "transient wall s", "transient CPU s", "incl. spring + fit, wall s"], rows))
        print()


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0)
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
