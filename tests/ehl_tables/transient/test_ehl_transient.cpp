// Transient EHL with the ball's equation of motion and the damping fit, on coarse grids.
// The 129^2 / 257^2 validation runs (Figures 6-8, Richardson estimates) are in
// scripts/ehl_damping_validate.sh.
#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"
#include "common/physics/ehl_fits.hpp"
#include "ehl_tables/transient/damping_fit.hpp"
#include "ehl_tables/transient/transient_solver.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace ehl;

namespace {

/// The reference case of the CI tests: M = 200, L = 10, kappa = 1 on 65^2 (dX = 0.09375).
TransientProblem coarse_case(double omega, double t_end) {
    TransientProblem p;
    p.steady.M = 200.0;
    p.steady.L = 10.0;
    p.steady.kappa = 1.0;
    p.steady.grid = 65;
    p.omega = omega;
    p.t_end = t_end;
    p.lift = 0.05;
    return p;
}

/// Spring of eq 10 from samples of the paper's fit (eq 6) around M = 200, L = 10.
SolverSpring fit_spring(double M, double L) {
    std::vector<double> Ms, Ds;
    for (double I : {0.7, 0.85, 1.0, 1.2, 1.45}) {
        Ms.push_back(M * I);
        Ds.push_back(common::delta_inf_fit(M * I, L, 1.0).value);
    }
    return SolverSpring(M, Ms, Ds);
}

/// Energy of the ball about equilibrium: V^2/(2 Omega^2) + int_{Deq}^{Delta} (I - 1) dD (Simpson on a fine
/// subdivision of the spring) [-].
double ball_energy(const SpringFunction& spring, double omega, double deq, double D, double V) {
    const int n = 200;
    const double h = (D - deq) / n;
    double s = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        s += w * (spring(deq + k * h).I - 1.0);
    }
    return V * V / (2.0 * omega * omega) + s * h / 3.0;
}

} // namespace

TEST(EhlTransient, InvalidInputIsAnErrorNamingTheField) {
    TransientProblem p = coarse_case(5.13, 1.0);
    p.omega = -1.0;
    try {
        validate(p);
        FAIL() << "expected an error";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("omega"), std::string::npos) << e.what();
    }
    p = coarse_case(5.13, 1.0);
    p.dt = -0.1;
    EXPECT_THROW(validate(p), common::Error);
    p = coarse_case(5.13, 1.0);
    p.steady.grid = 100;
    EXPECT_THROW(run_ehl_transient(p), common::Error);
}

TEST(EhlTransient, SteadySolutionIsAFixedPoint) {
    // no lift, no velocity: the transient equations (BDF2 squeeze term, Newmark equation of motion) must
    // keep the converged steady state
    TransientProblem p = coarse_case(5.13, 1.0);
    p.lift = 0.0;
    p.tol_force = p.tol_force_steady = 1e-6; // tighter than the defaults: the bounds below are set by them
    p.tol_residual_steady = 5e-6;
    const EhlTransientResult r = run_ehl_transient(p);
    ASSERT_TRUE(r.converged) << r.reason;
    ASSERT_EQ(r.steps, 11);
    double dmax = 0.0, fmax = 0.0, hmax = 0.0;
    for (std::size_t n = 0; n < r.history.T.size(); ++n) {
        dmax = std::max(dmax, std::fabs(r.history.delta[n] - r.delta_inf));
        fmax = std::max(fmax, std::fabs(r.history.force[n] - 1.0));
        hmax = std::max(hmax, std::fabs(r.history.hc[n] - r.history.hc[0]));
    }
    std::printf("fixed point: max |Delta - Delta_inf| %.2e, max |F - 1| %.2e, max |hc - hc(0)| %.2e, "
                "cycles/step %.2f\n",
                dmax, fmax, hmax, double(r.total_cycles) / r.steps);
    EXPECT_LT(dmax, 1e-6);
    EXPECT_LT(fmax, 1e-5);
    EXPECT_LT(hmax, 1e-5);
}

