#!/usr/bin/python3
"""Refit the damping C of an `ehl_tables transient --out run.h5` file with another EHL spring.

usage: scripts/refit_damping.py RUN.h5 [--variants] [--csv OUT.csv]

The spring-damper model eq 8, 1/Omega^2 Delta'' + C Delta' + I(Delta) = 1, is integrated by Newmark average
acceleration with Newton iteration on the run's own time levels from its release state, and C is the least-squares
value (golden-section search on the rms of model - run Delta(T)), for two springs of eq 10,
Delta = Delta_inf(I M, L) I^(2/3):
  solver  the run's self-consistent spring (its steady Delta_inf samples /spring/M, /spring/delta_inf, a cubic in
          ln M as ehl_tables uses): an independent re-implementation of the C++ fit, which it should reproduce;
  eq6     the paper's corrected curve fit eq 6 for Delta_inf (kappa = 1 only), i.e. what the paper's own spring
          would give for the same EHL response.
Prints C, the fit rms and the spring's equilibrium and stiffness dI/dDelta for both, and the run's oscillation
frequency from the zero crossings of Delta(T). --variants (kappa = 1) separates what of the eq6 spring moves C:
the solver spring shifted in Delta to eq 6's equilibrium, and scaled in I - 1 to eq 6's stiffness. Needs /usr/bin/python3 with numpy and h5py (Debian packages).
"""
import argparse
import math
import sys

import h5py
import numpy as np


def eq6_delta_inf(M, L):
    """Corrected eq 6 (docs/physics_conventions.md, Corrected equations): Delta_inf = 1 - p(L) M^q(L), kappa = 1."""
    p = ((4.0 - 0.2 * L) ** 7 + (3.5 + 0.1 * L) ** 7) ** (1.0 / 7.0)
    q = -(0.6 + 0.6 * (L + 3.0) ** -0.5)
    return 1.0 - p * M ** q, -p * q * M ** q  # value, d/d ln M


def solver_delta_inf(M0, Ms, Ds):
    """Least-squares polynomial of degree min(3, n - 1) in x = ln(M'/M0) through the samples."""
    x = np.log(np.asarray(Ms) / M0)
    c = np.polyfit(x, np.asarray(Ds), min(3, len(Ms) - 1))
    dc = np.polyder(c)
    return lambda M: (np.polyval(c, math.log(M / M0)), np.polyval(dc, math.log(M / M0)))


def make_spring(delta_inf, M):
    """I(Delta) and dI/dDelta of eq 10 by Newton in ln I."""
    def force(D):
        u = 1.5 * math.log(max(D, 1e-6))  # ln I start: dry Hertz
        for _ in range(60):
            I = math.exp(u)
            d, dd = delta_inf(I * M)
            g = d * I ** (2.0 / 3.0) - D
            dg = (dd + (2.0 / 3.0) * d) * I ** (2.0 / 3.0)  # d/d ln I
            step = g / dg
            u -= step
            if abs(step) < 1e-14:
                break
        else:
            raise ValueError(f"spring: Newton for I(Delta = {D:.6g}) at M = {M:g} did not converge")
        I = math.exp(u)
        d, dd = delta_inf(I * M)
        return I, I / ((dd + (2.0 / 3.0) * d) * I ** (2.0 / 3.0))
    return force


def simulate(force, omega, C, T, D0, V0):
    dt = T[1] - T[0]
    x, v = D0, V0
    a = omega ** 2 * (1.0 - C * v - force(x)[0])
    out = np.empty(len(T))
    out[0] = x
    b = 0.25 * dt * dt
    for n in range(1, len(T)):
        x1 = x + dt * v + b * a  # predictor a1 = a
        for _ in range(50):
            a1 = (x1 - x - dt * v - b * a) / b
            v1 = v + 0.5 * dt * (a + a1)
            I, k = force(x1)
            r = a1 / omega ** 2 + C * v1 + I - 1.0
            J = 1.0 / (b * omega ** 2) + C * 0.5 * dt / b + k
            dx = -r / J
            x1 += dx
            if abs(dx) < 1e-14:
                break
        a1 = (x1 - x - dt * v - b * a) / b
        v = v + 0.5 * dt * (a + a1)
        x, a = x1, a1
        out[n] = x
    return out


