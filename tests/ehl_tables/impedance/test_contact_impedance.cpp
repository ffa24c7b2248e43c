// Forced oscillation of the lubricated contact: dynamic stiffness k(w) and damping C(w) (65^2 grids).
// The 129^2 frequency sweeps are in scripts/ehl_damping_validate.sh impedance.
#include "common/core/error.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/transient/damping_fit.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <tuple>
#include <vector>

using namespace ehl;

namespace {

/// M = 200, L = 10, kappa = 1 on 65^2, w = 3 (about the free oscillation at Omega = 2.5).
ImpedanceSettings coarse_forced(double w, double amplitude) {
    ImpedanceSettings s;
    s.run.steady.M = 200.0;
    s.run.steady.L = 10.0;
    s.run.steady.kappa = 1.0;
    s.run.steady.grid = 65;
    s.run.lift = 0.0;
    s.run.tol_force = impedance_tol_force;
    s.run.tol_residual = impedance_tol_residual;
    s.w = w;
    s.amplitude = amplitude;
    return s;
}

} // namespace

TEST(ContactImpedance, HarmonicFitRecoversKnownCoefficients) {
    const double w = 2.3;
    std::vector<double> T, y;
    for (int n = 0; n <= 1000; ++n) {
        const double t = 0.01 * n;
        T.push_back(t);
        y.push_back(0.3 + 0.5 * std::sin(w * t) + 0.2 * std::cos(w * t) + 0.01 * std::sin(2 * w * t) -
                    0.02 * std::cos(2 * w * t) + (t < 3.0 ? 5.0 * std::exp(-t) : 0.0));
    }
    const HarmonicFit f = fit_harmonics(T, y, w, 3.0);
    EXPECT_EQ(f.samples, 701);
    EXPECT_NEAR(f.mean, 0.3, 1e-12);
    EXPECT_NEAR(f.s1, 0.5, 1e-12);
    EXPECT_NEAR(f.c1, 0.2, 1e-12);
    EXPECT_NEAR(f.s2, 0.01, 1e-12);
    EXPECT_NEAR(f.c2, -0.02, 1e-12);
    EXPECT_LT(f.rms, 1e-12);
    EXPECT_THROW(fit_harmonics(T, y, w, 9.96), common::Error); // 4 samples
    EXPECT_THROW(fit_harmonics(T, y, 0.0, 3.0), common::Error);
}

TEST(ContactImpedance, InvalidInputIsAnErrorNamingTheField) {
    ImpedanceSettings s = coarse_forced(3.0, 0.02);
    s.run.lift = 0.05; // forced oscillation starts from equilibrium
    s.run.forced_amplitude = 0.02;
    s.run.forced_w = 3.0;
    try {
        validate(s.run);
        FAIL() << "expected an error";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("lift"), std::string::npos) << e.what();
    }
    for (const auto& [w, amp, key] :
         {std::tuple{-1.0, 0.02, "forced w"}, std::tuple{3.0, 0.0, "forced amplitude"}}) {
        try {
            measure_impedance(coarse_forced(w, amp));
            FAIL() << "expected an error for " << key;
        } catch (const common::Error& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    }
}

TEST(ContactImpedance, QuasiStaticContactHasNoDampingAndTheSteadyStiffness) {
    // without the squeeze term the force is a function of Delta alone: the quadrature part must vanish and
    // the in-phase part must be the slope dI/dDelta of the spring built from steady solves at other loads
    ImpedanceSettings s = coarse_forced(3.0, 0.02);
    s.run.squeeze = false;
    const ImpedancePoint r = measure_impedance(s);
    ASSERT_TRUE(r.converged) << r.reason;
    SteadyProblem ref = s.run.steady;
    const Domain dom = default_domain(ref.M, ref.L, ref.kappa);
    ref.domain = dom;
    const SpringBuild sb = build_solver_spring(ref, dom, 0.8, 1.25, 5, 5e-6, 1e-6, 1e-7);
    ASSERT_TRUE(sb.spring) << sb.reason;
    const double k_steady = sb.spring->force(sb.spring->equilibrium()).dI_dDelta;
    std::printf("quasi-static, 65^2, w = 3: k = %.6f (steady spring %.6f), C = %.3e, second harmonic %.2e\n",
                r.k, k_steady, r.C, r.second_harmonic);
    EXPECT_LT(std::fabs(r.C), 5e-6);        // against C ~ 8e-3 with the squeeze term (measured -7.5e-7)
    EXPECT_NEAR(r.k / k_steady, 1.0, 1e-3); // measured 2.3e-4
    EXPECT_LT(r.second_harmonic, 0.01);     // A = 0.02: a weakly nonlinear spring
}

TEST(ContactImpedance, LubricatedDampingIsLinearInTheAmplitudeAndPositive) {
    // the measured C and k must not depend on the amplitude in the small-amplitude limit (A 0.01 vs 0.02)
    const ImpedancePoint a = measure_impedance(coarse_forced(3.0, 0.02));
    const ImpedancePoint b = measure_impedance(coarse_forced(3.0, 0.01));
    ASSERT_TRUE(a.converged && b.converged) << a.reason << b.reason;
    std::printf("65^2, w = 3: A 0.02: k = %.5f C = %.6f; A 0.01: k = %.5f C = %.6f; fit rms %.2e / %.2e\n",
                a.k, a.C, b.k, b.C, a.fit_rms, b.fit_rms);
    EXPECT_NEAR(b.C / a.C, 1.0, 0.005); // measured 6e-4
    EXPECT_NEAR(b.k / a.k, 1.0, 0.001); // measured 4e-5
    EXPECT_LT(a.fit_rms, 0.01);
    // regression value (2026-12-17, tight step tolerances): a change of the squeeze scheme, its coupling or
    // the step convergence moves it (the default transient tolerances gave 0.007693, dT = dX/2 0.007144)
    EXPECT_NEAR(a.C / 0.007724, 1.0, 0.01);
}

TEST(ContactImpedance, LowFrequencyLimitMatchesSteadySolves) {
    // w -> 0: the forced-oscillation damping must tend to the quasi-static squeeze damping C0 computed
    // without time stepping (steady solves with the source V d(rho H)/dDelta), as C0 - c w^2; the stiffness
    // to the held-film slope k0. dT = 2 dX (the period is 134-268 dX).
    const LowFrequencyResponse lf = low_frequency_response(coarse_forced(0.25, 0.02).run);
    ASSERT_TRUE(lf.converged) << lf.reason;
    ImpedanceSettings s = coarse_forced(0.25, 0.02);
    s.run.dt = 0.1875;
    const ImpedancePoint a = measure_impedance(s);
    s.w = 0.5;
    const ImpedancePoint b = measure_impedance(s);
    ASSERT_TRUE(a.converged && b.converged) << a.reason << b.reason;
    const double c0_ext = a.C + (a.C - b.C) / 3.0; // C0 - c w^2 through w = 0.25, 0.5
    std::printf("65^2: steady k0 = %.5f C0 = %.5f; forced w 0.25: k = %.5f C = %.5f; w 0.5: C = %.5f; "
                "extrapolated C0 = %.5f\n",
                lf.k0, lf.C0, a.k, a.C, b.C, c0_ext);
    EXPECT_GT(lf.C0, 0.0);
    EXPECT_GT(a.C, b.C);                    // damping falls with frequency at the low end
    EXPECT_NEAR(c0_ext / lf.C0, 1.0, 0.01); // measured 0.27 %
    EXPECT_NEAR(a.k / lf.k0, 1.0, 0.005);   // measured 0.2 % (k rises with w like C falls)
}