TEST(EhlTransient, ForceAndEnergyConsistency) {
    // 1. equation of motion at every step, implicitly coupled: 1/Omega^2 Delta'' + F = 1 at the same level
    // 2. the released (held) film is a steady solution at Delta_0: its force is the self-consistent spring's
    // 3. quasi-static run (no squeeze term): no physical damping -> energy conserved, fitted C ~ 0
    // 4. lubricated run: energy decreases, C > 0 from both the least-squares fit and the energy balance
    const double omega = 5.13;
    TransientProblem p = coarse_case(omega, 3.0);
    const DampingRunResult lub = run_damping(p);
    ASSERT_TRUE(lub.summary.ok) << lub.summary.reason;
    const TransientHistory& h = lub.transient.history;
    double eom = 0.0;
    for (std::size_t n = 0; n < h.T.size(); ++n)
        eom = std::max(eom, std::fabs(h.acceleration[n] / (omega * omega) + h.force[n] - 1.0));
    EXPECT_LT(eom, 5e-6) << "equation of motion residual";
    EXPECT_LT(lub.summary.spring_misfit, 2e-5) << "F(Delta_0) of the held film vs the spring of eq 10";
    EXPECT_LT(lub.transient.force0, 1.0);
    ASSERT_TRUE(lub.spring.has_value());
    const SolverSpring& sp = *lub.spring;
    const SpringFunction fn = [&](double D) { return sp.force(D); };
    const double deq = sp.equilibrium();
    // both equilibria come from steady solves converged to tol_force_steady (dI/dDelta ~ 1.5): they agree to
    // a few times tol_force_steady / 1.5, plus the least-squares misfit of the Delta_inf(M) polynomial
    EXPECT_NEAR(deq, lub.transient.delta_inf, 4.0 * p.tol_force_steady);
    const double e0 = ball_energy(fn, omega, deq, h.delta.front(), h.velocity.front());
    const double e1 = ball_energy(fn, omega, deq, h.delta.back(), h.velocity.back());
    EXPECT_LT(e1, 0.9 * e0) << "the film must dissipate energy";
    EXPECT_GT(lub.fit.C, 0.002);
    EXPECT_GT(lub.fit.C_energy, 0.002);
    EXPECT_NEAR(lub.fit.C_energy, lub.fit.C, 0.3 * lub.fit.C);

    p.squeeze = false;
    const DampingRunResult qs = run_damping(p);
    ASSERT_TRUE(qs.summary.ok) << qs.summary.reason;
    const SolverSpring& sq = *qs.spring;
    const SpringFunction fq = [&](double D) { return sq.force(D); };
    const TransientHistory& g = qs.transient.history;
    const double q0 = ball_energy(fq, omega, sq.equilibrium(), g.delta.front(), g.velocity.front());
    double drift = 0.0;
    for (std::size_t n = 0; n < g.T.size(); ++n)
        drift = std::max(drift,
                         std::fabs(ball_energy(fq, omega, sq.equilibrium(), g.delta[n], g.velocity[n]) - q0));
    std::printf(
        "lubricated: C = %.5f, C_energy = %.5f, E(T)/E(0) = %.3f; quasi-static: C = %.2e, energy drift %.2e "
        "of %.2e\n",
        lub.fit.C, lub.fit.C_energy, e1 / e0, qs.fit.C, drift, q0);
    EXPECT_LT(drift, 0.01 * q0);
    EXPECT_LT(std::fabs(qs.fit.C), 0.03 * lub.fit.C) << "method's own damping";
    EXPECT_LT(qs.fit.rms_relative, 0.01);
}

TEST(EhlTransient, SecondOrderInTime) {
    // lift release at Omega = 5.13 on 65^2, dT = 0.1, 0.05, 0.025 to T = 1: the differences of the Delta and
    // force histories (at the common time levels) shrink by ~4 per halving
    TransientProblem p = coarse_case(5.13, 1.0);
    std::vector<EhlTransientResult> r;
    for (double dt : {0.1, 0.05, 0.025}) {
        p.dt = dt;
        r.push_back(run_ehl_transient(p));
        ASSERT_TRUE(r.back().converged) << r.back().reason;
    }
    double dD[2] = {0, 0}, dF[2] = {0, 0};
    for (std::size_t n = 0; n < r[0].history.T.size(); ++n)
        for (int k = 0; k < 2; ++k) {
            const std::size_t a = n << k, b = n << (k + 1);
            dD[k] = std::max(dD[k], std::fabs(r[k].history.delta[a] - r[k + 1].history.delta[b]));
            dF[k] = std::max(dF[k], std::fabs(r[k].history.force[a] - r[k + 1].history.force[b]));
        }
    const double pD = std::log2(dD[0] / dD[1]), pF = std::log2(dF[0] / dF[1]);
    std::printf("time convergence: max|dDelta| %.3e, %.3e (order %.2f); max|dF| %.3e, %.3e (order %.2f)\n",
                dD[0], dD[1], pD, dF[0], dF[1], pF);
    EXPECT_GT(pD, 1.7);
    EXPECT_LT(pD, 2.5);
    EXPECT_GT(pF, 1.7);
    EXPECT_LT(pF, 2.5);
}