def fit(force, omega, T, D, V0):
    rms = lambda C: float(np.sqrt(np.mean((simulate(force, omega, C, T, D[0], V0) - D) ** 2)))
    # coarse scan (widened while the best point is its upper end), then golden section around the best point
    hi = 0.05
    while True:
        Cs = np.linspace(0.0, hi, 26)
        e = [rms(C) for C in Cs]
        i = int(np.argmin(e))
        if i < len(Cs) - 1:
            break
        if hi > 1e3:
            raise ValueError("fit: the rms still falls at C = 1000")
        hi *= 4.0
    a, b = Cs[max(i - 1, 0)], Cs[min(i + 1, len(Cs) - 1)]
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = rms(c), rms(d)
    while b - a > 1e-7:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = rms(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = rms(d)
    C = 0.5 * (a + b)
    return C, rms(C)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="HDF5 file of ehl_tables transient --out")
    ap.add_argument("--variants", action="store_true",
                    help="also the solver spring shifted to eq 6's equilibrium and scaled to its stiffness")
    ap.add_argument("--csv", help="also write the results as CSV")
    a = ap.parse_args()
    try:
        f = h5py.File(a.run, "r")
    except OSError as e:
        sys.exit(f"refit_damping: cannot open {a.run}: {e}")
    with f:
        for k in ("history/T", "history/delta", "history/velocity", "spring/M", "spring/delta_inf"):
            if k not in f:
                sys.exit(f"refit_damping: {a.run} has no /{k} (not an ehl_tables transient --out file?)")
        for k in ("M", "L", "kappa", "omega", "C"):
            if k not in f.attrs:
                sys.exit(f"refit_damping: {a.run} has no root attribute {k} (not an ehl_tables transient --out file?)")
        T = f["history/T"][()]
        D = f["history/delta"][()]
        V0 = float(f["history/velocity"][0])
        Ms, Ds = f["spring/M"][()], f["spring/delta_inf"][()]
        M, L, kappa, omega = (float(f.attrs[k]) for k in ("M", "L", "kappa", "omega"))
        C_code = float(f.attrs["C"])
    if len(T) < 3 or not np.allclose(np.diff(T), T[1] - T[0], rtol=1e-9, atol=0.0):
        sys.exit("refit_damping: the history needs equal time steps")
    springs = [("solver", solver_delta_inf(M, Ms, Ds))]
    if abs(kappa - 1.0) < 1e-12:
        springs.append(("eq6", lambda Mp: eq6_delta_inf(Mp, L)))
    else:
        print(f"refit_damping: kappa = {kappa}: the eq 6 spring is for kappa = 1 only, left out")
    x = D - np.mean(D[len(D) // 2:])
    zc = [T[i] - x[i] * (T[i + 1] - T[i]) / (x[i + 1] - x[i]) for i in range(len(x) - 1) if x[i] < 0 <= x[i + 1]]
    w_run = 2 * math.pi / float(np.mean(np.diff(zc[1:]))) if len(zc) >= 3 else float("nan")
    print(f"run: M = {M:g}, L = {L:g}, kappa = {kappa:g}, Omega = {omega:g}, {len(T)} steps of dT = {T[1] - T[0]:.6g}; "
          f"C of ehl_tables = {C_code:.6g}; oscillation w = {w_run:.5f} (zero crossings)")
    forces = [(name, make_spring(dinf, M), dinf(M)[0]) for name, dinf in springs]
    if a.variants and len(forces) == 2:
        base, eq0 = forces[0][1], forces[0][2]
        eq6, eq6_eq = forces[1][1], forces[1][2]
        scale = eq6(eq6_eq)[1] / base(eq0)[1]
        shift = eq6_eq - eq0

        def shifted(D, base=base, shift=shift):
            return base(D - shift)

        def scaled(D, base=base, scale=scale):
            I, k = base(D)
            return 1.0 + scale * (I - 1.0), scale * k
        forces += [("solver shifted to eq6 equilibrium", shifted, eq6_eq), ("solver scaled to eq6 stiffness", scaled, eq0)]
    rows = []
    for name, force, eq in forces:
        k = force(eq)[1]
        try:
            C, e = fit(force, omega, T, D, V0)
        except ValueError as err:
            sys.exit(f"refit_damping: spring {name}: {err}")
        rows.append((name, C, e, eq, k, omega * math.sqrt(k)))
        print(f"spring {name}: C = {C:.6g}, fit rms = {e:.4g}, equilibrium Delta = {eq:.6f}, "
              f"dI/dDelta = {k:.5f}, model w = {omega * math.sqrt(k):.5f}")
    if a.csv:
        with open(a.csv, "w") as out:
            out.write("spring,C,fit_rms,equilibrium,stiffness,model_w,run_w\n")
            for r in rows:
                out.write(",".join(str(v) for v in r) + f",{w_run}\n")


if __name__ == "__main__":
    main()