TEST(EhlTransient, StiffFirstStepConvergesWithHeavilyDampedRepeat) {
    // isoviscous narrow contact at a light load (a damping-table job of kappa = 0.15): on 129^2 at dT/2 the
    // first step after the release does not converge with Gauss-Seidel 0.8, 0.6 or 0.4 (residual stays
    // ~0.3); the third repeat (0.3 with Jacobi distributive 0.2) must converge it and the steps after it
    TransientProblem p;
    p.steady.M = 45.65825774016276;
    p.steady.L = 0.0;
    p.steady.kappa = 0.15;
    p.steady.grid = 129;
    p.omega = 5.130199320647456;
    p.dt = 0.025409450214721938;
    p.t_end = 0.06;
    const EhlTransientResult r = run_ehl_transient(p);
    std::printf("kappa = 0.15, M = 45.7, L = 0: %d steps, %d relaxation repeats, %d unconverged\n", r.steps,
                r.relax_fallbacks, r.unconverged_steps);
    EXPECT_TRUE(r.converged) << r.reason;
    EXPECT_EQ(r.unconverged_steps, 0);
    EXPECT_EQ(r.relax_fallbacks, 3);
}

TEST(EhlTransient, AdvectionSchemeOwnDamping) {
    // the wedge/squeeze discretisation (2nd-order upwind, BDF2) transports film modulations q(X - T); at
    // dT = dX its amplitude loss over the contact length 2 at the dry period 1 is the scheme's own damping,
    // and it must vanish with the mesh at third order (second-order scheme: dissipation O(h^3))
    const double w = 2.0 * M_PI;
    const double r129 = advection_amplitude_ratio(6.0 / 128, 6.0 / 128, w, 2.0);
    const double r257 = advection_amplitude_ratio(6.0 / 256, 6.0 / 256, w, 2.0);
    const double r513 = advection_amplitude_ratio(6.0 / 512, 6.0 / 512, w, 2.0);
    std::printf("advection amplitude ratio over 2 units, period 1: 129^2 %.4f, 257^2 %.4f, 513^2 %.5f\n",
                r129, r257, r513);
    EXPECT_GT(r129, 0.8);
    EXPECT_LT(r129, 1.0);
    EXPECT_GT(r257, r129);
    EXPECT_GT(r513, r257);
    const double order = std::log2((1.0 - r257) / (1.0 - r513));
    EXPECT_GT(order, 2.5);
    EXPECT_LT(order, 3.5);
}

TEST(DampingFit, SpringFromSamplesReproducesTheFitSpring) {
    const SolverSpring s = fit_spring(200.0, 10.0);
    EXPECT_LT(s.max_sample_misfit(), 1e-4);
    for (double D : {0.85, 0.9, 0.93, 0.96}) {
        const auto a = s.force(D);
        const auto b = common::ehl_fit_dimensionless_force(D, 200.0, 10.0, 1.0);
        EXPECT_NEAR(a.I, b.I, 2e-4) << D;
        EXPECT_NEAR(a.dI_dDelta, b.dI_dDelta, 5e-3) << D;
    }
    EXPECT_NEAR(s.force(s.equilibrium()).I, 1.0, 1e-12);
}

TEST(DampingFit, RecoversKnownDampingFromSyntheticData) {
    // data produced by the spring-damper model itself (eq 8 with the eq 10 spring, Newmark + Newton):
    // the least-squares fit must return the C it was made with. This checks the optimiser only (an error
    // of the integrator would cancel); RecoversKnownDampingFromAnIndependentIntegrator checks the model
    const SolverSpring s = fit_spring(200.0, 10.0);
    const SpringFunction fn = [&](double D) { return s.force(D); };
    const double omega = 5.13, dt = 0.05, deq = s.equilibrium();
    for (double C : {0.0, 0.0066, 0.02}) {
        const ModelResponse m = integrate_spring_damper(fn, omega, C, deq - 0.05, 0.0, dt, 200);
        std::vector<double> force(m.delta.size());
        for (std::size_t n = 0; n < force.size(); ++n)
            force[n] = m.force[n] + C * m.velocity[n];
        const DampingFit f = fit_damping(fn, omega, dt, m.delta, m.velocity, force);
        EXPECT_NEAR(f.C, C, 1e-7 + 1e-5 * C);
        EXPECT_LT(f.rms, 1e-8);
        EXPECT_NEAR(f.C_energy, C, 0.02 * C + 1e-6); // trapezoidal energy balance: close, not exact
        if (C > 0.0) {
            // linearised damping ratio vs the logarithmic decrement of the (nonlinear) response
            EXPECT_NEAR(f.zeta_log, f.zeta, 0.1 * f.zeta);
        }
    }
    // with a velocity release too
    const ModelResponse m = integrate_spring_damper(fn, omega, 0.01, deq, 0.3, dt, 150);
    std::vector<double> force(m.delta.size());
    for (std::size_t n = 0; n < force.size(); ++n)
        force[n] = m.force[n] + 0.01 * m.velocity[n];
    EXPECT_NEAR(fit_damping(fn, omega, dt, m.delta, m.velocity, force).C, 0.01, 1e-7);
}

namespace {

/// Eq 8, 1/Omega^2 Delta'' + C Delta' + I(Delta) = 1, by classical fourth-order Runge-Kutta with `sub`
/// substeps per dT, sampled at T_n = n dT: a reference independent of the fit's Newmark integrator.
ModelResponse integrate_spring_damper_rk4(const SpringFunction& spring, double omega, double C, double delta0,
                                          double v0, double dt, int steps, int sub) {
    const double w2 = omega * omega, h = dt / sub;
    auto acc = [&](double D, double V) { return w2 * (1.0 - C * V - spring(D).I); };
    ModelResponse r;
    double D = delta0, V = v0;
    for (int n = 0; n <= steps; ++n) {
        r.delta.push_back(D);
        r.velocity.push_back(V);
        r.force.push_back(spring(D).I);
        if (n == steps) break;
        for (int k = 0; k < sub; ++k) {
            const double k1d = V, k1v = acc(D, V);
            const double k2d = V + 0.5 * h * k1v, k2v = acc(D + 0.5 * h * k1d, V + 0.5 * h * k1v);
            const double k3d = V + 0.5 * h * k2v, k3v = acc(D + 0.5 * h * k2d, V + 0.5 * h * k2v);
            const double k4d = V + h * k3v, k4v = acc(D + h * k3d, V + h * k3v);
            D += h / 6.0 * (k1d + 2.0 * k2d + 2.0 * k3d + k4d);
            V += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
    }
    return r;
}

/// Every `stride`-th sample of a response.
ModelResponse every(const ModelResponse& m, int stride) {
    ModelResponse r;
    for (std::size_t n = 0; n < m.delta.size(); n += stride) {
        r.delta.push_back(m.delta[n]);
        r.velocity.push_back(m.velocity[n]);
        r.force.push_back(m.force[n]);
    }
    return r;
}

/// Fits C to samples of an exact response of eq 8 (made with damping C, sampled at dT_min = 0.05/32 over
/// T = 10) at dT = 0.05/2^j, j = 0..5. Newmark average acceleration is the trapezoidal rule, whose decay
/// rate and frequency are off by (w_n dT)^2/4 and (w_n dT)^2/12 relative (w_n = Omega sqrt(dI/dDelta)); the
/// least-squares C must therefore converge to C at second order. Required: at dT <= 0.0125 (w_n dT <= 0.08)
/// |C_fit/C - 1| < (w_n dT)^2/4, and observed order 2 +- 0.2 between the two finest steps. At the coarser
/// steps the phase error accumulated over the window (w_n T (w_n dT)^2/12: 0.57 rad at dT = 0.05) adds an
/// O(dT^4) part that is only printed (the transient runs share Newmark and their time levels with the fit).
void expect_fit_converges_at_second_order(const SpringFunction& fn, double omega, double C,
                                          const ModelResponse& exact, const char* what) {
    double err[6] = {0, 0, 0, 0, 0, 0};
    for (int j = 0; j < 6; ++j) {
        const double dt = 0.05 / (1 << j);
        const ModelResponse m = every(exact, 32 >> j);
        std::vector<double> force(m.delta.size());
        for (std::size_t n = 0; n < force.size(); ++n)
            force[n] = m.force[n] + C * m.velocity[n];
        const DampingFit f = fit_damping(fn, omega, dt, m.delta, m.velocity, force);
        err[j] = f.C / C - 1.0;
        const double wdt = omega * std::sqrt(f.stiffness) * dt;
        std::printf("%s, C = %.4f (zeta %.3f), dT = %.5f: C_fit = %.7f, relative error %+.2e, (w_n dT)^2/4 = "
                    "%.2e\n",
                    what, C, f.zeta, dt, f.C, err[j], 0.25 * wdt * wdt);
        if (j >= 2) {
            EXPECT_LT(std::fabs(err[j]), 0.25 * wdt * wdt) << what << ", dT " << dt;
        }
        EXPECT_NEAR(f.C_energy, C, 1e-3 * C) << what << ", dT " << dt; // trapezoidal energy balance
    }
    const double order = std::log2(err[4] / err[5]);
    std::printf("  observed order between dT = 0.05/16 and 0.05/32: %.3f\n", order);
    EXPECT_NEAR(order, 2.0, 0.2) << what;
}

} // namespace

TEST(DampingFit, RecoversKnownDampingFromAnIndependentIntegrator) {
    // data of eq 8 with the nonlinear eq 10 spring from RK4 (2 substeps of dT_min, its error checked
    // against 4), fitted with the fit's Newmark model on coarser time levels
    const SolverSpring s = fit_spring(200.0, 10.0);
    const SpringFunction fn = [&](double D) { return s.force(D); };
    const double omega = 5.13, deq = s.equilibrium(), dt_min = 0.05 / 32;
    for (double C : {0.0066, 0.02}) {
        const ModelResponse m = integrate_spring_damper_rk4(fn, omega, C, deq - 0.05, 0.0, dt_min, 6400, 2);
        const ModelResponse m2 = integrate_spring_damper_rk4(fn, omega, C, deq - 0.05, 0.0, dt_min, 6400, 4);
        double rk = 0.0;
        for (std::size_t n = 0; n < m.delta.size(); ++n)
            rk = std::max(rk, std::fabs(m.delta[n] - m2.delta[n]));
        EXPECT_LT(rk, 1e-10) << "RK4 reference not converged";
        expect_fit_converges_at_second_order(fn, omega, C, m, "RK4 data, eq 10 spring");
    }
}

TEST(DampingFit, RecoversKnownDampingFromTheClosedFormOscillator) {
    // linear spring I = 1 + k (Delta - Delta_eq): the exact damped oscillation, no integrator at all
    const double omega = 5.13, k = 1.6, deq = 0.92, lift = 0.05, dt_min = 0.05 / 32;
    const SpringFunction fn = [&](double D) { return common::DimensionlessSpring{1.0 + k * (D - deq), k}; };
    for (double C : {0.0066, 0.02, 0.1}) {
        const double wn = omega * std::sqrt(k), zeta = C * omega / (2.0 * std::sqrt(k));
        const double wd = wn * std::sqrt(1.0 - zeta * zeta), a = zeta * wn;
        ModelResponse m;
        for (int n = 0; n <= 6400; ++n) {
            const double t = n * dt_min, e = std::exp(-a * t);
            const double x = -lift * e * (std::cos(wd * t) + a / wd * std::sin(wd * t));
            m.delta.push_back(deq + x);
            m.velocity.push_back(lift * e * (wd + a * a / wd) * std::sin(wd * t));
            m.force.push_back(1.0 + k * x);
        }
        expect_fit_converges_at_second_order(fn, omega, C, m, "closed form, linear spring");
    }
}

TEST(DampingFit, NewmarkModelWithoutDampingConservesEnergy) {
    const SolverSpring s = fit_spring(200.0, 10.0);
    const SpringFunction fn = [&](double D) { return s.force(D); };
    const double omega = 5.13, deq = s.equilibrium();
    const ModelResponse m = integrate_spring_damper(fn, omega, 0.0, deq - 0.05, 0.0, 0.05, 400);
    const double e0 = ball_energy(fn, omega, deq, m.delta.front(), m.velocity.front());
    double drift = 0.0;
    for (std::size_t n = 0; n < m.delta.size(); ++n)
        drift = std::max(drift, std::fabs(ball_energy(fn, omega, deq, m.delta[n], m.velocity[n]) - e0));
    EXPECT_LT(drift, 2e-3 * e0);
}

namespace {
/// Cheap error-estimate settings: 65^2 base at Omega = 5.13, dT = 0.1 (and 0.05), to T = t_end.
DampingSettings cheap_estimate(double M, double L, double t_end) {
    DampingSettings ds;
    ds.run.steady.M = M;
    ds.run.steady.L = L;
    ds.run.steady.grid = 65;
    ds.run.omega = 5.13;
    ds.run.t_end = t_end;
    ds.run.dt = 0.1;
    return ds;
}
} // namespace

TEST(DampingFit, ErrorEstimateOnCoarseGrids) {
    // the Richardson bookkeeping on a cheap case: 65^2 base, 33^2 is too coarse for M = 200, so a lighter
    // load (M = 50, L = 5) with base 65^2, coarse 33^2, dT = 0.1 and 0.05, T = 2
    const DampingEstimate e = estimate_damping(cheap_estimate(50.0, 5.0, 2.0));
    ASSERT_GE(e.status, 0) << e.reason;
    ASSERT_NE(e.status, 2) << e.reason;
    std::printf("M = 50, L = 5, 65^2: C = %.5f, time part %.2e (dT/2: %.5f), space part %.2e (33^2: %.5f), "
                "status %d %s\n",
                e.C, e.time_part, e.fine_time.C, e.space_part, e.space_run.C, e.status, e.reason.c_str());
    EXPECT_TRUE(e.base.ok && e.fine_time.ok && e.space_run.ok);
    EXPECT_EQ(e.space_run.grid, 33);
    EXPECT_DOUBLE_EQ(e.fine_time.dt, 0.05);
    EXPECT_DOUBLE_EQ(e.time_part, (e.base.C - e.fine_time.C) / 0.75);
    EXPECT_DOUBLE_EQ(e.space_part, (e.space_run.C - e.base.C) / 3.0);
    EXPECT_DOUBLE_EQ(e.numerical_error, e.time_part + e.space_part);
    EXPECT_EQ(e.status == 4, std::fabs(e.numerical_error) > 0.2 * e.C);
    EXPECT_GT(e.C, 0.0);
}

TEST(DampingFit, ErrorEstimateFallsBackToRefinedGrid) {
    // M = 200, L = 10 cannot be resolved on 33^2 (the coarse grid of a 65^2 base): the spatial part then
    // comes from the refined grid 129^2, with rho = h_s/h = 1/2 in the Richardson formula
    DampingSettings ds = cheap_estimate(200.0, 10.0, 1.0);
    ds.spring_points = 3;
    const DampingEstimate e = estimate_damping(ds);
    ASSERT_TRUE(e.base.ok && e.fine_time.ok && e.space_run.ok) << e.reason;
    EXPECT_EQ(e.space_run.grid, 129);
    EXPECT_DOUBLE_EQ(e.space_part, (e.space_run.C - e.base.C) / (0.25 - 1.0));
    EXPECT_DOUBLE_EQ(e.numerical_error, e.time_part + e.space_part);
    ds.refine_on_coarse_failure = false;
    const DampingEstimate f = estimate_damping(ds);
    EXPECT_EQ(f.status, 2);
    EXPECT_NE(f.reason.find("coarse-grid run (grid 33"), std::string::npos) << f.reason;
}
